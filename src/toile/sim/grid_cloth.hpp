#pragma once
// Rectangular pieces on a regular grid — the paper's discretization (docs/paper.md
// §3.1) of the simplest outline — and the assembling of pieces into one model.
// Used by the tests and benchmarks, and as the shape of what the pattern
// discretizer produces.

#include <Eigen/Core>

#include "toile/sim/cloth_model.hpp"

namespace toile {

struct GridClothSpec {
  int columns = 21, rows = 21;       ///< particles along the piece's u and v axes (≥ 2 each)
  double width = 1.0, height = 1.0;  ///< m along u and v
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< world position of particle (0, 0) (m)
  /// World directions of the piece's u (weft) and v (warp, the grain) axes;
  /// unit length and orthogonal.
  Eigen::Vector3d u_axis = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v_axis = Eigen::Vector3d::UnitY();
  int piece = 0;  ///< piece index given to every particle
};

/// A rectangle: particles row-major (index = row · columns + column) at uv
/// (column · width/(columns−1), row · height/(rows−1)) in cm, placed flat
/// (uv are the rest state), with structural springs between grid neighbours,
/// shear springs on both diagonals of every cell, bending springs between
/// particles two apart along rows and columns (Provot 1995), and two
/// counter-clockwise triangles per cell. No fixed particles, constraints or
/// seams. The spec must be valid (columns, rows ≥ 2; width, height > 0).
ClothModel make_grid_cloth(const GridClothSpec& spec);

/// Appends every particle, spring, triangle, fixed particle, constraint and
/// seam pair of `piece` to `model`, shifting their particle indices; returns
/// the index the piece's particle 0 got.
int append_piece(ClothModel& model, const ClothModel& piece);

}  // namespace toile
