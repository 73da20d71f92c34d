#pragma once
// A piece's grid nodes as a .cloth file holds them, settled so that a
// pattern read from the file discretises back to the same nodes
// (cloth_format.cpp's conversions both ways).

#include <array>
#include <vector>

#include "toile/pattern/discretize.hpp"

namespace toile {

/// The nodes as a .cloth stores them: shifted so that their grid indices
/// start at 0, each place the grid point plus its offset from it (what a
/// reader rebuilds, to the last bit).
GridNodes stored_nodes(const GridNodes& nodes, double grid_cm);

/// Nodes settled for the round trip. The outline a .cloth reads back as is
/// the boundary of the mesh over its nodes; that boundary's chords cross
/// grid lines where the paper's discretisation puts particles the nodes
/// lack, so the nodes are discretised again from that outline, in the
/// stored frame, until they no longer change (a few passes; capped).
struct SettledNodes {
  GridNodes nodes;                  ///< stored form, indices from 0
  std::array<int, 2> origin{0, 0};  ///< the start's grid index of the stored frame's (0, 0)
  std::vector<Vec2> outline;        ///< the boundary of `read_back`, in the stored frame
  PieceMesh read_back;              ///< the mesh over `nodes` alone, as a .cloth reader builds it
  PieceMesh mesh;  ///< the paper's discretisation of `outline` (its grid as `nodes`)
};
SettledNodes settle_cloth_nodes(const GridNodes& start, double grid_cm);

/// Arc length along a closed outline from its vertex 0 to the outline's
/// point nearest `p`.
double outline_param_at(const std::vector<Vec2>& outline, const Vec2& p);

/// The nodes of a mesh (its particles by grid index).
GridNodes nodes_of_mesh(const PieceMesh& mesh);

}  // namespace toile
