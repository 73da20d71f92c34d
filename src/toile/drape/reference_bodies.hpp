#pragma once
// The bodies the public pattern datasets placed their pieces on, as
// landmarks in their own frame: a pattern that carries a
// 3D placement made for one of them is carried from it to the body being
// dressed part by part (body_map.hpp). Only numbers measured on the bodies
// are kept here, not the meshes.

#include <span>
#include <string>
#include <string_view>

#include "toile/avatar/landmarks.hpp"

namespace toile {

struct ReferenceBody {
  std::string_view name;  ///< "garmentcode", "garment_pattern_generator"
  std::string_view source;
  Landmarks landmarks;  ///< points only (m), in the body's frame (y up, facing +z)
};

/// GarmentCode's mean female body (feet at y = 0) and the SMPL female
/// template of Garment-Pattern-Generator (origin at the pelvis).
std::span<const ReferenceBody> reference_bodies();

/// The reference body named (Garment::placed_for); InputError naming the
/// known ones for any other name.
const ReferenceBody& reference_body(const std::string& name);

}  // namespace toile
