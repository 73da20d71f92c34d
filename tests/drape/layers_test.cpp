#include <gtest/gtest.h>

#include <vector>

#include "collide/collide_test_util.hpp"
#include "toile/drape/layers.hpp"

namespace toile {
namespace {

using V = Eigen::Vector3d;

// An open tube round the box |x|, |z| ≤ 0.2, 0 ≤ y ≤ 1.6 (a stand-in body),
// 2 cm out, 0.5 ≤ y ≤ 1.2, 4 × 4 quads a side,
// its triangles wound at random (as pieces placed by their own 3D frames
// can be).
ClothModel tube_cloth() {
  ClothModel cloth;
  const int around = 16, rows = 4;
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i < around; ++i) {
      const int side = i / 4;
      const double s = -0.22 + 0.44 * (i % 4) / 4.0;
      const double y = 0.5 + 0.7 * j / rows;
      const V corners[4] = {V(s, y, 0.22), V(0.22, y, -s), V(-s, y, -0.22), V(-0.22, y, s)};
      cloth.positions.push_back(corners[side]);
    }
  }
  cloth.uv_cm.assign(cloth.positions.size(), Eigen::Vector2d::Zero());
  cloth.piece.assign(cloth.positions.size(), 0);
  unsigned flip = 12345;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < around; ++i) {
      const int a = j * around + i, b = j * around + (i + 1) % around, c = a + around,
                d = b + around;
      for (std::array<int, 3> t : {std::array<int, 3>{a, b, d}, std::array<int, 3>{a, d, c}}) {
        flip = flip * 1103515245u + 12345u;
        if ((flip >> 16) & 1u) std::swap(t[1], t[2]);
        Triangle tri;
        tri.v = t;
        tri.uv_cm.fill(Eigen::Vector2d::Zero());
        cloth.triangles.push_back(tri);
      }
    }
  }
  return cloth;
}

TEST(Layers, OutwardWindingFacesEveryTriangleAwayFromTheBody) {
  const BodyCollider body(test::box_mesh(V(-0.2, 0.0, -0.2), V(0.2, 1.6, 0.2)));
  const ClothModel tube = tube_cloth();
  const std::vector<signed char> outward = outward_winding(tube, body);
  ASSERT_EQ(outward.size(), tube.triangles.size());
  int flipped = 0;
  for (std::size_t t = 0; t < tube.triangles.size(); ++t) {
    const auto& v = tube.triangles[t].v;
    const V a = tube.positions[v[0]], b = tube.positions[v[1]], c = tube.positions[v[2]];
    const V n = outward[t] * (b - a).cross(c - a);
    V from_axis = (a + b + c) / 3.0;
    from_axis.y() = 0.0;
    EXPECT_GT(n.dot(from_axis), 0.0) << "triangle " << t;
    if (outward[t] < 0) ++flipped;
  }
  EXPECT_GT(flipped, 0);  // the random winding was there to fix
  // The surface is wound so: a point between tube and body is under it.
  const TriangleMesh surface = outward_layer_surface(tube, body);
  const BodyCollider layer(surface);
  EXPECT_LT(layer.signed_distance(V(0.0, 0.8, 0.21), 0.1), 0.0);
  EXPECT_GT(layer.signed_distance(V(0.0, 0.8, 0.25), 0.1), 0.0);
  EXPECT_GT(layer.signed_distance(V(0.0, 0.4, 0.21), 0.2), 0.0);  // below its hem: outside
}

TEST(Layers, CrossingsBetweenCountOnlyPairsAcrossTheLayers) {
  // The outer layer: one triangle in z = 0. Beneath: a triangle that
  // pierces it, one far away, and two that cross each other (within the
  // layer beneath, not counted).
  TriangleMesh outer;
  outer.positions = {V(-1, -1, 0), V(1, -1, 0), V(0, 1, 0)};
  outer.triangles = {{0, 1, 2}};
  TriangleMesh beneath;
  beneath.positions = {V(0, 0, -1),  V(0.2, 0, 1),  V(-0.2, 0, 1),  V(5, 5, 5),
                       V(6, 5, 5),   V(5, 6, 5),    V(9, 0, -1),    V(9.2, 0, 1),
                       V(8.8, 0, 1), V(8, -1, 0.5), V(10, -1, 0.5), V(9, 1, 0.5)};
  beneath.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {9, 10, 11}};
  const std::vector<TriangleMesh> layers{beneath};
  EXPECT_EQ(crossings_between(outer, layers), 1);
  EXPECT_EQ(crossings_between(outer, {}), 0);
}

}  // namespace
}  // namespace toile
