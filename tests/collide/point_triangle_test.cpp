#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "toile/collide/point_triangle.hpp"

namespace toile {
namespace {

using V = Eigen::Vector3d;

TEST(PlaneCrossingTime, SolvesEquation9) {
  // z = 0.2 plane; from z = 1 down by 2 over the substep: coplanar at t = 0.4.
  const auto t = plane_crossing_time(V(0.3, 0.1, 1.0), V(0.0, 0.5, -2.0), V(5, 5, 0.2), V(0, 0, 3));
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 0.4, 1e-15);
  // Either direction counts.
  const auto up = plane_crossing_time(V(0, 0, -1.0), V(0, 0, 2.0), V(0, 0, 0.2), V(0, 0, 1));
  ASSERT_TRUE(up.has_value());
  EXPECT_NEAR(*up, 0.6, 1e-15);
}

TEST(PlaneCrossingTime, NoCrossingOutsideTheSubstep) {
  EXPECT_FALSE(plane_crossing_time(V(0, 0, 1), V(0, 0, -0.5), V(0, 0, 0), V(0, 0, 1)));
  EXPECT_FALSE(plane_crossing_time(V(0, 0, 1), V(0, 0, 0.5), V(0, 0, 0), V(0, 0, 1)));
}

TEST(PlaneCrossingTime, ParallelMotionIsNotADivisionByZero) {
  EXPECT_FALSE(plane_crossing_time(V(0, 0, 0.0), V(1, 0, 0), V(0, 0, 0), V(0, 0, 1)));
  // Within the tolerance of parallel: 1e-13 of normal motion per metre.
  EXPECT_FALSE(plane_crossing_time(V(0, 0, 1e-14), V(1, 0, -1e-13), V(0, 0, 0), V(0, 0, 1)));
  EXPECT_FALSE(plane_crossing_time(V(0, 0, 1), V(0, 0, 0), V(0, 0, 0), V(0, 0, 1)));
  EXPECT_FALSE(plane_crossing_time(V(0, 0, 1), V(0, 0, -2), V(0, 0, 0), V(0, 0, 0)));
}

TEST(InsideTriangle, BarycentricWithTolerance) {
  const V a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const auto uvw = barycentric(V(0.2, 0.3, 0.7), a, b, c);
  ASSERT_TRUE(uvw.has_value());
  EXPECT_TRUE(uvw->isApprox(V(0.5, 0.2, 0.3)));
  EXPECT_TRUE(inside_triangle(V(0.2, 0.3, 0.0), a, b, c));
  EXPECT_TRUE(inside_triangle(V(0.5, 0.5, 0.0), a, b, c));    // on the hypotenuse
  EXPECT_TRUE(inside_triangle(V(0.5, -1e-9, 0.0), a, b, c));  // within the tolerance
  EXPECT_FALSE(inside_triangle(V(0.5, -1e-4, 0.0), a, b, c));
  EXPECT_FALSE(inside_triangle(V(0.6, 0.6, 0.0), a, b, c));
  // Degenerate: collinear corners.
  EXPECT_FALSE(barycentric(V(0.5, 0, 0), a, b, V(2, 0, 0)));
  EXPECT_FALSE(inside_triangle(V(0.5, 0, 0), a, b, V(2, 0, 0)));
}

TEST(ClosestPointOnTriangle, EachRegionByHand) {
  using F = TriangleFeature;
  const V a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  const auto face = closest_point_and_feature(V(0.5, 0.5, 3), a, b, c);
  EXPECT_TRUE(face.point.isApprox(V(0.5, 0.5, 0)));
  EXPECT_EQ(face.feature, F::kFace);
  EXPECT_EQ(closest_point_and_feature(V(-1, -1, 1), a, b, c).feature, F::kVertexA);
  EXPECT_EQ(closest_point_and_feature(V(3, -0.5, 0), a, b, c).feature, F::kVertexB);
  EXPECT_EQ(closest_point_and_feature(V(-0.1, 3, 0), a, b, c).feature, F::kVertexC);
  const auto ab = closest_point_and_feature(V(1, -1, 1), a, b, c);
  EXPECT_TRUE(ab.point.isApprox(V(1, 0, 0)));
  EXPECT_EQ(ab.feature, F::kEdgeAB);
  const auto bc = closest_point_and_feature(V(2, 2, -1), a, b, c);
  EXPECT_TRUE(bc.point.isApprox(V(1, 1, 0)));
  EXPECT_EQ(bc.feature, F::kEdgeBC);
  const auto ca = closest_point_and_feature(V(-1, 1, 0), a, b, c);
  EXPECT_TRUE(ca.point.isApprox(V(0, 1, 0)));
  EXPECT_EQ(ca.feature, F::kEdgeCA);
  // A degenerate triangle: the nearest point of its longest edge.
  EXPECT_TRUE(closest_point_on_triangle(V(1.5, 1, 0), a, V(1, 0, 0), b).isApprox(V(1.5, 0, 0)));
}

TEST(ClosestPointOnTriangle, NoSampledPointIsNearer) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const V a = V(u(rng), u(rng), u(rng)), b = V(u(rng), u(rng), u(rng)),
            c = V(u(rng), u(rng), u(rng));
    const V p = 2.0 * V(u(rng), u(rng), u(rng));
    const V q = closest_point_on_triangle(p, a, b, c);
    // q lies on the triangle...
    const auto uvw = barycentric(q, a, b, c);
    ASSERT_TRUE(uvw.has_value());
    EXPECT_GE(uvw->minCoeff(), -1e-9);
    EXPECT_LT(std::abs((q - a).dot((b - a).cross(c - a))), 1e-9);
    // ...and no point of a 60 × 60 barycentric grid is nearer.
    double nearest = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 60; ++i) {
      for (int j = 0; i + j <= 60; ++j) {
        const V s = a + (b - a) * (i / 60.0) + (c - a) * (j / 60.0);
        nearest = std::min(nearest, (p - s).norm());
      }
    }
    EXPECT_LE((p - q).norm(), nearest + 1e-12);
  }
}

}  // namespace
}  // namespace toile
