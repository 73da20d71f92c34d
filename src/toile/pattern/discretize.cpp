#include "toile/pattern/discretize.hpp"

#include "toile/error.hpp"
#include "toile/geometry/polygon.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

namespace toile {
namespace {

// Inside the outline, or outside it by no more than `slack`.
bool within(const std::vector<Vec2>* outline, const Vec2& p, double slack) {
  return !outline || geometry::polygon_contains(*outline, p) ||
         geometry::polygon_outline_distance(*outline, p) <= slack;
}

// Whether a triangle reaches into one of the openings by more than
// `depth`: its centre or a point a quarter, half or three quarters along an
// edge lies inside one, that far from its outline.
bool reaches_into(const std::vector<std::vector<Vec2>>& openings, const std::array<Vec2, 3>& t,
                  double depth) {
  std::vector<Vec2> samples{(t[0] + t[1] + t[2]) / 3.0};
  for (std::size_t k = 0; k < 3; ++k)
    for (const double f : {0.25, 0.5, 0.75}) samples.push_back(t[k] + f * (t[(k + 1) % 3] - t[k]));
  for (const std::vector<Vec2>& opening : openings)
    for (const Vec2& p : samples)
      if (geometry::polygon_contains(opening, p) &&
          geometry::polygon_outline_distance(opening, p) > depth)
        return true;
  return false;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

std::vector<double> vertex_params(const Piece& piece) {
  std::vector<double> s(piece.outline.size() + 1, 0.0);
  for (std::size_t k = 0; k < piece.outline.size(); ++k) {
    s[k + 1] = s[k] + (piece.outline[(k + 1) % piece.outline.size()] - piece.outline[k]).norm();
  }
  return s;  // s.back() is the perimeter
}

// The mesh's boundary: the edges of exactly one triangle, walked head to
// tail; of several loops, the longest (the outer one).
std::vector<int> outer_boundary(const std::vector<std::array<int, 3>>& triangles) {
  std::vector<int> boundary;
  std::map<std::pair<int, int>, int> edge_count;
  for (const auto& t : triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t[static_cast<std::size_t>(e)], b = t[static_cast<std::size_t>((e + 1) % 3)];
      ++edge_count[{std::min(a, b), std::max(a, b)}];
    }
  // Where two boundary loops touch at one particle (a "bowtie" at a thin
  // spot), that particle has two outgoing boundary edges: walking the edges
  // as an Euler circuit (Hierholzer) still gives one loop through all of them.
  std::multimap<int, int> out;
  for (const auto& t : triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t[static_cast<std::size_t>(e)], b = t[static_cast<std::size_t>((e + 1) % 3)];
      if (edge_count[{std::min(a, b), std::max(a, b)}] == 1) out.emplace(a, b);
    }
  while (!out.empty()) {
    std::vector<int> stack{out.begin()->first}, circuit;
    while (!stack.empty()) {
      const auto it = out.find(stack.back());
      if (it == out.end()) {
        circuit.push_back(stack.back());
        stack.pop_back();
      } else {
        stack.push_back(it->second);
        out.erase(it);
      }
    }
    std::reverse(circuit.begin(), circuit.end());
    circuit.pop_back();                                        // the start, repeated at the end
    if (circuit.size() > boundary.size()) boundary = circuit;  // the outer loop
  }
  return boundary;
}

}  // namespace

GridNodes discretize_nodes(const Piece& piece, double h) {
  if (!(std::isfinite(h) && h > 0)) {
    throw InputError("piece '" + piece.name +
                     "': the grid spacing must be a positive number of cm, got " +
                     std::to_string(h));
  }
  const std::vector<Vec2>& poly = piece.outline;
  const std::size_t n = poly.size();
  double x0 = poly[0].x(), x1 = x0, y0 = poly[0].y(), y1 = y0;
  for (const Vec2& p : poly) {
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  }
  // The grid over the piece's bounds, capped: a piece a few metres across at
  // a fine spacing, or a mistyped unit, must not tie the machine up.
  const double columns = std::ceil(x1 / h) - std::floor(x0 / h) + 1;
  const double rows = std::ceil(y1 / h) - std::floor(y0 / h) + 1;
  if (!(columns * rows <= kMaxGridPoints)) {
    throw InputError("piece '" + piece.name +
                     "': " + std::to_string(static_cast<long long>(columns * rows)) +
                     " grid points at a grid of " + std::to_string(h) + " cm, more than " +
                     std::to_string(static_cast<long long>(kMaxGridPoints)));
  }
  GridNodes nodes;
  // Grid points inside the outline (Jordan curve / even-odd test).
  for (int j = static_cast<int>(std::floor(y0 / h)); j <= static_cast<int>(std::ceil(y1 / h)); ++j)
    for (int i = static_cast<int>(std::floor(x0 / h)); i <= static_cast<int>(std::ceil(x1 / h));
         ++i) {
      const Vec2 g(i * h, j * h);
      if (geometry::polygon_contains(poly, g)) nodes[{i, j}] = GridNode{g, 0.0, -1.0, false};
    }

  // The outline's crossings with grid lines, and its vertices, each with its
  // arc-length parameter, associated with the nearest grid point.
  struct Candidate {
    Vec2 position;
    double param;
    int rank;  // 2: the end of a named edge; 1: another corner; 0: a crossing
  };
  std::map<std::pair<int, int>, std::vector<Candidate>> associated;
  auto associate = [&](const Candidate& c) {
    associated[{static_cast<int>(std::lround(c.position.x() / h)),
                static_cast<int>(std::lround(c.position.y() / h))}]
        .push_back(c);
  };
  const std::vector<double> s = vertex_params(piece);
  std::set<int> edge_ends;
  for (const NamedEdge& e : piece.edges) {
    edge_ends.insert(e.span.from);
    edge_ends.insert(e.span.to);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& p = poly[k];
    const Vec2& q = poly[(k + 1) % n];
    const double length = (q - p).norm();
    // Corners win over crossings: the ends of the named edges (where seams
    // start and stop), and vertices where the outline turns by more than 10°
    // between segments of at least half a grid spacing; the many short
    // segments of a flattened curve leave its vertices to the crossings. A
    // piece without named edges (a plain polygon) keeps every vertex.
    const Vec2& before = poly[(k + n - 1) % n];
    const bool turns = (p - before).normalized().dot((q - p).normalized()) <
                       std::cos(10.0 * std::numbers::pi / 180.0);
    const bool long_sides = (p - before).norm() >= 0.5 * h && length >= 0.5 * h;
    if (edge_ends.empty() || edge_ends.count(static_cast<int>(k))) {
      associate({p, s[k], 2});
    } else if (turns && long_sides) {
      associate({p, s[k], 1});
    }
    for (int axis = 0; axis < 2; ++axis) {
      const double a = p[axis], b = q[axis];
      if (a == b) continue;
      for (int line = static_cast<int>(std::floor(std::min(a, b) / h));
           line <= static_cast<int>(std::ceil(std::max(a, b) / h)); ++line) {
        // A vertex on a grid line crosses it too: counted once, by the
        // segment it starts (at t = 0), whatever its rank.
        const double t = (line * h - a) / (b - a);
        if (t >= 0.0 && t < 1.0) associate({p + t * (q - p), s[k] + t * length, 0});
      }
    }
  }
  // Each associated grid point is replaced by the nearest of its
  // candidates of the highest rank (a seam's end before another corner, a
  // corner before a crossing), which then represents them all.
  for (const auto& [key, candidates] : associated) {
    const Vec2 g(key.first * h, key.second * h);
    int rank = 0;
    for (const Candidate& c : candidates) rank = std::max(rank, c.rank);
    const Candidate* best = nullptr;
    for (const Candidate& c : candidates) {
      if (c.rank < rank) continue;
      if (!best || (c.position - g).squaredNorm() < (best->position - g).squaredNorm()) best = &c;
    }
    nodes[key] = GridNode{best->position, 0.0, best->param, rank > 0};
  }
  return nodes;
}

PieceMesh build_piece_mesh(const GridNodes& nodes, double h, const std::vector<Vec2>* outline,
                           const DartWedges& wedges) {
  // A quarter spacing of slack: boundary cells whose nodes moved onto a curved
  // outline stay, and a mesh rebuilt from .cloth spans (which has no outline)
  // is the same; notches and darts narrower than that are bridged.
  const double slack = 0.25 * h;
  std::map<std::pair<int, int>, int> index;
  std::vector<std::pair<std::pair<int, int>, const GridNode*>> all;
  for (const auto& [key, node] : nodes) {
    index[key] = static_cast<int>(all.size());
    all.emplace_back(key, &node);
  }
  auto at = [&](int i, int j) {
    const auto it = index.find({i, j});
    return it == index.end() ? -1 : it->second;
  };
  auto pos = [&](int k) -> const Vec2& {
    return all[static_cast<std::size_t>(k)].second->position;
  };

  // Triangles from the grid cells, boundary cells included.
  std::vector<std::array<int, 3>> triangles;
  const auto on_outline = [&](int k) {
    return all[static_cast<std::size_t>(k)].second->outline_param >= 0.0;
  };
  auto add_triangle = [&](int a, int b, int c) {
    const double area2 = cross(pos(a), pos(b), pos(c));
    if (area2 <= 0.01 * h * h) return;  // degenerate or turned over
    // A triangle of three outline nodes lies along the outline: outside it
    // (across a concave corner), it would leave that corner's node inside
    // the mesh instead of on its boundary, where its seam sews.
    const double allowed = on_outline(a) && on_outline(b) && on_outline(c) ? 0.0 : slack;
    const Vec2 centre = (pos(a) + pos(b) + pos(c)) / 3.0;
    const bool bridged =
        std::any_of(wedges.bridged.begin(), wedges.bridged.end(),
                    [&](const auto& w) { return geometry::polygon_contains(w, centre); });
    if (!bridged && !within(outline, centre, allowed)) return;
    if (reaches_into(wedges.cut, {pos(a), pos(b), pos(c)}, 0.05 * h)) return;
    triangles.push_back({a, b, c});
  };
  std::set<std::pair<int, int>> cells;
  for (const auto& [key, node] : nodes) {
    (void)node;
    for (int di = -1; di <= 0; ++di)
      for (int dj = -1; dj <= 0; ++dj) cells.insert({key.first + di, key.second + dj});
  }
  for (const auto& [i, j] : cells) {
    const int c00 = at(i, j), c10 = at(i + 1, j), c11 = at(i + 1, j + 1), c01 = at(i, j + 1);
    const int present = (c00 >= 0) + (c10 >= 0) + (c11 >= 0) + (c01 >= 0);
    if (present == 4) {
      if ((pos(c00) - pos(c11)).squaredNorm() <= (pos(c10) - pos(c01)).squaredNorm()) {
        add_triangle(c00, c10, c11);
        add_triangle(c00, c11, c01);
      } else {
        add_triangle(c00, c10, c01);
        add_triangle(c10, c11, c01);
      }
    } else if (present == 3) {
      if (c00 < 0) add_triangle(c10, c11, c01);
      if (c10 < 0) add_triangle(c00, c11, c01);
      if (c11 < 0) add_triangle(c00, c10, c01);
      if (c01 < 0) add_triangle(c00, c10, c11);
    }
  }

  // Keep the particles some triangle uses.
  std::vector<int> remap(all.size(), -1);
  for (const auto& t : triangles)
    for (int v : t) remap[static_cast<std::size_t>(v)] = 0;
  PieceMesh mesh;
  mesh.grid_cm = h;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (remap[k] < 0) continue;
    remap[k] = static_cast<int>(mesh.positions.size());
    mesh.positions.push_back(all[k].second->position);
    mesh.dz_cm.push_back(all[k].second->dz_cm);
    mesh.grid.push_back({all[k].first.first, all[k].first.second});
    mesh.outline_param.push_back(all[k].second->outline_param);
  }
  for (auto& t : triangles) {
    mesh.triangles.push_back({remap[static_cast<std::size_t>(t[0])],
                              remap[static_cast<std::size_t>(t[1])],
                              remap[static_cast<std::size_t>(t[2])]});
  }
  // Springs between grid neighbours: structural (4-neighbours), shear
  // (diagonals), bending (two apart, over a present middle node).
  auto add_spring = [&](int a, int b, SpringKind kind) {
    if (a < 0 || b < 0) return;
    const int ra = remap[static_cast<std::size_t>(a)], rb = remap[static_cast<std::size_t>(b)];
    if (ra < 0 || rb < 0) return;
    if (!within(outline, 0.5 * (pos(a) + pos(b)), slack)) return;
    if (reaches_into(wedges.cut, {pos(a), 0.5 * (pos(a) + pos(b)), pos(b)}, 0.05 * h)) return;
    mesh.springs.push_back({ra, rb, kind});
  };
  for (const auto& [key, node] : nodes) {
    (void)node;
    const auto [i, j] = key;
    const int here = at(i, j);
    add_spring(here, at(i + 1, j), SpringKind::kStructural);
    add_spring(here, at(i, j + 1), SpringKind::kStructural);
    add_spring(here, at(i + 1, j + 1), SpringKind::kShear);
    add_spring(at(i + 1, j), at(i, j + 1), SpringKind::kShear);
    // A bending spring spans a middle particle that the mesh keeps.
    const auto kept = [&](int k) { return k >= 0 && remap[static_cast<std::size_t>(k)] >= 0; };
    if (kept(at(i + 1, j))) add_spring(here, at(i + 2, j), SpringKind::kBending);
    if (kept(at(i, j + 1))) add_spring(here, at(i, j + 2), SpringKind::kBending);
  }

  mesh.boundary = outer_boundary(mesh.triangles);
  return mesh;
}

PieceMesh discretize_piece(const Piece& piece, double grid_cm, const DartWedges& wedges) {
  return build_piece_mesh(discretize_nodes(piece, grid_cm), grid_cm, &piece.outline, wedges);
}

std::vector<int> span_particles(const PieceMesh& mesh, const Piece& piece, OutlineSpan span) {
  const std::vector<double> s = vertex_params(piece);
  const double perimeter = s.back();
  const double start = s[static_cast<std::size_t>(span.from)];
  double length = s[static_cast<std::size_t>(span.to)] - start;
  if (length <= 0) length += perimeter;
  const double eps = 1e-6 * std::max(perimeter, 1.0);
  std::vector<std::pair<double, int>> along;
  for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
    if (mesh.outline_param[k] < 0) continue;
    double d = std::fmod(mesh.outline_param[k] - start, perimeter);
    if (d < -eps) d += perimeter;
    if (d > perimeter - eps) d -= perimeter;
    if (d >= -eps && d <= length + eps) along.emplace_back(d, static_cast<int>(k));
  }
  std::sort(along.begin(), along.end());
  std::vector<int> out;
  for (const auto& [d, k] : along) out.push_back(k);
  return out;
}

namespace {

// Each particle's share (0–1) of its side's length along the side.
std::vector<double> side_shares(const PieceMesh& mesh, const std::vector<int>& side) {
  std::vector<double> u(side.size(), 0.0);
  for (std::size_t k = 1; k < side.size(); ++k) {
    u[k] = u[k - 1] + (mesh.positions[static_cast<std::size_t>(side[k])] -
                       mesh.positions[static_cast<std::size_t>(side[k - 1])])
                          .norm();
  }
  for (double& v : u) v /= std::max(u.back(), 1e-12);
  return u;
}

// The median distance between consecutive shares.
double median_step(const std::vector<double>& u) {
  if (u.size() < 2) return 1.0;
  std::vector<double> steps;
  for (std::size_t k = 1; k < u.size(); ++k) steps.push_back(u[k] - u[k - 1]);
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                   steps.end());
  return steps[steps.size() / 2];
}

}  // namespace

std::vector<std::pair<int, int>> pair_seam(const PieceMesh& mesh_a, const std::vector<int>& side_a,
                                           const PieceMesh& mesh_b, const std::vector<int>& side_b,
                                           bool same_direction) {
  if (side_a.empty() || side_b.empty()) return {};
  std::vector<int> b = side_b;
  if (!same_direction) std::reverse(b.begin(), b.end());  // a's start meets b's end
  const std::vector<double> ua = side_shares(mesh_a, side_a), ub = side_shares(mesh_b, b);
  // Each particle's nearest partner by normalised arc length; a pair is kept
  // only when the choice is mutual, so no particle is sewn to two (which a
  // zero-length seam spring could never close against the cloth between them).
  auto nearest = [](const std::vector<double>& from, const std::vector<double>& to) {
    std::vector<std::size_t> out(from.size());
    for (std::size_t k = 0; k < from.size(); ++k) {
      const auto it = std::lower_bound(to.begin(), to.end(), from[k]);
      std::size_t m = static_cast<std::size_t>(it - to.begin());
      if (m == to.size() || (m > 0 && from[k] - to[m - 1] < to[m] - from[k])) --m;
      out[k] = m;
    }
    return out;
  };
  const std::vector<std::size_t> a_to_b = nearest(ua, ub), b_to_a = nearest(ub, ua);
  // And only when they lie at nearly the same share of the seam: where the
  // sides' lengths differ (a gather, ease), index-by-index neighbours drift
  // apart, and a pair there would pack the whole difference into one spot;
  // those particles slide instead (slide_unpaired). Both ends always pair.
  const double tolerance = 0.3 * std::min(median_step(ua), median_step(ub));
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t k = 0; k < ua.size(); ++k) {
    const std::size_t m = a_to_b[k];
    const bool end = (k == 0 && m == 0) || (k + 1 == ua.size() && m + 1 == ub.size());
    if (b_to_a[m] == k && (end || std::abs(ua[k] - ub[m]) <= tolerance)) {
      pairs.emplace_back(side_a[k], b[m]);
    }
  }
  return pairs;
}

std::vector<SeamSlide> slide_unpaired(const PieceMesh& mesh_a, const std::vector<int>& side_a,
                                      const PieceMesh& mesh_b, const std::vector<int>& side_b,
                                      bool same_direction,
                                      const std::vector<std::pair<int, int>>& pairs) {
  if (side_a.size() < 2 || side_b.size() < 2 || pairs.empty()) return {};
  std::vector<int> b = side_b;
  if (!same_direction) std::reverse(b.begin(), b.end());
  const std::vector<double> ua = side_shares(mesh_a, side_a), ub = side_shares(mesh_b, b);
  // The pairs as (index along a, index along b), in order along the seam.
  std::vector<std::pair<std::size_t, std::size_t>> anchors;
  for (const auto& [pa, pb] : pairs) {
    anchors.emplace_back(
        static_cast<std::size_t>(std::find(side_a.begin(), side_a.end(), pa) - side_a.begin()),
        static_cast<std::size_t>(std::find(b.begin(), b.end(), pb) - b.begin()));
  }
  std::sort(anchors.begin(), anchors.end());
  // The ends always pair; a seam that pairs elsewhere only is anchored at its ends too.
  if (anchors.front() != std::pair<std::size_t, std::size_t>{0, 0})
    anchors.insert(anchors.begin(), {0, 0});
  if (anchors.back() != std::pair{side_a.size() - 1, b.size() - 1})
    anchors.emplace_back(side_a.size() - 1, b.size() - 1);
  std::vector<SeamSlide> slides;
  // Between two consecutive pairs, the side with more particles between
  // them slides onto the other (whose particles are then the seam's line;
  // sliding both ways would tie each side to the other and never settle):
  // each keeps its share of the way between the pairs, placed at the same
  // share of the way between the other side's two.
  for (std::size_t i = 0; i + 1 < anchors.size(); ++i) {
    const auto [a0, b0] = anchors[i];
    const auto [a1, b1] = anchors[i + 1];
    const bool a_pulls = a1 - a0 >= b1 - b0;
    for (const bool of_a : {true, false}) {
      const std::vector<int>& own = of_a ? side_a : b;
      const std::vector<int>& other = of_a ? b : side_a;
      const std::vector<double>& u_own = of_a ? ua : ub;
      const std::vector<double>& u_other = of_a ? ub : ua;
      const std::size_t lo_own = of_a ? a0 : b0, hi_own = of_a ? a1 : b1;
      const std::size_t lo_other = of_a ? b0 : a0, hi_other = of_a ? b1 : a1;
      for (std::size_t k = lo_own + 1; k < hi_own; ++k) {
        const double span = u_own[hi_own] - u_own[lo_own];
        const double share = span > 0 ? (u_own[k] - u_own[lo_own]) / span : 0.0;
        const double target = u_other[lo_other] + share * (u_other[hi_other] - u_other[lo_other]);
        std::size_t m = lo_other;
        while (m + 1 < hi_other && u_other[m + 1] <= target) ++m;
        const std::size_t n = std::min(m + 1, hi_other);
        const double length = u_other[n] - u_other[m];
        slides.push_back({of_a, own[k], other[m], other[n],
                          length > 0 ? std::clamp((target - u_other[m]) / length, 0.0, 1.0) : 0.0,
                          of_a == a_pulls});
      }
    }
  }
  return slides;
}

double mesh_area(const PieceMesh& mesh) {
  double area = 0;
  for (const auto& t : mesh.triangles) {
    area += 0.5 * cross(mesh.positions[static_cast<std::size_t>(t[0])],
                        mesh.positions[static_cast<std::size_t>(t[1])],
                        mesh.positions[static_cast<std::size_t>(t[2])]);
  }
  return area;
}

}  // namespace toile
