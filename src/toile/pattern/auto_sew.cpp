#include "toile/pattern/auto_sew.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

#include "toile/pattern/auto_sew_edges.hpp"
#include "toile/pattern/piece_role.hpp"

namespace toile {
namespace {

using namespace auto_sew_detail;

// The vertex of a piece's outline nearest `fraction` of the way along a span.
int vertex_along(const Piece& p, OutlineSpan span, double fraction) {
  const int n = static_cast<int>(p.outline.size());
  const double total = span_length(p, span);
  double along = 0, best_gap = 1e300;
  int best = span.from;
  for (int v = span.from;; v = (v + 1) % n) {
    if (const double gap = std::abs(along - fraction * total); gap < best_gap) {
      best_gap = gap;
      best = v;
    }
    if (v == span.to && (v != span.from || along > 0)) break;
    along +=
        (p.outline[static_cast<std::size_t>((v + 1) % n)] - p.outline[static_cast<std::size_t>(v)])
            .norm();
  }
  return best;
}

// A vertex of a piece, and the vertices the chosen seams sew to it.
using Corner = std::pair<int, int>;  // (piece, vertex)
using Meetings = std::set<std::pair<Corner, Corner>>;

void add_meetings(const Garment& g, const Seam& s, Meetings& met) {
  const auto piece_index = [&](const std::string& name) {
    for (std::size_t k = 0; k < g.pieces.size(); ++k) {
      if (g.pieces[k].name == name) return static_cast<int>(k);
    }
    return -1;
  };
  const int a = piece_index(s.a.piece), b = piece_index(s.b.piece);
  // a's start meets b's end (the seams proposed here run opposite ways).
  const Corner a0{a, s.a.span.from}, a1{a, s.a.span.to}, b0{b, s.b.span.from}, b1{b, s.b.span.to};
  for (const auto& [x, y] : {std::pair{a0, b1}, std::pair{a1, b0}}) {
    met.insert({x, y});
    met.insert({y, x});
  }
}

// A long edge sewn onto a chain of others that chosen seams join end to
// end (a sleeve cap onto the front and back armholes, a band onto two
// necklines, a waistband onto a waist broken by darts and side seams), split
// where their lengths say: the best such, or none.
struct Split {
  double confidence = 0;
  int long_edge = -1;
  std::vector<int> onto;
  std::vector<SeamProposal> seams;
};

// Chains X1, X2, … of free edges in which each X(i)'s start meets X(i+1)'s
// end (the long edge's split points meet both), up to a quarter longer than
// `limit` cm in all.
void chains(const std::vector<Edge>& edges, const std::vector<bool>& used, const Meetings& met,
            int not_piece, int side, double limit, std::vector<int>& chain, double length,
            const std::function<void(const std::vector<int>&, double)>& visit) {
  if (chain.size() >= 2) visit(chain, length);
  if (chain.size() >= 12) return;
  const Edge& last = edges[static_cast<std::size_t>(chain.back())];
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const Edge& x = edges[k];
    if (used[k] || x.hem || x.piece == not_piece || length + x.length > 1.25 * limit ||
        x.body_side * side < 0 ||
        std::find(chain.begin(), chain.end(), static_cast<int>(k)) != chain.end() ||
        !met.count({{last.piece, last.edge.span.from}, {x.piece, x.edge.span.to}})) {
      continue;
    }
    chain.push_back(static_cast<int>(k));
    chains(edges, used, met, not_piece, side, limit, chain, length + x.length, visit);
    chain.pop_back();
  }
}

// Whether a piece's vertex ends an edge beside its hem (a side seam's top).
bool side_seam_ends_at(const std::vector<Edge>& edges, int piece, int vertex) {
  return std::any_of(edges.begin(), edges.end(), [&](const Edge& e) {
    return e.piece == piece && e.beside_hem &&
           (e.edge.span.from == vertex || e.edge.span.to == vertex);
  });
}

Split best_split(const Garment& g, const std::vector<Edge>& edges, const std::vector<bool>& used,
                 const Meetings& met) {
  Split best;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    // Onto several edges: a sleeve's cap, or a band (a strip) along an opening.
    const Edge& long_edge = edges[e];
    if (used[e] || long_edge.length < 8.0 || !(long_edge.sleeve || long_edge.band)) continue;
    // A band may be stretched on (a sixth shorter), a cap eased in.
    const double spread = long_edge.band ? 0.15 : 0.08;
    const Piece& p = g.pieces[static_cast<std::size_t>(long_edge.piece)];
    const auto visit = [&](const std::vector<int>& chain, double length) {
      const double ratio = length / long_edge.length;
      double confidence = 0.9 * std::exp(-std::pow((1.0 - ratio) / spread, 2));
      // A cap's top meets the shoulder: split where a side seam ends
      // (under the arm), it would go in turned half round.
      if (long_edge.sleeve) {
        for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
          if (side_seam_ends_at(edges, edges[static_cast<std::size_t>(chain[i])].piece,
                                edges[static_cast<std::size_t>(chain[i])].edge.span.from)) {
            confidence *= 0.4;
          }
        }
      }
      if (confidence <= best.confidence) return;
      // The split points, in order along the long edge.
      std::vector<int> at{long_edge.edge.span.from};
      double along = 0;
      for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
        along += edges[static_cast<std::size_t>(chain[i])].length;
        at.push_back(vertex_along(p, long_edge.edge.span, along / length));
        if (at.back() == at[at.size() - 2]) return;
      }
      at.push_back(long_edge.edge.span.to);
      if (at[at.size() - 2] == at.back()) return;
      char why[160];
      std::snprintf(why, sizeof why, "%.1f cm onto %zu edges of %.1f cm (%+.0f%%)",
                    long_edge.length, chain.size(), length, 100 * (1.0 / ratio - 1.0));
      best = {confidence, static_cast<int>(e), chain, {}};
      for (std::size_t i = 0; i < chain.size(); ++i) {
        const Edge& x = edges[static_cast<std::size_t>(chain[i])];
        best.seams.push_back(
            {{edge_name(g, long_edge) + "/" + std::to_string(i + 1) + "~" + edge_name(g, x),
              {p.name, {at[i], at[i + 1]}},
              {g.pieces[static_cast<std::size_t>(x.piece)].name, x.edge.span},
              false},
             confidence,
             why});
      }
    };
    for (std::size_t x = 0; x < edges.size(); ++x) {
      // A left sleeve into the left armhole.
      if (used[x] || x == e || edges[x].hem || edges[x].piece == long_edge.piece ||
          edges[x].body_side * long_edge.body_side < 0) {
        continue;
      }
      std::vector<int> chain{static_cast<int>(x)};
      chains(edges, used, met, long_edge.piece, long_edge.body_side, long_edge.length, chain,
             edges[x].length, visit);
    }
  }
  return best;
}

// Every pair of edges proposed, and the best sewn, greedily: between pieces
// first; then between a pair of twin pieces, along one edge only (their
// centre seam: twins match each other along every edge); then a piece onto
// itself (darts, a sleeve's underarm, a band's ends) for the edges left, so
// a front is sewn to its back before it could close on itself.
void choose_pairs(AutoSewing& out, const std::vector<Edge>& edges, double min_confidence,
                  std::vector<bool>& used, Meetings& met) {
  const Garment& g = out.garment;
  // Which pieces are twins, once per pair of pieces (not per pair of edges).
  const std::size_t n = g.pieces.size();
  std::vector<char> twin(n * n, 0);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      twin[a * n + b] = twin[b * n + a] = twins(g.pieces[a], g.pieces[b]);
  const auto rank = [&](std::size_t i, std::size_t j) {
    const auto a = static_cast<std::size_t>(edges[i].piece),
               b = static_cast<std::size_t>(edges[j].piece);
    return a == b ? 2 : twin[a * n + b] ? 1 : 0;
  };
  std::vector<std::tuple<int, double, std::size_t, std::size_t, SeamProposal>> pairs;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      SeamProposal p = propose(g, edges[i], edges[j]);
      if (p.confidence <= 0.05) continue;
      // Twins are sewn at the centre (a centre back, a crotch), which runs
      // with the grain, rather than across it (a waist).
      const int r = rank(i, j);
      const double order = r == 1 ? p.confidence * along_grain(edges[i]) : p.confidence;
      pairs.emplace_back(r, order, i, j, std::move(p));
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
    return std::get<0>(a) != std::get<0>(b) ? std::get<0>(a) < std::get<0>(b)
                                            : std::get<1>(a) > std::get<1>(b);
  });
  std::vector<bool> offered(edges.size(), false);
  std::set<std::pair<int, int>> twins_sewn;
  for (auto& [rank_of, order, i, j, p] : pairs) {
    const Edge &e = edges[i], &f = edges[j];
    if (used[i] || used[j] || (rank_of == 1 && twins_sewn.count({e.piece, f.piece}))) continue;
    // Two edges whose ends both meet already bound an opening (an armhole,
    // a neckline): sewn, it would close.
    if (met.count({{e.piece, e.edge.span.from}, {f.piece, f.edge.span.to}}) &&
        met.count({{e.piece, e.edge.span.to}, {f.piece, f.edge.span.from}})) {
      continue;
    }
    if (p.confidence >= min_confidence) {
      used[i] = used[j] = true;
      if (rank_of == 1) twins_sewn.insert({e.piece, f.piece});
      add_meetings(g, p.seam, met);
      out.chosen.push_back(std::move(p));
    } else if (!offered[i] && !offered[j]) {
      offered[i] = offered[j] = true;
      out.rejected.push_back(std::move(p));
    }
  }
}

// A seam goes on where both its sides go on straight (within 35°): the
// next edges on both pieces are sewn too, eased by up to a quarter (a side
// seam going on above the bust, its front longer than its back).
void continue_seams(AutoSewing& out, const std::vector<Edge>& edges, double min_confidence,
                    std::vector<bool>& used, Meetings& met) {
  const Garment& g = out.garment;
  // The edge of `side`'s piece starting where it ends (or ending where it starts).
  const auto beyond = [&](const SeamSide& side, bool at_end, int& sewn) -> int {
    sewn = -1;
    int next = -1;
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const Edge& e = edges[k];
      if (g.pieces[static_cast<std::size_t>(e.piece)].name != side.piece) continue;
      if (e.edge.span == side.span) sewn = static_cast<int>(k);
      if (!used[k] &&
          (at_end ? e.edge.span.from == side.span.to : e.edge.span.to == side.span.from)) {
        next = static_cast<int>(k);
      }
    }
    return next;
  };
  for (std::size_t c = 0; c < out.chosen.size(); ++c) {
    const Seam seam = out.chosen[c].seam;
    for (const bool a_end : {true, false}) {
      // Past a's end lies the edge before b's start (the sides run opposite ways).
      int sa = -1, sb = -1;
      const int na = beyond(seam.a, a_end, sa), nb = beyond(seam.b, !a_end, sb);
      if (na < 0 || nb < 0 || sa < 0 || sb < 0 || na == nb) continue;
      const Edge &e = edges[static_cast<std::size_t>(na)], &f = edges[static_cast<std::size_t>(nb)];
      const double straight_a = a_end ? turn_between(edges[static_cast<std::size_t>(sa)], e)
                                      : turn_between(e, edges[static_cast<std::size_t>(sa)]);
      const double straight_b = a_end ? turn_between(f, edges[static_cast<std::size_t>(sb)])
                                      : turn_between(edges[static_cast<std::size_t>(sb)], f);
      if (straight_a > 35.0 || straight_b > 35.0 || !may_sew(e, f) || e.sleeve != f.sleeve ||
          e.length < kMinEdgeCm || f.length < kMinEdgeCm)
        continue;
      const double ratio = std::min(e.length, f.length) / std::max(e.length, f.length);
      const double confidence = 0.9 * std::exp(-std::pow((1.0 - ratio) / 0.3, 2));
      if (confidence < min_confidence) continue;
      char why[160];
      std::snprintf(why, sizeof why, "%.1f ~ %.1f cm, going on straight from %s", e.length,
                    f.length, seam.name.c_str());
      SeamProposal p{{edge_name(g, e) + "~" + edge_name(g, f),
                      {g.pieces[static_cast<std::size_t>(e.piece)].name, e.edge.span},
                      {g.pieces[static_cast<std::size_t>(f.piece)].name, f.edge.span},
                      false},
                     confidence,
                     why};
      used[static_cast<std::size_t>(na)] = used[static_cast<std::size_t>(nb)] = true;
      add_meetings(g, p.seam, met);
      out.chosen.push_back(std::move(p));
    }
  }
}

// A seam whose two ends the other seams already join bounds an opening (an
// armhole, a neckline, a hem between front and back): it goes, the least
// sure first, and its edges are free again (a sleeve's cap may take them).
void keep_openings(AutoSewing& out, const std::vector<Edge>& edges, std::vector<bool>& used,
                   Meetings& met) {
  const Garment& g = out.garment;
  const std::vector<Seam>& own_seams = g.seams;  // the garment's own, not yet the chosen
  for (bool removed = true; removed;) {
    removed = false;
    std::vector<std::size_t> order(out.chosen.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return out.chosen[a].confidence < out.chosen[b].confidence;
    });
    for (std::size_t k : order) {
      Meetings others;
      for (const Seam& own_seam : own_seams) add_meetings(g, own_seam, others);
      for (std::size_t m = 0; m < out.chosen.size(); ++m) {
        if (m != k) add_meetings(g, out.chosen[m].seam, others);
      }
      Meetings own;
      add_meetings(g, out.chosen[k].seam, own);
      if (std::all_of(own.begin(), own.end(), [&](const auto& x) { return others.count(x); })) {
        for (std::size_t e = 0; e < edges.size(); ++e) {
          const std::string& piece = g.pieces[static_cast<std::size_t>(edges[e].piece)].name;
          for (const SeamSide* side : {&out.chosen[k].seam.a, &out.chosen[k].seam.b}) {
            if (side->piece == piece && side->span == edges[e].edge.span) used[e] = false;
          }
        }
        out.chosen.erase(out.chosen.begin() + static_cast<std::ptrdiff_t>(k));
        met = others;
        removed = true;
        break;
      }
    }
  }
}

}  // namespace

AutoSewing sew_automatically(const Garment& garment, double min_confidence) {
  AutoSewing out;
  out.garment = garment;
  std::vector<Edge> edges;
  for (std::size_t k = 0; k < out.garment.pieces.size(); ++k) {
    Piece& p = out.garment.pieces[k];
    // A band is split where it meets the seams it goes past: a point every
    // centimetre along its straight sides to split at.
    const bool sewn = std::any_of(garment.seams.begin(), garment.seams.end(), [&](const Seam& s) {
      return s.a.piece == p.name || s.b.piece == p.name;
    });
    if (p.edges.empty() && !sewn && piece_role(p.name).band) p.outline = densified(p.outline, 1.0);
    p.edges = edges_or_corners(p);
    for (const NamedEdge& e : p.edges) {
      if (span_length(p, e.span) > 0)
        edges.push_back(make_edge(out.garment, static_cast<int>(k), e));
    }
  }
  for (Edge& e : edges) {
    double longest = 0;
    for (const Edge& h : edges) {
      if (h.piece != e.piece) continue;
      longest = std::max(longest, h.length);
      if (h.hem && (h.edge.span.to == e.edge.span.from || h.edge.span.from == e.edge.span.to)) {
        e.beside_hem = true;
      }
    }
    e.short_end = e.length < 0.3 * longest;
  }
  std::vector<bool> used(edges.size(), false);
  Meetings met;
  for (const Seam& s : garment.seams) {  // the garment's own seams stay
    add_meetings(out.garment, s, met);
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const std::string& piece = out.garment.pieces[static_cast<std::size_t>(edges[k].piece)].name;
      if ((piece == s.a.piece && edges[k].edge.span == s.a.span) ||
          (piece == s.b.piece && edges[k].edge.span == s.b.span)) {
        used[k] = true;
      }
    }
  }
  choose_pairs(out, edges, min_confidence, used, met);
  continue_seams(out, edges, min_confidence, used, met);
  keep_openings(out, edges, used, met);
  for (;;) {
    Split s = best_split(out.garment, edges, used, met);
    if (s.long_edge < 0 || s.confidence < min_confidence) break;
    used[static_cast<std::size_t>(s.long_edge)] = true;
    for (int x : s.onto) used[static_cast<std::size_t>(x)] = true;
    for (SeamProposal& p : s.seams) {
      add_meetings(out.garment, p.seam, met);
      out.chosen.push_back(std::move(p));
    }
  }
  // Proposals for edges that were sewn after all are no longer open.
  std::erase_if(out.rejected, [&](const SeamProposal& p) {
    for (const SeamProposal& c : out.chosen) {
      for (const SeamSide* x : {&p.seam.a, &p.seam.b}) {
        for (const SeamSide* y : {&c.seam.a, &c.seam.b}) {
          if (x->piece == y->piece && x->span == y->span) return true;
        }
      }
    }
    return false;
  });
  for (const SeamProposal& c : out.chosen) out.garment.seams.push_back(c.seam);
  return out;
}

}  // namespace toile
