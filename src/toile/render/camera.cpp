#include "toile/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "toile/error.hpp"

namespace toile::render {
namespace {

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

void check_fov_and_aspect(double fov_y_degrees, double aspect) {
  if (!(fov_y_degrees > 0.0 && fov_y_degrees < 180.0)) {
    throw InputError("camera: vertical field of view " + std::to_string(fov_y_degrees) +
                     "° is not in (0°, 180°)");
  }
  if (!(aspect > 0.0) || !std::isfinite(aspect)) {
    throw InputError("camera: image aspect ratio " + std::to_string(aspect) + " is not > 0");
  }
}

}  // namespace

Eigen::Matrix4d view_matrix(const Camera& camera) {
  const Eigen::Vector3d back = camera.eye - camera.target;  // camera +z
  if (!(back.norm() > 0.0) || !back.allFinite()) {
    throw InputError("camera: the eye is at the target, or not finite");
  }
  const Eigen::Vector3d z = back.normalized();
  const Eigen::Vector3d x_unnormalized = camera.up.cross(z);
  if (!(x_unnormalized.norm() > 1e-9 * camera.up.norm())) {
    throw InputError("camera: the up vector is parallel to the view direction");
  }
  const Eigen::Vector3d x = x_unnormalized.normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = x.transpose();
  view.block<1, 3>(1, 0) = y.transpose();
  view.block<1, 3>(2, 0) = z.transpose();
  view.block<3, 1>(0, 3) = -view.block<3, 3>(0, 0) * camera.eye;
  return view;
}

Eigen::Matrix4d projection_matrix(const Camera& camera, double aspect) {
  check_fov_and_aspect(camera.fov_y_degrees, aspect);
  const double n = camera.near_m;
  const double f = camera.far_m;
  if (!(n > 0.0 && f > n) || !std::isfinite(f)) {
    throw InputError("camera: clipping distances near " + std::to_string(n) + " m, far " +
                     std::to_string(f) + " m are not 0 < near < far");
  }
  // gluPerspective's matrix.
  const double cot = 1.0 / std::tan(radians(camera.fov_y_degrees) / 2.0);
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = cot / aspect;
  projection(1, 1) = cot;
  projection(2, 2) = (f + n) / (n - f);
  projection(2, 3) = 2.0 * f * n / (n - f);
  projection(3, 2) = -1.0;
  return projection;
}

Camera orbit_camera(const Eigen::AlignedBox3d& box, double azimuth_degrees,
                    double elevation_degrees, double aspect, double fov_y_degrees, double margin) {
  check_fov_and_aspect(fov_y_degrees, aspect);
  if (box.isEmpty() || !box.min().allFinite() || !box.max().allFinite()) {
    throw InputError("orbit camera: the bounding box is empty or not finite");
  }
  if (!(margin >= 1.0) || !std::isfinite(margin)) {
    throw InputError("orbit camera: margin " + std::to_string(margin) + " is not ≥ 1");
  }
  if (!(std::abs(elevation_degrees) < 90.0) || !std::isfinite(azimuth_degrees)) {
    throw InputError("orbit camera: elevation " + std::to_string(elevation_degrees) +
                     "° is not in (−90°, 90°)");
  }
  const double azimuth = radians(azimuth_degrees);
  const double elevation = radians(elevation_degrees);
  // Unit vector from the box centre toward the eye.
  const Eigen::Vector3d back(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                             std::cos(azimuth) * std::cos(elevation));
  const Eigen::Vector3d right = Eigen::Vector3d::UnitY().cross(back).normalized();
  const Eigen::Vector3d up = back.cross(right);
  const double tan_half_y = std::tan(radians(fov_y_degrees) / 2.0) / margin;
  const double tan_half_x = tan_half_y * aspect;

  // A corner c (relative to the centre) at depth d − c·back in front of an
  // eye at distance d projects inside the image when
  // |c·right| ≤ tan_half_x (d − c·back) and |c·up| ≤ tan_half_y (d − c·back):
  // the nearest eye that frames the box is the largest of these bounds.
  const Eigen::Vector3d centre = box.center();
  double distance = 0.0;
  double radius = 0.0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - centre;
    const double depth_offset = c.dot(back);
    distance = std::max({distance, std::abs(c.dot(right)) / tan_half_x + depth_offset,
                         std::abs(c.dot(up)) / tan_half_y + depth_offset});
    radius = std::max(radius, c.norm());
  }
  // A flat box seen edge-on, or a single point: keep the eye outside it.
  distance = std::max(distance, std::max(radius * 1.01, 1e-3));

  Camera camera;
  camera.eye = centre + distance * back;
  camera.target = centre;
  camera.up = Eigen::Vector3d::UnitY();
  camera.fov_y_degrees = fov_y_degrees;
  // Depth range around the box's bounding sphere; the near plane no closer
  // than 1/1000 of the far one keeps 24-bit depth precise.
  camera.far_m = distance + 2.0 * radius + 1e-3;
  camera.near_m = std::max(distance - radius * 1.01, camera.far_m * 1e-3);
  return camera;
}

OrbitAngles view_angles(View view) {
  switch (view) {
    case View::front:
      return {0.0, 0.0};
    case View::back:
      return {180.0, 0.0};
    case View::left:
      return {90.0, 0.0};
    case View::right:
      return {-90.0, 0.0};
    case View::three_quarter:
      return {45.0, 15.0};
  }
  throw InputError("view: unknown view");
}

std::string_view view_name(View view) {
  switch (view) {
    case View::front:
      return "front";
    case View::back:
      return "back";
    case View::left:
      return "left";
    case View::right:
      return "right";
    case View::three_quarter:
      return "three_quarter";
  }
  throw InputError("view: unknown view");
}

Camera view_camera(const Eigen::AlignedBox3d& box, View view, double aspect, double fov_y_degrees,
                   double margin) {
  const OrbitAngles angles = view_angles(view);
  return orbit_camera(box, angles.azimuth_degrees, angles.elevation_degrees, aspect, fov_y_degrees,
                      margin);
}

}  // namespace toile::render
