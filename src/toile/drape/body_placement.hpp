#pragma once
// Where a garment's pieces start around a body before sewing (issue 4,
// "arranged around the body"). A piece arranged at a torso landmark (bust,
// waist, hips, …) is wrapped on an ellipse around the torso, on the body's
// front or back: the ellipse follows the torso's widest and deepest section
// over the heights the piece covers, plus a clearance. A piece arranged at a
// shoulder is wrapped as a tube around that arm's axis, its top at the
// shoulder. Heights come from the garment's constraint points (each piece
// point goes to its landmark's height), so the pieces hang where they will
// be held. A wrap that would start inside the body anywhere (a sleeve at
// the armpit, a skirt over a wide seat) is grown or slid along its limb
// until the piece clears the body. A piece with no arrangement is arranged
// from its name (piece_role: sleeve, trouser leg, skirt, band, bodice, hood;
// left or right half; front or back), each decision said in a note. A
// pattern that carries its own 3D placement (GarmentCode's panel
// translation and rotation) keeps it on the body it was made for and is
// carried onto any other through both bodies' landmarks (body_map.hpp).

#include <string>
#include <vector>

#include "toile/collide/body_collider.hpp"
#include "toile/drape/body.hpp"
#include "toile/pattern/garment.hpp"
#include "toile/sim/garment_cloth.hpp"

namespace toile {

enum class PlacementMode {
  /// The pattern's own 3D placement when every piece has one: carried from
  /// the body it names (Garment::placed_for), or kept when it names none and
  /// lands on the body; otherwise the arrangement.
  kPattern,
  /// The arrangement by the body's landmarks, whatever the pattern carries
  /// (from the pieces' names where they have none).
  kAuto,
};

struct PlacementSettings {
  PlacementMode mode = PlacementMode::kPattern;
  double clearance_cm = 3.0;  ///< between the torso's section and the wrapped pieces
};

struct BodyPlacement {
  PiecePlacement place;
  bool uses_pattern_placement = false;  ///< the pattern's own 3D placement was kept
  std::vector<std::string> notes;       ///< why a placement was chosen or not
};

/// The placement of every piece of `garment` on `body`, whose collider
/// `collider` tells where the body is. Throws InputError naming the piece
/// when one cannot be placed (a sleeve whose name gives no side, a landmark
/// the body does not have, an unknown `placed_for`, or no wrap that clears
/// the body).
BodyPlacement place_on_body(const Garment& garment, const DrapeBody& body,
                            const BodyCollider& collider, const PlacementSettings& settings = {});

}  // namespace toile
