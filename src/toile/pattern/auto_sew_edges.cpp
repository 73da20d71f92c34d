// Automatic sewing's edges (auto_sew.cpp): each piece's edges found at
// its corners, described for comparison, and a pair of edges scored as a
// seam.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "toile/pattern/auto_sew_edges.hpp"
#include "toile/pattern/piece_role.hpp"

namespace toile {
namespace auto_sew_detail {

/// A corner turns the outline by more than this (degrees) between the
/// points this far (cm) before and after it; corners nearer than the merge
/// distance (cm, along the outline) are one, the sharpest.
constexpr double kCornerDeg = 40.0, kCornerWindowCm = 1.0, kCornerMergeCm = 0.8;
/// Points an edge is compared at, by arc length.
constexpr int kSamples = 33;

Complex to_complex(const Vec2& v) {
  return {v.x(), v.y()};
}

// Cumulative arc length at each vertex of a closed outline (size n + 1).
std::vector<double> arc_lengths(const std::vector<Vec2>& outline) {
  std::vector<double> s{0.0};
  for (std::size_t i = 0; i < outline.size(); ++i) {
    s.push_back(s.back() + (outline[(i + 1) % outline.size()] - outline[i]).norm());
  }
  return s;
}

Vec2 point_at(const std::vector<Vec2>& outline, const std::vector<double>& s, double at) {
  const double perimeter = s.back();
  at = std::fmod(std::fmod(at, perimeter) + perimeter, perimeter);
  const auto it = std::upper_bound(s.begin(), s.end(), at);
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - s.begin() - 1));
  const double len = s[i + 1] - s[i];
  const double t = len > 0 ? (at - s[i]) / len : 0.0;
  return outline[i % outline.size()] +
         t * (outline[(i + 1) % outline.size()] - outline[i % outline.size()]);
}

// A polyline resampled at kSamples points evenly along its length.
std::vector<Complex> resampled(const std::vector<Vec2>& points) {
  std::vector<double> s{0.0};
  for (std::size_t i = 1; i < points.size(); ++i)
    s.push_back(s.back() + (points[i] - points[i - 1]).norm());
  std::vector<Complex> out;
  std::size_t i = 0;
  for (int k = 0; k < kSamples; ++k) {
    const double at = s.back() * k / (kSamples - 1);
    while (i + 2 < points.size() && s[i + 1] < at) ++i;
    const double len = s[i + 1] - s[i];
    const double t = len > 0 ? std::clamp((at - s[i]) / len, 0.0, 1.0) : 0.0;
    out.push_back(to_complex(points[i] + t * (points[i + 1] - points[i])));
  }
  return out;
}

// The piece's grain as its up: a grain line drawn downwards is the same grain.
Complex up_of(const Piece& p) {
  const double a = p.grain_deg * M_PI / 180.0;
  const Complex g{-std::sin(a), std::cos(a)};
  return std::imag(g) < -0.3 ? -g : g;
}

// A point in the frame whose +y is the piece's up.
Complex upright(const Complex& z, const Complex& up) {
  return z * std::conj(up) * Complex(0, 1);
}

// A hem: the bottom of a piece (within 1.5 cm of its lowest point, up the
// grain), across the grain (within 20°), at least 40% of its width; never
// on a band or a strip (four times longer than wide), whose ends are seams.
bool is_hem(const Piece& p, const std::vector<Complex>& samples) {
  const Complex up = up_of(p);
  double low = 1e300, high = -1e300, left = 1e300, right = -1e300;
  for (const Vec2& v : p.outline) {
    const Complex z = upright(to_complex(v), up);
    low = std::min(low, std::imag(z));
    high = std::max(high, std::imag(z));
    left = std::min(left, std::real(z));
    right = std::max(right, std::real(z));
  }
  const double width = right - left, height = high - low;
  if (piece_role(p.name).band || height > 4 * width || width > 4 * height) return false;
  const Complex chord = upright(samples.back(), up) - upright(samples.front(), up);
  if (std::abs(chord) < 0.4 * width || std::abs(std::imag(chord)) > 0.34 * std::abs(chord)) {
    return false;
  }
  return std::all_of(samples.begin(), samples.end(),
                     [&](const Complex& s) { return std::imag(upright(s, up)) <= low + 1.5; });
}

Edge make_edge(const Garment& g, int piece_index, const NamedEdge& e) {
  const Piece& p = g.pieces[static_cast<std::size_t>(piece_index)];
  Edge out;
  out.piece = piece_index;
  out.edge = e;
  const std::vector<Vec2> pts = span_points(p, e.span);
  out.samples = resampled(pts);
  out.length = span_length(p, e.span);
  out.up = up_of(p);
  out.hem = is_hem(p, out.samples);
  const PieceRole role = piece_role(p.name);
  out.sleeve = role.sleeve;
  out.leg = role.leg;
  out.band = role.band;
  if (role.sleeve) {
    out.body_side = role.left_right.value_or(0);
  } else if (!role.band) {  // a band goes round
    double left = 1e300, right = -1e300;
    for (const Vec2& v : p.outline) left = std::min(left, v.x()), right = std::max(right, v.x());
    const double middle = 0.5 * (left + right), across = right - left;
    double mean = 0;
    for (const Complex& z : out.samples) mean += std::real(z) / kSamples;
    if (std::abs(mean - middle) > 0.2 * across) {
      out.body_side = (mean > middle ? 1 : -1) * (p.side == PieceSide::kBack ? -1 : 1);
    }
  }
  std::vector<double> s{0.0};
  for (std::size_t i = 1; i < pts.size(); ++i) s.push_back(s.back() + (pts[i] - pts[i - 1]).norm());
  for (const Notch& n : p.notches) {
    double best = 1.0, where = 0;  // within 1 cm of the edge
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vec2 d = pts[i + 1] - pts[i];
      const double t = d.squaredNorm() > 0
                           ? std::clamp((n.at_cm - pts[i]).dot(d) / d.squaredNorm(), 0.0, 1.0)
                           : 0.0;
      const double dist = (pts[i] + t * d - n.at_cm).norm();
      if (dist < best) {
        best = dist;
        where = (s[i] + t * d.norm()) / std::max(out.length, 1e-9);
      }
    }
    if (best < 1.0) out.notches.push_back(where);
  }
  std::sort(out.notches.begin(), out.notches.end());
  return out;
}

// How well f, run backwards, lies on e once moved, turned and scaled (and
// mirrored with `mirror`): the largest distance apart over e's length; and
// whether f's piece's grain then runs as e's.
struct Fit {
  double deviation = 1e9;
  double grain_deg = 180;  ///< between f's piece's up, turned so, and e's
};
Fit fit(const Edge& e, const Edge& f, bool mirror) {
  std::vector<Complex> w(f.samples.rbegin(), f.samples.rend());
  Complex grain = f.up;
  if (mirror) {
    for (Complex& z : w) z = std::conj(z);
    grain = std::conj(grain);
  }
  const Complex span = w.back() - w.front();
  if (std::abs(span) < 1e-9 || std::abs(e.samples.back() - e.samples.front()) < 1e-9) return {};
  const Complex a = (e.samples.back() - e.samples.front()) / span;
  const Complex b = e.samples.front() - a * w.front();
  Fit out;
  out.deviation = 0;
  for (int k = 0; k < kSamples; ++k) {
    out.deviation = std::max(out.deviation, std::abs(e.samples[static_cast<std::size_t>(k)] -
                                                     (a * w[static_cast<std::size_t>(k)] + b)));
  }
  out.deviation /= e.length;
  const Complex turned = a / std::abs(a) * grain;
  out.grain_deg = std::abs(std::arg(turned * std::conj(e.up))) * 180.0 / M_PI;
  return out;
}

// Notches meet when each of e's has one of f's (run backwards) at the same
// place along the seam: 1; some but not all: 0.6; on one side only: 0.85.
double notch_agreement(const Edge& e, const Edge& f) {
  if (e.notches.empty() && f.notches.empty()) return 1.0;
  if (e.notches.empty() || f.notches.empty()) return 0.85;
  if (e.notches.size() != f.notches.size()) return 0.6;
  for (std::size_t k = 0; k < e.notches.size(); ++k) {
    if (std::abs(e.notches[k] - (1.0 - f.notches[f.notches.size() - 1 - k])) > 0.04) return 0.6;
  }
  return 1.0;
}

std::string edge_name(const Garment& g, const Edge& e) {
  return g.pieces[static_cast<std::size_t>(e.piece)].name + "." + e.edge.name;
}

// Two edges of a piece meeting at a point where the outline turns back on
// itself (by more than 120°): a dart's legs, from its point.
bool is_dart(const Edge& e, const Edge& f) {
  const auto turn = [](const Edge& in, const Edge& out) {
    const Complex a = in.samples.back() - in.samples[in.samples.size() - 2];
    const Complex b = out.samples[1] - out.samples.front();
    return std::abs(a) > 0 && std::abs(b) > 0 ? std::abs(std::arg(b / a)) * 180.0 / M_PI : 0.0;
  };
  return (e.edge.span.to == f.edge.span.from && turn(e, f) > 120.0) ||
         (f.edge.span.to == e.edge.span.from && turn(f, e) > 120.0);
}

// What pattern makers never sew: a hem; two sleeves, or two bands,
// together; a sleeve's underarm (its edges beside the hem) to another piece;
// a piece onto itself but for a dart, a sleeve's or a leg's underarm, a
// band's two ends (closing it into a ring).
bool may_sew(const Edge& e, const Edge& f) {
  if (e.hem || f.hem) return false;
  if (e.piece != f.piece) {
    if ((e.sleeve && f.sleeve) || (e.band && f.band)) return false;
    if (e.body_side * f.body_side < 0 && (e.sleeve || f.sleeve)) return false;  // across the body
    return !(e.sleeve && e.beside_hem) && !(f.sleeve && f.beside_hem);
  }
  if (is_dart(e, f)) return true;
  if (e.sleeve || e.leg) return e.beside_hem && f.beside_hem;
  return e.band && e.short_end && f.short_end;
}

// A sleeve's cap and the armhole it sews into differ in shape by design
// (and the cap is eased, up to a tenth longer): their lengths say.
SeamProposal propose_cap(const Garment& g, const Edge& e, const Edge& f) {
  const Edge& cap = e.sleeve ? e : f;
  const Edge& armhole = e.sleeve ? f : e;
  const double ease = cap.length / armhole.length - 1.0;
  SeamProposal p;
  p.confidence = 0.85 * std::exp(-std::pow((ease - 0.03) / 0.08, 2));
  p.seam = {edge_name(g, cap) + "~" + edge_name(g, armhole),
            {g.pieces[static_cast<std::size_t>(cap.piece)].name, cap.edge.span},
            {g.pieces[static_cast<std::size_t>(armhole.piece)].name, armhole.edge.span},
            false};
  char why[120];
  std::snprintf(why, sizeof why, "a sleeve's cap, %.1f cm, into %.1f cm (ease %+.0f%%)", cap.length,
                armhole.length, 100 * ease);
  p.reason = why;
  return p;
}

SeamProposal propose(const Garment& g, const Edge& e, const Edge& f) {
  SeamProposal p;
  const double ratio = std::min(e.length, f.length) / std::max(e.length, f.length);
  if (ratio < 0.85 || e.length < kMinEdgeCm || f.length < kMinEdgeCm || !may_sew(e, f)) return p;
  if (e.sleeve != f.sleeve) return propose_cap(g, e, f);
  if (ratio < 0.9) return p;
  // Pieces drawn face up meet mirrored; either way, their grains must agree.
  const auto score = [](const Fit& x) {
    return std::exp(-std::pow(x.deviation / 0.03, 2)) * std::exp(-std::pow(x.grain_deg / 20.0, 2));
  };
  Fit best = fit(e, f, true);
  bool mirrored = true;
  if (const Fit plain = fit(e, f, false); score(plain) > score(best)) {
    best = plain;
    mirrored = false;
  }
  const double length_score = std::exp(-std::pow((1.0 - ratio) / 0.025, 2));
  const double notches = notch_agreement(e, f);
  p.confidence = std::min(1.0, length_score * score(best) * notches);
  p.seam = {edge_name(g, e) + "~" + edge_name(g, f),
            {g.pieces[static_cast<std::size_t>(e.piece)].name, e.edge.span},
            {g.pieces[static_cast<std::size_t>(f.piece)].name, f.edge.span},
            false};
  char why[200];
  std::snprintf(why, sizeof why,
                "%.1f ~ %.1f cm, %s shapes %.1f%% apart, grain %s (%.0f deg), notches %s", e.length,
                f.length, mirrored ? "mirrored" : "alike", 100 * best.deviation,
                best.grain_deg < 10 ? "agrees" : "turned", best.grain_deg,
                notches == 1.0  ? "agree"
                : notches > 0.8 ? "on one side"
                                : "disagree");
  p.reason = why;
  return p;
}

// How nearly an edge's chord runs with its piece's grain: cos² of the angle.
double along_grain(const Edge& e) {
  const Complex chord = e.samples.back() - e.samples.front();
  if (std::abs(chord) == 0) return 0;
  const double c = std::real(chord * std::conj(e.up)) / std::abs(chord);
  return c * c;
}
// Two pieces cut as a pair: a right and a left one, named alike but for
// the side (and mirror images: the same number of outline points, area and
// perimeter).
bool twins(const Piece& a, const Piece& b) {
  const auto rest = [](const std::string& name) {
    std::vector<std::string> words = name_words(name);
    std::erase_if(words, [](const std::string& w) {
      return w == "left" || w == "right" || w == "l" || w == "r";
    });
    return words;
  };
  const PieceRole ra = piece_role(a.name), rb = piece_role(b.name);
  if (!ra.left_right || !rb.left_right || *ra.left_right == *rb.left_right ||
      rest(a.name) != rest(b.name)) {
    return false;
  }
  const auto perimeter = [](const Piece& p) { return span_length(p, {0, 0}); };
  const double area = std::abs(outline_area(a.outline));
  return a.outline.size() == b.outline.size() &&
         std::abs(area - std::abs(outline_area(b.outline))) < 1e-3 * area &&
         std::abs(perimeter(a) - perimeter(b)) < 1e-3 * perimeter(a);
}
// The turn (degrees) from the end of edge `in` into edge `out` where they meet.
double turn_between(const Edge& in, const Edge& out) {
  const Complex a = in.samples.back() - in.samples[in.samples.size() - 2];
  const Complex b = out.samples[1] - out.samples.front();
  return std::abs(a) > 0 && std::abs(b) > 0 ? std::abs(std::arg(b / a)) * 180.0 / M_PI : 180.0;
}
// An outline with points added so that none of its segments is longer than
// `step` (cm); its shape unchanged.
std::vector<Vec2> densified(const std::vector<Vec2>& outline, double step) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2& a = outline[i];
    const Vec2& b = outline[(i + 1) % outline.size()];
    const int parts = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 0; k < parts; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / parts));
  }
  return out;
}

}  // namespace auto_sew_detail

using auto_sew_detail::arc_lengths;
using auto_sew_detail::kCornerDeg;
using auto_sew_detail::kCornerMergeCm;
using auto_sew_detail::kCornerWindowCm;
using auto_sew_detail::point_at;

std::vector<NamedEdge> edges_or_corners(const Piece& piece) {
  if (!piece.edges.empty()) return piece.edges;
  const std::vector<Vec2>& o = piece.outline;
  const std::vector<double> s = arc_lengths(o);
  std::vector<std::pair<double, int>> candidates;  // (turn, vertex)
  for (int i = 0; i < static_cast<int>(o.size()); ++i) {
    const Vec2& p = o[static_cast<std::size_t>(i)];
    const Vec2 before = p - point_at(o, s, s[static_cast<std::size_t>(i)] - kCornerWindowCm);
    const Vec2 after = point_at(o, s, s[static_cast<std::size_t>(i)] + kCornerWindowCm) - p;
    const double turn =
        std::abs(std::atan2(before.x() * after.y() - before.y() * after.x(), before.dot(after))) *
        180.0 / M_PI;
    if (turn > kCornerDeg) candidates.emplace_back(turn, i);
  }
  std::sort(candidates.rbegin(), candidates.rend());
  std::vector<int> corners;
  const double perimeter = s.back();
  for (const auto& candidate : candidates) {
    const int i = candidate.second;
    const bool near = std::any_of(corners.begin(), corners.end(), [&](int c) {
      const double d = std::abs(s[static_cast<std::size_t>(i)] - s[static_cast<std::size_t>(c)]);
      return std::min(d, perimeter - d) < kCornerMergeCm;
    });
    if (!near) corners.push_back(i);
  }
  return edges_between(std::move(corners));
}

}  // namespace toile
