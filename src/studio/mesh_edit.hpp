#pragma once
// Dragging destination points of a control mesh (docs/paper.md §2.4: "the user
// moves points to make the destination mesh"), singly or a selection together,
// with an optional soft falloff, refusing moves that would fold the mesh over
// (§2.2: both passes of the warp need monotone maps).

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "toile/warp/control_mesh.hpp"

namespace toile::studio {

/// Weight of the soft falloff at distance `d` from the nearest dragged point:
/// 1 at d = 0, 0 from d = `radius` on, smooth at both ends ((1 − (d/r)²)²,
/// the Wyvill kernel, as soft selections of 3D tools use). A radius ≤ 0
/// moves only the dragged points.
float falloff_weight(float d, float radius);

/// `start` with the points `selected` (row-major indices) moved by `delta`
/// and every other point by `delta` × falloff_weight(its distance, at the
/// start, to the nearest selected point, `falloff_px`).
ControlMesh displace_points(const ControlMesh& start, const std::vector<int>& selected,
                            cv::Point2f delta, float falloff_px);

struct MeshDrag {
  ControlMesh mesh;       ///< the mesh to show: the whole move, or as much of it as is allowed
  bool refused = false;   ///< the whole move would fold the mesh over
  float fraction = 1.0f;  ///< the part of `delta` applied, in [0, 1]
  std::string reason;     ///< the fold-over the whole move would cause, when refused
};

/// A drag of `selected` by `delta` from `start`. When the whole move would
/// fold the mesh over (find_fold_over with `require_convex_cells`), the
/// points go as far along it as they can without folding (bisection to
/// 1/1024 of the move) and the refusal is reported, so the point stops at its
/// neighbour instead of jumping back.
MeshDrag drag_mesh_points(const ControlMesh& start, const std::vector<int>& selected,
                          cv::Point2f delta, float falloff_px, bool require_convex_cells);

/// Index of the mesh point within `radius` of `p` nearest to it, or -1.
int nearest_point(const ControlMesh& mesh, cv::Point2f p, float radius);

/// Indices of the mesh points inside `rect`.
std::vector<int> points_in_rect(const ControlMesh& mesh, const cv::Rect2f& rect);

}  // namespace toile::studio
