#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "toile/error.hpp"
#include "toile/render/camera.hpp"

namespace toile::render {
namespace {

using V = Eigen::Vector3d;

Eigen::Vector3d project(const Camera& camera, double aspect, const V& point) {
  const Eigen::Vector4d clip =
      projection_matrix(camera, aspect) * view_matrix(camera) * point.homogeneous();
  return clip.head<3>() / clip.w();
}

TEST(ViewMatrix, PutsTheEyeAtTheOriginLookingDownMinusZ) {
  Camera camera;
  camera.eye = V(1, 2, 3);
  camera.target = V(1, 2, -7);
  const Eigen::Matrix4d view = view_matrix(camera);
  EXPECT_NEAR(((view * camera.eye.homogeneous()).head<3>()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(((view * camera.target.homogeneous()).head<3>() - V(0, 0, -10)).norm(), 0.0, 1e-12);
  // +x of the world is the image's right when looking down −z.
  EXPECT_NEAR(((view * V(2, 2, 3).homogeneous()).head<3>() - V(1, 0, 0)).norm(), 0.0, 1e-12);
}

TEST(ViewMatrix, RefusesDegenerateCameras) {
  Camera camera;
  camera.target = camera.eye;
  EXPECT_THROW(view_matrix(camera), InputError);
  camera.eye = V(0, 5, 0);
  camera.target = V::Zero();
  EXPECT_THROW(view_matrix(camera), InputError);  // up ∥ view direction
}

TEST(ProjectionMatrix, MapsTheFieldOfViewEdgeToTheImageEdge) {
  Camera camera;
  camera.eye = V(0, 0, 0);
  camera.target = V(0, 0, -1);
  camera.fov_y_degrees = 60.0;
  camera.near_m = 0.5;
  camera.far_m = 10.0;
  const double t = std::tan(std::numbers::pi / 6.0);
  EXPECT_NEAR(project(camera, 2.0, V(0, 3 * t, -3)).y(), 1.0, 1e-12);
  EXPECT_NEAR(project(camera, 2.0, V(6 * t, 0, -3)).x(), 1.0, 1e-12);
  EXPECT_NEAR(project(camera, 2.0, V(0, 0, -0.5)).z(), -1.0, 1e-12);
  EXPECT_NEAR(project(camera, 2.0, V(0, 0, -10)).z(), 1.0, 1e-12);
  EXPECT_THROW(projection_matrix(camera, 0.0), InputError);
  camera.near_m = 0.0;
  EXPECT_THROW(projection_matrix(camera, 1.0), InputError);
}

TEST(OrbitCamera, NamedViewsLookFromTheirSides) {
  const Eigen::AlignedBox3d box(V(-0.2, 0, -0.1), V(0.2, 1.8, 0.1));
  const V centre = box.center();
  const auto direction = [&](View view) {
    return (view_camera(box, view, 1.0).eye - centre).normalized();
  };
  EXPECT_NEAR((direction(View::front) - V(0, 0, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((direction(View::back) - V(0, 0, -1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((direction(View::left) - V(1, 0, 0)).norm(), 0.0, 1e-12);  // body's left is +x
  EXPECT_NEAR((direction(View::right) - V(-1, 0, 0)).norm(), 0.0, 1e-12);
  const V three_quarter = direction(View::three_quarter);
  EXPECT_GT(three_quarter.x(), 0.0);
  EXPECT_NEAR(three_quarter.x(), three_quarter.z(), 1e-12);
  EXPECT_NEAR(std::asin(three_quarter.y()) * 180.0 / std::numbers::pi, 15.0, 1e-9);
  EXPECT_EQ(view_name(View::three_quarter), "three_quarter");
  for (View view : all_views) EXPECT_EQ(view_camera(box, view, 1.0).target, centre);
}

// Every corner inside the image with the margin, and one on its bound: the
// nearest eye that frames the box.
TEST(OrbitCamera, FitsTheBoxTightlyWithTheMargin) {
  const Eigen::AlignedBox3d box(V(-0.3, 0.0, -0.15), V(0.3, 1.7, 0.2));
  const double margin = 1.1;
  for (const double aspect : {0.75, 1.0, 1.5}) {
    for (const double azimuth : {0.0, 30.0, 90.0, 200.0}) {
      for (const double elevation : {0.0, 20.0, -10.0}) {
        const Camera camera = orbit_camera(box, azimuth, elevation, aspect, 30.0, margin);
        double extent = 0.0;
        for (int i = 0; i < 8; ++i) {
          const V ndc =
              project(camera, aspect, box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
          extent = std::max({extent, std::abs(ndc.x()), std::abs(ndc.y())});
          EXPECT_GT(ndc.z(), -1.0);  // inside the depth range
          EXPECT_LT(ndc.z(), 1.0);
        }
        EXPECT_NEAR(extent, 1.0 / margin, 1e-9) << aspect << " " << azimuth << " " << elevation;
      }
    }
  }
}

TEST(OrbitCamera, RefusesBadArguments) {
  const Eigen::AlignedBox3d box(V(0, 0, 0), V(1, 1, 1));
  EXPECT_THROW(orbit_camera(Eigen::AlignedBox3d(), 0, 0, 1), InputError);
  EXPECT_THROW(orbit_camera(box, 0, 90, 1), InputError);
  EXPECT_THROW(orbit_camera(box, 0, 0, 1, 30, 0.9), InputError);
  EXPECT_THROW(orbit_camera(box, 0, 0, -1), InputError);
}

}  // namespace
}  // namespace toile::render
