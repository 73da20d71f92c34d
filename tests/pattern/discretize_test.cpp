#include "toile/pattern/discretize.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>

#include <gtest/gtest.h>

#include "toile/geometry/polygon.hpp"

namespace toile {
namespace {

Piece polygon_piece(std::vector<Vec2> outline) {
  Piece p;
  p.name = "p";
  p.outline = std::move(outline);
  return p;
}

Piece square(double x0, double y0, double side) {
  return polygon_piece({{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}});
}

Piece circle(double r, int n) {
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * std::numbers::pi * k / n;
    pts.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  return polygon_piece(pts);
}

double distance_to_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
  double best = 1e300;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 d = poly[i] - poly[j];
    const double t = std::clamp((p - poly[j]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (poly[j] + t * d - p).norm());
  }
  return best;
}

// V − E + F of a triangle mesh, and whether every edge has one or two triangles.
std::pair<int, bool> euler_and_manifold(const PieceMesh& m) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  bool manifold = true;
  for (const auto& [e, n] : edges) manifold = manifold && n <= 2;
  return {static_cast<int>(m.positions.size()) - static_cast<int>(edges.size()) +
              static_cast<int>(m.triangles.size()),
          manifold};
}

TEST(Discretize, OffGridSquareHasTheHandCountedParticlesAndExactArea) {
  // A 30 cm square from (0.5, 0.5) to (30.5, 30.5) on a 2 cm grid: inside
  // grid points at 2…30 (15 × 15). The crossings of the left and bottom
  // sides are nearest to the grid points just outside (x or y = 0, 0.5 cm
  // away): 15 + 15 + 1 corner new particles. Those of the right and top sides
  // are nearest to the inside points at 30 (0.5 cm away), which move onto the
  // sides. So 16 × 16 particles, on an exact 30 × 30 square.
  const Piece p = square(0.5, 0.5, 30);
  const PieceMesh m = discretize_piece(p, 2.0);
  EXPECT_EQ(m.positions.size(), 256u);
  EXPECT_NEAR(mesh_area(m), 900.0, 1e-9);
  EXPECT_EQ(m.triangles.size(), 2u * 15 * 15);
  const auto [euler, manifold] = euler_and_manifold(m);
  EXPECT_EQ(euler, 1);  // a disc
  EXPECT_TRUE(manifold);
  EXPECT_EQ(m.boundary.size(), 4u * 15);
}

TEST(Discretize, CircleKeepsItsAreaAndFollowsTheOutline) {
  const double r = 20, h = 1;
  const Piece p = circle(r, 720);
  const PieceMesh m = discretize_piece(p, h);
  const double polygon_area = outline_area(p.outline);
  EXPECT_NEAR(mesh_area(m), polygon_area, 0.01 * polygon_area);
  // Particles: the lattice points inside, counted independently, plus at
  // most one per grid line crossing on the perimeter's outside.
  int inside = 0;
  for (int j = -25; j <= 25; ++j)
    for (int i = -25; i <= 25; ++i) inside += (i * i + j * j < r * r * 0.9999) ? 1 : 0;
  EXPECT_GE(static_cast<int>(m.positions.size()), inside - 2);
  EXPECT_LE(static_cast<double>(m.positions.size()), inside + 2 * (2 * std::numbers::pi * r) / h);
  // The boundary lies on the outline, and the outline is never more than
  // half a grid spacing from the mesh's boundary.
  for (int b : m.boundary) EXPECT_LT(distance_to_polygon(p.outline, m.positions[b]), 1e-9);
  std::vector<Vec2> loop;
  for (int b : m.boundary) loop.push_back(m.positions[b]);
  for (const Vec2& v : p.outline) EXPECT_LE(distance_to_polygon(loop, v), 0.5 * h);
  const auto [euler, manifold] = euler_and_manifold(m);
  EXPECT_EQ(euler, 1);
  EXPECT_TRUE(manifold);
}

TEST(Discretize, NoDegenerateTrianglesAndSpringsOfEveryKind) {
  // A skirt-like trapezoid with a slanted side and a notch.
  const Piece p = polygon_piece({{0, 0}, {50, 0}, {42, 60}, {26, 60}, {25, 50}, {24, 60}, {8, 60}});
  const PieceMesh m = discretize_piece(p, 2.0);
  for (const auto& t : m.triangles) {
    const Vec2 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
    EXPECT_GT((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x(), 0.01 * 4.0);
  }
  std::map<SpringKind, int> kinds;
  for (const auto& s : m.springs) ++kinds[s.kind];
  EXPECT_GT(kinds[SpringKind::kStructural], 500);
  EXPECT_GT(kinds[SpringKind::kShear], 500);
  EXPECT_GT(kinds[SpringKind::kBending], 400);
  // Structural springs join grid neighbours only.
  for (const auto& s : m.springs) {
    if (s.kind != SpringKind::kStructural) continue;
    EXPECT_EQ(std::abs(m.grid[s.a][0] - m.grid[s.b][0]) + std::abs(m.grid[s.a][1] - m.grid[s.b][1]),
              1);
  }
  // The notch (2 cm wide at the top, 10 deep) is not bridged where it is
  // wider than half a grid spacing (y > 55; springs may cross its narrow tip).
  for (const auto& s : m.springs) {
    const Vec2 mid = 0.5 * (m.positions[s.a] + m.positions[s.b]);
    const bool in_notch = mid.y() > 55.5 && std::abs(mid.x() - 25) < 0.5;
    EXPECT_FALSE(in_notch) << mid.transpose();
  }
}

TEST(Discretize, SpanParticlesRunAlongTheEdgeAndSeamsPairEndToEnd) {
  const Piece a = square(0.5, 0.5, 30), b = square(0.5, 0.5, 30);
  const PieceMesh ma = discretize_piece(a, 2.0), mb = discretize_piece(b, 2.0);
  // Right side of a (vertex 1 → 2) and left side of b (vertex 3 → 0).
  const std::vector<int> ra = span_particles(ma, a, {1, 2});
  const std::vector<int> lb = span_particles(mb, b, {3, 0});
  ASSERT_EQ(ra.size(), 16u);
  ASSERT_EQ(lb.size(), 16u);
  EXPECT_NEAR(ma.positions[ra.front()].y(), 0.5, 1e-12);
  EXPECT_NEAR(ma.positions[ra.back()].y(), 30.5, 1e-12);
  for (int k : ra) EXPECT_NEAR(ma.positions[k].x(), 30.5, 1e-12);
  // a's start (bottom right) meets b's end (bottom left): pairs at equal y.
  const auto pairs = pair_seam(ma, ra, mb, lb, false);
  ASSERT_EQ(pairs.size(), 16u);
  for (const auto& [pa, pb] : pairs) {
    EXPECT_NEAR(ma.positions[pa].y(), mb.positions[pb].y(), 1e-9);
  }
  // The whole outline as one span starting at vertex 2.
  EXPECT_EQ(span_particles(ma, a, {2, 2}).size(), 60u);
}

// A 40 × 30 cm piece with a waist dart in its top edge, `width` cm across
// at the top and 12 cm deep, its apex at (20, 18); the dart's legs are
// edges 3 → 4 and 4 → 5 (apex 4).
Garment darted(double width) {
  Piece p = polygon_piece({{0, 0},
                           {40, 0},
                           {40, 30},
                           {20 + 0.5 * width, 30},
                           {20, 18},
                           {20 - 0.5 * width, 30},
                           {0, 30}});
  Garment g;
  g.name = "darted";
  g.pieces = {p};
  g.seams = {{"dart", {"p", {3, 4}}, {"p", {4, 5}}, false}};
  return g;
}

TEST(Darts, AreSeamsOfTwoSpansOfOnePieceMeetingAtAVertex) {
  const Garment g = darted(4.0);
  const std::optional<Dart> dart = dart_of(g.pieces[0], g.seams[0]);
  ASSERT_TRUE(dart);
  EXPECT_EQ(dart->apex(), Vec2(20, 18));
  EXPECT_EQ(dart->leg_a.back(), Vec2(22, 30));  // each leg from the apex outward
  EXPECT_EQ(dart->leg_b.back(), Vec2(18, 30));
  // Closing turns leg b (toward (−2, 12)) onto leg a (toward (2, 12)):
  // clockwise by twice atan(2/12).
  EXPECT_NEAR(dart->closing_angle(), -2 * std::atan(2.0 / 12.0), 1e-12);
  // Spans that share no vertex, or lie on two pieces, are no dart.
  EXPECT_FALSE(dart_of(g.pieces[0], Seam{"s", {"p", {0, 1}}, {"p", {2, 3}}, false}));
  EXPECT_FALSE(dart_of(g.pieces[0], Seam{"s", {"p", {3, 4}}, {"q", {4, 5}}, false}));
}

// The grid cuts a dart where it is at least 1.5 spacings wide and bridges
// it nearer its apex: a 4 cm dart 12 cm deep is 3 cm wide 9 cm up its legs
// from the apex; a 1.5 cm dart is bridged all the way.
TEST(Darts, AreCutWhereTheGridCanAndBridgedNearTheirApex) {
  const double h = 2.0;
  const Garment wide = darted(4.0);
  const DartWedges w = dart_wedges(wide, wide.pieces[0], h);
  ASSERT_EQ(w.cut.size(), 1u);
  ASSERT_EQ(w.bridged.size(), 1u);
  const double cut_from_y =
      std::min_element(w.cut[0].begin(), w.cut[0].end(), [](auto& a, auto& b) {
        return a.y() < b.y();
      })->y();
  EXPECT_NEAR(cut_from_y, 18 + 0.75 * 12, 0.15);
  const Garment narrow = darted(1.5);
  const DartWedges n = dart_wedges(narrow, narrow.pieces[0], h);
  EXPECT_TRUE(n.cut.empty());
  ASSERT_EQ(n.bridged.size(), 1u);

  // Meshed: no triangle reaches into the cut part; the bridged part is
  // covered, so the mesh has one boundary, the outline's (with the cut
  // part's notch), and no hole.
  for (const Garment* g : {&wide, &narrow}) {
    const DartWedges wedges = dart_wedges(*g, g->pieces[0], h);
    const PieceMesh m = discretize_piece(g->pieces[0], h, wedges);
    for (const auto& t : m.triangles) {
      const Vec2 c = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0;
      for (const auto& cut : wedges.cut) EXPECT_FALSE(geometry::polygon_contains(cut, c));
    }
    std::map<std::pair<int, int>, int> uses;
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
    std::size_t boundary_edges = 0;
    for (const auto& [e, n_uses] : uses) boundary_edges += n_uses == 1;
    EXPECT_EQ(boundary_edges, m.boundary.size());  // one loop holds every boundary edge
    // The bridged tip is covered: a point on the dart's middle line 1 cm
    // from its apex lies in a triangle.
    const Vec2 tip(20, 19);
    bool covered = false;
    for (const auto& t : m.triangles) {
      covered =
          covered ||
          geometry::polygon_contains(
              std::vector<Vec2>{m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]}, tip);
    }
    EXPECT_TRUE(covered);
  }
}

}  // namespace
}  // namespace toile
