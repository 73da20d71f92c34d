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
// bounding box centred on x = z = 0, arms in an A-pose 40° from vertical.

#include <span>
#include <string>
#include <string_view>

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

/// The body of those measurements: a closed 2-manifold with outward
/// (counter-clockwise) triangles and vertex normals, in the frame above, its
/// height exactly `m.height`. InputError naming the measurement when the
/// measurements are implausible (out of adult ranges or inconsistent).
TriangleMesh make_avatar(const BodyMeasurements& m, const AvatarSettings& settings = {});

}  // namespace toile
