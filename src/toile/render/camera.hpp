#pragma once
// Cameras for the renderer: a pinhole camera (eye, target, up, vertical field
// of view) and the orbit camera that frames a bounding box from a given
// azimuth and elevation, with the named views of the draping previews
// (front, back, left, right, three-quarter). World units are metres, y up,
// right-handed; bodies face +z, so the body's left is +x (docs/architecture.md).

#include <array>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace toile::render {

/// A perspective pinhole camera. The image's aspect ratio is the viewport's,
/// given when drawing.
struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d(0, 0, 5);    ///< m
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< m, the point at the image centre
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();  ///< the image's up, need not be ⟂ to the view
  double fov_y_degrees = 30.0;                    ///< vertical field of view (degrees)
  double near_m = 0.1;                            ///< near clipping distance (m), > 0
  double far_m = 100.0;                           ///< far clipping distance (m), > near_m
};

/// The world-to-camera matrix (OpenGL's convention: the camera looks down
/// its −z axis, x to the right, y up). Throws InputError unless eye ≠
/// target and up is not parallel to the view direction.
Eigen::Matrix4d view_matrix(const Camera& camera);

/// The camera-to-clip perspective matrix for an image `aspect` = width /
/// height wide (OpenGL's clip space, depth −1 at near_m, +1 at far_m).
/// Throws InputError for a field of view outside (0°, 180°), clipping
/// distances that are not 0 < near_m < far_m, or aspect ≤ 0.
Eigen::Matrix4d projection_matrix(const Camera& camera, double aspect);

/// The camera that looks at the centre of `box` (m) from the direction given
/// by `azimuth_degrees` about +y (0: from +z, the body's front; 90: from +x,
/// the body's left) and `elevation_degrees` above the horizontal plane
/// (−89..89), as near as it can while every corner of the box lies inside
/// the image with `margin` (≥ 1: the box's projection spans at most
/// 1 / margin of the image's half-width and half-height about the centre) for
/// an image `aspect` = width / height wide. Throws InputError for an empty
/// box, a margin < 1, an elevation outside (−90°, 90°), or bad fov/aspect.
Camera orbit_camera(const Eigen::AlignedBox3d& box, double azimuth_degrees,
                    double elevation_degrees, double aspect, double fov_y_degrees = 30.0,
                    double margin = 1.08);

/// The views the draping previews write.
enum class View { front, back, left, right, three_quarter };

inline constexpr std::array<View, 5> all_views = {View::front, View::back, View::left, View::right,
                                                  View::three_quarter};

/// The orbit direction of a named view: front from +z (azimuth 0°), back
/// from −z (180°), left from +x (the body's left, 90°), right from −x
/// (−90°), all level (elevation 0°); three_quarter from the front-left
/// (azimuth 45°) and 15° above.
struct OrbitAngles {
  double azimuth_degrees;
  double elevation_degrees;
};
OrbitAngles view_angles(View view);

/// The view's name for file names and messages: "front", "back", "left",
/// "right", "three_quarter".
std::string_view view_name(View view);

/// orbit_camera(box, …) from the named view's angles.
Camera view_camera(const Eigen::AlignedBox3d& box, View view, double aspect,
                   double fov_y_degrees = 30.0, double margin = 1.08);

}  // namespace toile::render
