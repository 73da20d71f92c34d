#pragma once
// The physical properties of a fabric that the cloth model needs, and presets
// for common fabrics with the source of every number.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace toile {

/// Stiffnesses are membrane values (force per unit width), so a cloth behaves
/// the same at any grid spacing (see spring_stiffness()).
struct FabricProperties {
  std::string name;
  double areal_density = 0.0;  ///< g/m²
  double stretch_warp =
      0.0;  ///< tensile stiffness along the grain (N/m: N per m of width per unit strain)
  double stretch_weft = 0.0;  ///< tensile stiffness across the grain (N/m)
  double shear = 0.0;         ///< in-plane shear stiffness (N/m)
  double bending = 0.0;       ///< bending rigidity (N·m)
  /// Stiffness-proportional (Rayleigh) damping time (s): every spring's
  /// damping coefficient is this times its stiffness, so it damps stretching,
  /// not the motion of the cloth as a whole.
  double damping = 0.0;
  double friction = 0.0;   ///< Coulomb coefficient against bodies and the floor
  double thickness = 0.0;  ///< m; the cloth's mid-surface keeps half of it from a collider
};

/// The presets: cotton_shirting, denim, silk_charmeuse, jersey_knit,
/// wool_suiting.
std::span<const FabricProperties> fabric_presets();

/// The preset called `name`; throws InputError listing the presets when
/// there is none.
const FabricProperties& fabric_preset(std::string_view name);

/// Throws InputError unless density, stretch and shear stiffness and
/// thickness are positive and finite, bending, damping and friction ≥ 0.
void validate_fabric(const FabricProperties& fabric);

/// The fabric of each piece of a cloth, by piece index (ClothModel::piece):
/// one fabric for every piece, or one per piece (issue 7: a denim front on
/// a chiffon back). An element joining two pieces (a spring or triangle at
/// a seam, where a welded particle keeps the lower piece's index) takes the
/// higher piece's fabric.
class FabricsByPiece {
 public:
  /// Every piece in `fabric` (implicit: one fabric is every piece's).
  FabricsByPiece(const FabricProperties& fabric);  // NOLINT(google-explicit-constructor)
  /// Piece k in `by_piece[k]`; InputError for an empty list.
  explicit FabricsByPiece(std::vector<FabricProperties> by_piece);

  /// Piece `piece`'s fabric (the one fabric, when all pieces share it);
  /// InputError for a piece beyond the list.
  const FabricProperties& of_piece(int piece) const;
  const std::vector<FabricProperties>& all() const { return by_piece_; }
  /// The thickest fabric's thickness (m): no piece may come nearer a body
  /// than half of its own.
  double thickest() const;
  /// InputError unless every fabric is valid (validate_fabric) and, for a
  /// fabric per piece, there is one for every piece below `piece_count`.
  void validate(int piece_count) const;

 private:
  std::vector<FabricProperties> by_piece_;
};

}  // namespace toile
