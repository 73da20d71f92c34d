#pragma once
// Welding vertices by position (internal to mesh/): files split a surface at
// uv and normal seams, and STL stores every triangle's corners apart, so the
// surface's topology appears only once vertices at the same place are one.

#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace toile {

struct Welding {
  std::vector<int> vertex_of;  ///< for each input position, its welded vertex
  int vertex_count = 0;        ///< welded vertices, numbered in order of first occurrence
};

/// The distance under which two positions are the same place: 1e-9 of the
/// bounding box diagonal. That absorbs the double rounding of node
/// transforms (1e-16) but not float rounding (6e-8 relative): welding joins
/// the copies of one stored vertex, never two vertices the file keeps apart.
/// Real bodies have those: GarmentCode's mean female has 13 pairs of lip
/// vertices 8e-9 to 2e-7 m apart on the two lips' sheets, which a coarser
/// weld pinches into non-manifold edges.
double weld_tolerance(const Eigen::AlignedBox3d& bounds);

/// Joins each position to the first earlier welded vertex within `tolerance`
/// (same units as the positions), found through a hash grid of cells
/// `tolerance` wide by searching the 27 cells around the position.
Welding weld_by_position(std::span<const Eigen::Vector3d> positions, double tolerance);

}  // namespace toile
