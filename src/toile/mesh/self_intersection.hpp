#pragma once
// Where a triangle mesh passes through itself: the pairs of its triangles
// that share no vertex and cross. Cloth that folds into itself (the drape's
// flaps along an eased seam, an outer layer sunk into an inner one) shows
// as such pairs. This counter is a check, not part of the collision
// handling (collide/): it has its own broad phase (a uniform grid of the
// triangles' boxes) and its own exact-sign crossing test, so that a test can
// measure the collision handling with it.

#include <array>
#include <vector>

#include "toile/mesh/triangle_mesh.hpp"

namespace toile {

/// The pairs (i < j) of triangles of `mesh` that pass through each other:
/// an edge of one has its two ends strictly on either side of the other's
/// plane and pierces it strictly inside. Neighbours count too: two
/// triangles that share a vertex cross when they meet beyond it (a fold
/// through itself, or two pieces' triangles at a seam's end folded into
/// each other); two that share an edge cannot cross. Contacts that only
/// touch (an end on the plane, a crossing on an edge or corner) and
/// coplanar or degenerate triangles are not counted. Triangles with a
/// position that is not finite are left out. Sorted.
std::vector<std::array<int, 2>> self_intersecting_pairs(const TriangleMesh& mesh);

}  // namespace toile
