// self_intersecting_pairs: analytic cases, a reference that tests every pair
// and every edge with a crossing test of its own (a ray–triangle solve, not
// signs of volumes), and invariance under rigid motions and scale.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "mesh/mesh_test_util.hpp"
#include "toile/mesh/self_intersection.hpp"

namespace toile {
namespace {

using V = Eigen::Vector3d;
using Pairs = std::vector<std::array<int, 2>>;

// T1 in the plane z = 0; at y = -0.5 it spans x from -0.75 to 0.75.
TriangleMesh flat_and(const std::array<V, 3>& other) {
  TriangleMesh m;
  m.positions = {V(-1, -1, 0), V(1, -1, 0), V(0, 1, 0), other[0], other[1], other[2]};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  return m;
}

TEST(SelfIntersection, AnEdgeThroughATriangleIsOneCrossingPair) {
  // The upright triangle's lower edge pierces the flat one at (0, -0.5, 0).
  const TriangleMesh m = flat_and({V(0, -0.5, -1), V(0, -0.5, 1), V(0, 2, 0)});
  EXPECT_EQ(self_intersecting_pairs(m), (Pairs{{0, 1}}));
  // Three units to the side, it misses.
  EXPECT_TRUE(
      self_intersecting_pairs(flat_and({V(3, -0.5, -1), V(3, -0.5, 1), V(3, 2, 0)})).empty());
}

TEST(SelfIntersection, TouchingIsNotCrossing) {
  // An end on the other's plane, inside it.
  EXPECT_TRUE(
      self_intersecting_pairs(flat_and({V(0, -0.5, 0), V(0, -0.5, 1), V(0, 1, 1)})).empty());
  // Through the flat triangle's edge (y = -1), not its inside.
  EXPECT_TRUE(self_intersecting_pairs(flat_and({V(0, -1, -1), V(0, -1, 1), V(0, -3, 0)})).empty());
  // Coplanar and overlapping.
  EXPECT_TRUE(
      self_intersecting_pairs(flat_and({V(-0.5, 0, 0), V(0.5, 0, 0), V(0, 0.5, 0)})).empty());
}

TEST(SelfIntersection, NeighboursCrossWhenTheyMeetBeyondTheirVertex) {
  // The second triangle shares vertex 0, and its edge 3-4 pierces the first
  // at (0.2, 0, 0): folded through it.
  TriangleMesh m;
  m.positions = {V(-1, -1, 0), V(1, -1, 0), V(0, 1, 0), V(0.2, 0, -1), V(0.2, 0, 1)};
  m.triangles = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_EQ(self_intersecting_pairs(m), (Pairs{{0, 1}}));
  // Raised above the plane, it only touches the first at the vertex.
  m.positions[3] = V(0.2, 0, 0.5);
  m.positions[4] = V(0.4, 0, 1);
  EXPECT_TRUE(self_intersecting_pairs(m).empty());
  // The same corner under an index of its own changes nothing.
  m.positions[3] = V(0.2, 0, -1);
  m.positions[4] = V(0.2, 0, 1);
  m.positions.push_back(m.positions[0]);
  m.triangles[1] = {5, 3, 4};
  EXPECT_EQ(self_intersecting_pairs(m), (Pairs{{0, 1}}));
  // Two triangles on one edge, one folded flat onto the other: touching.
  m.triangles = {{0, 1, 2}, {1, 0, 2}};
  EXPECT_TRUE(self_intersecting_pairs(m).empty());
}

TEST(SelfIntersection, ClosedAndFlatMeshesHaveNone) {
  EXPECT_TRUE(self_intersecting_pairs(testing::box(V(2, 3, 4))).empty());
  EXPECT_TRUE(self_intersecting_pairs(testing::grid(20, 1.0, 0.0)).empty());
  EXPECT_TRUE(self_intersecting_pairs(TriangleMesh{}).empty());
}

// The reference: whether segment pq meets triangle abc inside, from
// p + t (q - p) = a + u (b - a) + v (c - a) solved by Cramer's rule.
bool segment_meets(const V& p, const V& q, const V& a, const V& b, const V& c) {
  const V d = q - p, e1 = b - a, e2 = c - a, h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-15) return false;
  const V s = p - a;
  const double u = s.dot(h) / det;
  const V k = s.cross(e1);
  const double v = d.dot(k) / det, t = e2.dot(k) / det;
  return t > 0 && t < 1 && u > 0 && v > 0 && u + v < 1;
}

Pairs every_pair_reference(const TriangleMesh& m) {
  Pairs pairs;
  const auto x = [&](int i) { return m.positions[static_cast<std::size_t>(i)]; };
  for (int i = 0; i < m.triangle_count(); ++i) {
    for (int j = i + 1; j < m.triangle_count(); ++j) {
      const auto& s = m.triangles[static_cast<std::size_t>(i)];
      const auto& t = m.triangles[static_cast<std::size_t>(j)];
      // Triangles on one edge never cross; an edge at a shared vertex meets
      // the other triangle only there (at t = 0 or 1, where rounding would
      // decide), so it is not asked.
      int shared = 0;
      for (int a : s)
        for (int b : t) shared += static_cast<int>(a == b);
      if (shared >= 2) continue;
      const auto at_shared = [&](int a, int b, const std::array<int, 3>& other) {
        for (int o : other) {
          if (o == a || o == b) return true;
        }
        return false;
      };
      bool met = false;
      for (int k = 0; k < 3 && !met; ++k) {
        if (!at_shared(s[k], s[(k + 1) % 3], t))
          met = segment_meets(x(s[k]), x(s[(k + 1) % 3]), x(t[0]), x(t[1]), x(t[2]));
        if (!met && !at_shared(t[k], t[(k + 1) % 3], s))
          met = segment_meets(x(t[k]), x(t[(k + 1) % 3]), x(s[0]), x(s[1]), x(s[2]));
      }
      if (met) pairs.push_back({i, j});
    }
  }
  return pairs;
}

// Small random triangles in a unit cube, some sharing vertices.
TriangleMesh random_soup(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> at(0.0, 1.0), near(-0.12, 0.12);
  TriangleMesh m;
  for (int i = 0; i < count; ++i) {
    // Every fourth triangle shares the last vertex of the one before and
    // lies around it, so neighbours fold through each other often.
    const bool neighbour = i % 4 == 3;
    const int first = m.vertex_count();
    const V centre = neighbour ? m.positions.back() : V(at(rng), at(rng), at(rng));
    for (int k = 0; k < 3; ++k) m.positions.push_back(centre + V(near(rng), near(rng), near(rng)));
    m.triangles.push_back({neighbour ? first - 1 : first, first + 1, first + 2});
  }
  return m;
}

TEST(SelfIntersection, FindsWhatTestingEveryPairFinds) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const TriangleMesh m = random_soup(seed, 400);
    const Pairs want = every_pair_reference(m);
    // The soup is dense enough to cross often, neighbours too.
    EXPECT_GT(want.size(), 20u);
    const auto neighbours = std::count_if(
        want.begin(), want.end(), [](const auto& p) { return p[1] == p[0] + 1 && p[1] % 4 == 3; });
    EXPECT_GE(neighbours, 3) << "seed " << seed;
    EXPECT_EQ(self_intersecting_pairs(m), want) << "seed " << seed;
  }
}

TEST(SelfIntersection, SamePairsAfterARigidMotionAndAScale) {
  const TriangleMesh m = random_soup(7, 300);
  TriangleMesh moved = m;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, V(1, 2, 3).normalized()).toRotationMatrix();
  for (V& p : moved.positions) p = 0.01 * (r * p) + V(100, -50, 3);
  EXPECT_EQ(self_intersecting_pairs(moved), self_intersecting_pairs(m));
}

}  // namespace
}  // namespace toile
