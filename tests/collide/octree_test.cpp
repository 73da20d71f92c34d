#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "collide/collide_test_util.hpp"
#include "toile/collide/octree.hpp"

namespace toile {
namespace {

using V = Eigen::Vector3d;

// Independent reference for triangle–box overlap: clip the triangle against
// the box's six planes (Sutherland–Hodgman); they overlap when a piece is left.
bool clipped_overlap(const V& a, const V& b, const V& c, const Eigen::AlignedBox3d& box) {
  std::vector<V> polygon = {a, b, c};
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const double bound = side ? box.max()[axis] : box.min()[axis];
      const auto keep = [&](const V& p) { return side ? p[axis] <= bound : p[axis] >= bound; };
      std::vector<V> next;
      for (std::size_t i = 0; i < polygon.size(); ++i) {
        const V& p = polygon[i];
        const V& q = polygon[(i + 1) % polygon.size()];
        if (keep(p)) next.push_back(p);
        if (keep(p) != keep(q)) {
          const double t = (bound - p[axis]) / (q[axis] - p[axis]);
          next.push_back(p + t * (q - p));
        }
      }
      polygon = std::move(next);
      if (polygon.empty()) return false;
    }
  }
  return true;
}

TEST(TriangleBoxOverlap, AgreesWithClipping) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::AlignedBox3d box(V(-0.3, -0.2, -0.4), V(0.25, 0.3, 0.1));
  int overlaps = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const V center = 0.6 * V(u(rng), u(rng), u(rng));
    const double size = 0.6 * std::abs(u(rng));
    const V a = center + size * V(u(rng), u(rng), u(rng));
    const V b = center + size * V(u(rng), u(rng), u(rng));
    const V c = center + size * V(u(rng), u(rng), u(rng));
    const bool expected = clipped_overlap(a, b, c, box);
    overlaps += expected;
    EXPECT_EQ(triangle_box_overlap(a, b, c, box), expected) << "trial " << trial;
  }
  EXPECT_GT(overlaps, 2000);  // both outcomes well represented
  EXPECT_LT(overlaps, 18000);
}

TEST(TriangleBoxOverlap, CasesByHand) {
  const Eigen::AlignedBox3d unit(V(0, 0, 0), V(1, 1, 1));
  // Slices through the box with every vertex outside it.
  EXPECT_TRUE(triangle_box_overlap(V(-5, -5, 0.5), V(5, -5, 0.5), V(0, 5, 0.5), unit));
  // Its bounding box overlaps the box's, but it passes the corner (1, 1, 1) by.
  EXPECT_FALSE(triangle_box_overlap(V(2, 0.5, 1.6), V(0.5, 2, 1.6), V(1.6, 1.6, 0.5), unit));
  // Touching a face counts (closed sets).
  EXPECT_TRUE(triangle_box_overlap(V(1, 0.2, 0.2), V(2, 0.2, 0.8), V(2, 0.8, 0.2), unit));
}

TEST(Octree, QueryFindsEveryOverlappingTriangleOnce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  TriangleMesh mesh;
  for (int t = 0; t < 2000; ++t) {
    const V center(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) {
      mesh.positions.push_back(center + 0.05 * V(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
    }
    mesh.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  const Octree tree(mesh, {5, 4});
  EXPECT_LE(tree.depth(), 5);
  EXPECT_GT(tree.depth(), 2);
  EXPECT_GT(tree.leaf_count(), 64);
  EXPECT_GT(tree.mean_triangles_per_leaf(), 0.0);

  std::vector<int> found;
  std::int64_t returned = 0, overlapping = 0;
  for (int q = 0; q < 300; ++q) {
    const V lo(u(rng), u(rng), u(rng));
    const Eigen::AlignedBox3d box(lo, lo + 0.15 * V(u(rng), u(rng), u(rng)));
    found.assign({-7});  // appended after what is there
    tree.query(box, found);
    ASSERT_EQ(found.front(), -7);
    const std::vector<int> got(found.begin() + 1, found.end());
    EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
    EXPECT_EQ(std::adjacent_find(got.begin(), got.end()), got.end());
    for (int t = 0; t < mesh.triangle_count(); ++t) {
      const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
      if (clipped_overlap(mesh.positions[static_cast<std::size_t>(tri[0])],
                          mesh.positions[static_cast<std::size_t>(tri[1])],
                          mesh.positions[static_cast<std::size_t>(tri[2])], box)) {
        ++overlapping;
        EXPECT_TRUE(std::binary_search(got.begin(), got.end(), t))
            << "query " << q << " triangle " << t;
      }
    }
    returned += static_cast<std::int64_t>(got.size());
  }
  // The tree prunes: a query returns a few percent of the triangles.
  EXPECT_GT(overlapping, 100);
  EXPECT_LT(returned, 300 * mesh.triangle_count() / 50);
}

TEST(Octree, DefaultDepthFollowsTheMeanEdge) {
  // Icosphere level 4 of radius 0.5 m: mean edge ≈ 3.9 cm, root ≈ 1 m, so
  // 1 / (4 · 0.039) ≈ 6.4 → depth 3.
  const TriangleMesh sphere = test::icosphere(4, 0.5);
  const Octree tree(sphere);
  EXPECT_EQ(tree.depth(), 3);
  std::vector<int> all;
  tree.query(Eigen::AlignedBox3d(V::Constant(-1), V::Constant(1)), all);
  EXPECT_EQ(static_cast<int>(all.size()), sphere.triangle_count());
  std::vector<int> none;
  tree.query(Eigen::AlignedBox3d(V::Constant(2), V::Constant(3)), none);
  EXPECT_TRUE(none.empty());
  // The empty mesh: an empty tree.
  const TriangleMesh empty;
  const Octree nothing(empty);
  nothing.query(Eigen::AlignedBox3d(V::Constant(-1), V::Constant(1)), none);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace toile
