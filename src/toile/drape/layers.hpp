#pragma once
// Layered garments (docs/algorithms.md, "Layered garments"): a shirt under a
// hoody, a T-shirt under a skirt. The layers are draped inner first, each
// over the body and the layers beneath it. While a layer is sewn, the
// layers beneath are frozen as they rest and are an obstacle like the body:
// their cloth as an open sheet wound to face away from the body
// (BodyCollider's open surfaces), which the layer's particles may not cross
// from outside, and out of which the pieces arranged under it are pushed on
// the first substep. Then it settles together with them, as one cloth whose
// self-collision prescribes the side between layers (SelfCollisionLayers):
// its weight presses on them, and where it went through them while sewn it
// is brought back out. First cut: see the caveats in docs/algorithms.md.

#include <memory>
#include <span>
#include <vector>

#include "toile/collide/body_collider.hpp"
#include "toile/collide/self_collider.hpp"
#include "toile/drape/drape.hpp"
#include "toile/mesh/triangle_mesh.hpp"
#include "toile/sim/cloth_model.hpp"

namespace toile {

/// One garment of a layered drape, with its own settings (its fabric and
/// pieces' fabrics; the grid and solver settings are each layer's own).
struct GarmentLayer {
  Garment garment;
  DrapeSettings settings;
};

/// Per triangle of `cloth` (on the body whose collider is `body`): +1 when
/// its normal, (b − a) × (c − a), faces away from the body, −1 when it
/// faces the body. Each connected part of the cloth is wound consistently
/// across its edges of two triangles, then turned where most of its area
/// (weighted by nearness, within 10 cm) would face the body.
std::vector<signed char> outward_winding(const ClothModel& cloth, const BodyCollider& body);

/// The cloth of `draped` as a mesh wound to face away from the body
/// (outward_winding).
TriangleMesh outward_layer_surface(const ClothModel& draped, const BodyCollider& body);

/// Pairs of triangles, one of `outer` and one of a mesh in `beneath`, that
/// pass through each other (counted by self_intersecting_pairs over the
/// meshes together, less the pairs within each: sharing nothing with the
/// collision handling).
int crossings_between(const TriangleMesh& outer, std::span<const TriangleMesh> beneath);

// What drape() uses to drape a garment over layers (LayerBeneath):

/// The surfaces of the layers beneath, each facing away from the body
/// (outward_layer_surface).
std::vector<TriangleMesh> layer_surfaces(std::span<const LayerBeneath> beneath,
                                         const BodyCollider& body);

/// The layers beneath as one obstacle while the next layer is sewn: their
/// `surfaces` together, kept at half the thickest one's thickness and 1 mm
/// more (cloths in contact press their fibres together, but a render needs
/// them apart), with the grippiest one's friction. Its inside search
/// reaches 10 cm: pieces arranged round the body may start that far under
/// a loose layer, and go out through it on the first substep. None without
/// layers.
std::unique_ptr<BodyCollider> layers_collider(std::span<const LayerBeneath> beneath,
                                              std::span<const TriangleMesh> surfaces,
                                              const BodyColliderSettings& body_settings);

/// How far the layers beneath stand off the body (cm): the 90th percentile
/// of their particles' distances to it, up to 10 cm. The next layer's
/// arranged pieces start that much further out.
double layers_standoff_cm(std::span<const LayerBeneath> beneath, const BodyCollider& body);

/// The crossings of `cloth` with the layers beneath (their `surfaces`,
/// facing out: crossings_between) and its particles under them (signed
/// distance below zero, within 5 cm, against the open surfaces), into the
/// report's crossings_with_layers_below and particles_under_layers_below.
void measure_layer_contact(const ClothModel& cloth, std::span<const TriangleMesh> surfaces,
                           DrapeReport& report);

/// Per piece of the layers beneath and then of `garment` (whose pieces
/// wear `fabrics`): its fabric; `fabrics` itself without layers.
FabricsByPiece joined_fabrics(std::span<const LayerBeneath> beneath, const Garment& garment,
                              const FabricsByPiece& fabrics);

/// The self-collision thickness (m) for a garment in `fabrics` over the
/// layers beneath: at least `thickness`, and with layers at least the
/// thickest fabric's thickness and 1 mm (half of each of two layers).
double layered_thickness(std::span<const LayerBeneath> beneath, const FabricsByPiece& fabrics,
                         double thickness);

/// A garment and the layers beneath it as one cloth, and back: the layers'
/// cloths first, then the garment's, each renumbered after those before.
class WornCloths {
 public:
  WornCloths(std::span<const LayerBeneath> beneath, const ClothModel& garment);
  ClothModel& cloth() { return cloth_; }
  /// The layers for the self-collision: each particle's (0 the innermost,
  /// the garment's last) and each triangle's outward sign on `body`.
  SelfCollisionLayers layers(const BodyCollider& body, bool within_layers) const;
  /// Puts the joined cloth's positions back into the layers and the garment.
  void split(std::span<const LayerBeneath> beneath, ClothModel& garment) const;

 private:
  ClothModel cloth_;
  std::vector<int> first_;  ///< each part's first particle, then the total
};

/// Drapes `layers` on `body`, inner first, each over the ones beneath
/// (drape()'s `beneath`); every layer but the last is draped to rest
/// whatever its settings' stop_after. Stops after a cancelled layer. Throws
/// InputError as drape() does, naming the layer.
std::vector<DrapeResult> drape_layers(std::span<const GarmentLayer> layers, const DrapeBody& body);

}  // namespace toile
