#pragma once
// The built-in avatar: a parametric adult body generated from body
// measurements, for draping when the user brings no body file. The body is
// an implicit surface around a skeleton: the torso a stack of superellipse
// cross-sections whose girths are the measured ones, the limbs, neck and head
// tapered round cones and ellipsoids, all joined by smooth unions so limbs
// blend into the torso without seams. It is polygonized (marching
// tetrahedra) and smoothed (Taubin λ|μ); docs/algorithms.md, "Bodies and
// landmarks".
//
// Frame: metres, y up, feet at y = 0, facing +z (the body's left at +x), the
// bounding box centred on x = z = 0, arms by default in an A-pose 40° from
// vertical.

#include <map>
#include <span>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "toile/mesh/triangle_mesh.hpp"

namespace toile {

/// Body measurements in cm; girths are circumferences, taken horizontally
/// as a tape measure does (spanning hollows such as between the breasts).
struct BodyMeasurements {
  double height = 168;
  double bust = 88;            ///< over the bust points (men: chest)
  double underbust = 75;       ///< under the breasts (men: below the pectorals)
  double waist = 72;           ///< narrowest, between ribs and hips
  double hip = 96;             ///< widest, over the buttocks
  double neck = 34;            ///< around the middle of the neck
  double shoulder_width = 38;  ///< across the back, shoulder point (acromion) to shoulder point
  double arm_length = 59.5;    ///< shoulder point to wrist, along the arm
  double upper_arm = 28;       ///< widest, below the armpit
  double wrist = 15.5;
  double inseam = 78;  ///< crotch to floor
  double thigh = 55;   ///< widest, just below the crotch
  double knee = 36;
  double calf = 35;   ///< widest
  double ankle = 22;  ///< narrowest, above the ankle bones
  bool female = true;
};

struct AvatarSize {
  std::string name;
  BodyMeasurements measurements;
};

/// Named sizes: women "women-34" … "women-46" (German/EU numbers, height
/// 168 cm) and men "men-46" … "men-56". Sources of each number are in
/// avatar.cpp beside the table.
std::span<const AvatarSize> avatar_sizes();

/// The size of that name; InputError listing the sizes when there is none.
const AvatarSize& avatar_size(std::string_view name);

/// bust 88, waist 72, hip 96, height 168 cm: the sample garments' defaults.
inline constexpr std::string_view kDefaultAvatarSize = "women-38";

struct AvatarSettings {
  double resolution_m = 0.0185;   ///< grid cell of the polygonization, m (≈ 40k–55k triangles)
  int smoothing_iterations = 10;  ///< Taubin λ|μ iterations after polygonizing
};

/// How the avatar stands. Both sides are posed alike (the body stays
/// mirror-symmetric about x = 0).
struct AvatarPose {
  double arm_angle_deg =
      40;  ///< each arm from vertical, in the frontal plane: 20 (by the sides) to 90 (T-pose)
  double leg_spread_deg = 0;  ///< each leg turned out about its hip joint: 0 to 15
};

/// A posed avatar and its skeleton's points, in the mesh's frame (m):
/// shoulder_left/right (shoulder points), shoulder_joint_*, elbow_*,
/// wrist_*, hip_joint_*, knee_*, ankle_* and crotch. Joints are centres
/// inside the limb, not surface points; tests compare them with the
/// landmarks found on the surface.
struct Avatar {
  TriangleMesh mesh;
  std::map<std::string, Eigen::Vector3d> joints;
  double arm_clearance_m =
      0;  ///< m, the narrowest gap between an arm and the torso below the armpits
};

/// The body of those measurements in that pose: the mesh as make_avatar's.
/// With the legs spread the soles rise, so the body is moved down onto
/// y = 0 and stands lower than `m.height`. InputError naming the
/// measurement or pose angle when one is out of range, or the arm angle
/// when it puts the arms closer than 2 cm to the torso below the armpits
/// (fuller figures need wider arms), with the angle that keeps them apart.
Avatar make_posed_avatar(const BodyMeasurements& m, const AvatarPose& pose,
                         const AvatarSettings& settings = {});

/// The body of those measurements: a closed 2-manifold with outward
/// (counter-clockwise) triangles and vertex normals, in the frame above, its
/// height exactly `m.height`. InputError naming the measurement when the
/// measurements are implausible (out of adult ranges or inconsistent).
TriangleMesh make_avatar(const BodyMeasurements& m, const AvatarSettings& settings = {});

}  // namespace toile
