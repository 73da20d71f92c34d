#pragma once
// From a garment's 2D pieces to the cloth the solver sews: each piece is
// discretised with the paper's method (pattern/discretize.hpp), placed in 3D,
// and its seams become seam pairs.

#include <functional>

#include "toile/pattern/garment.hpp"
#include "toile/sim/cloth_model.hpp"

namespace toile {

/// Where a point of a piece (cm, in its frame) starts in the world (m).
using PiecePlacement = std::function<Eigen::Vector3d(const Piece&, const Vec2& point_cm)>;

/// The cloth of a garment at grid spacing `grid_cm`: every piece's particles,
/// its structural, shear and bending springs and its triangles, placed by
/// `place`; every seam's particle pairs (pair_seam) and sliders for the
/// particles the pairs leave out (slide_unpaired). Constraint points are not
/// held here: they need a body (the draping pipeline adds them).
ClothModel garment_cloth(const Garment& garment, double grid_cm, const PiecePlacement& place);

/// A placement without a body: each piece wrapped on a vertical cylinder
/// around the y axis (its arrangement's radius, 20 cm without one), centred
/// on the front (+z) or the back (−z) by its side, seen from outside, shifted
/// by the arrangement's offset. Pieces sewn at their sides then meet there.
Eigen::Vector3d cylinder_placement(const Piece& piece, const Vec2& point_cm);

}  // namespace toile
