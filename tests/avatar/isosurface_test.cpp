#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "avatar/body_checks.hpp"
#include "toile/avatar/isosurface.hpp"

namespace toile {
namespace {

constexpr double kPi = 3.14159265358979323846;

ScalarGrid sample(const std::function<double(const Eigen::Vector3d&)>& f, double half_extent,
                  double cell) {
  ScalarGrid grid;
  grid.cell = cell;
  grid.origin = Eigen::Vector3d::Constant(-half_extent);
  grid.nx = grid.ny = grid.nz = static_cast<int>(std::ceil(2 * half_extent / cell)) + 1;
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i)
        grid.values.push_back(static_cast<float>(f(grid.origin + cell * Eigen::Vector3d(i, j, k))));
  return grid;
}

double sphere(const Eigen::Vector3d& p) {
  return p.norm() - 0.3;
}

TEST(Polygonize, SphereIsClosedOutwardAndOnTheSurface) {
  const TriangleMesh m = polygonize(sample(sphere, 0.4, 0.02));
  const auto topo = testing::topology(m);
  EXPECT_TRUE(topo.closed_oriented);
  EXPECT_EQ(topo.euler, 2);
  // Linear interpolation of |p| − r along a cell edge errs by at most
  // h² / (8 r) · 2 (two edge directions at once) ≈ 0.3 mm here.
  for (const auto& p : m.positions) EXPECT_NEAR(p.norm(), 0.3, 0.0005);
  // The inscribed polyhedron's volume is a little below the ball's.
  const double ball = 4.0 / 3.0 * kPi * 0.3 * 0.3 * 0.3;
  EXPECT_GT(testing::signed_volume(m), 0.98 * ball);
  EXPECT_LT(testing::signed_volume(m), ball);
}

TEST(Polygonize, TorusHasGenusOne) {
  auto torus = [](const Eigen::Vector3d& p) {
    const double q = std::hypot(p.x(), p.z()) - 0.25;
    return std::hypot(q, p.y()) - 0.08;
  };
  const TriangleMesh m = polygonize(sample(torus, 0.4, 0.02));
  const auto topo = testing::topology(m);
  EXPECT_TRUE(topo.closed_oriented);
  EXPECT_EQ(topo.euler, 0);
  EXPECT_GT(testing::signed_volume(m), 0.0);
}

TEST(KeepLargestComponent, DropsTheSmallerBall) {
  auto two_balls = [](const Eigen::Vector3d& p) {
    return std::min((p - Eigen::Vector3d(-0.15, 0, 0)).norm() - 0.15,
                    (p - Eigen::Vector3d(0.25, 0, 0)).norm() - 0.08);
  };
  TriangleMesh m = polygonize(sample(two_balls, 0.4, 0.02));
  EXPECT_EQ(testing::topology(m).euler, 4);
  keep_largest_component(m);
  EXPECT_EQ(testing::topology(m).euler, 2);
  for (const auto& p : m.positions)
    EXPECT_NEAR((p - Eigen::Vector3d(-0.15, 0, 0)).norm(), 0.15, 0.002);
}

double mean_radius(const TriangleMesh& m) {
  double sum = 0;
  for (const auto& p : m.positions) sum += p.norm();
  return sum / m.vertex_count();
}

// Taubin's point: λ|μ smoothing keeps the size where plain Laplacian
// smoothing (μ = 0) shrinks the sphere.
TEST(TaubinSmooth, KeepsTheSphereWhereLaplacianShrinksIt) {
  const TriangleMesh original = polygonize(sample(sphere, 0.4, 0.03));
  TriangleMesh taubin = original, laplacian = original;
  taubin_smooth(taubin, 20);
  taubin_smooth(laplacian, 20, 0.5, 0.0);
  const double r0 = mean_radius(original);
  EXPECT_NEAR(mean_radius(taubin), r0, 0.003 * r0);
  EXPECT_LT(mean_radius(laplacian), r0 - 0.01 * r0);
  // Smoothing evens the radii out.
  double spread0 = 0, spread1 = 0;
  for (int v = 0; v < original.vertex_count(); ++v) {
    spread0 += std::abs(original.positions[static_cast<size_t>(v)].norm() - r0);
    spread1 += std::abs(taubin.positions[static_cast<size_t>(v)].norm() - mean_radius(taubin));
  }
  EXPECT_LT(spread1, spread0);
}

}  // namespace
}  // namespace toile
