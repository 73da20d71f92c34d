#pragma once
// The one-pass reverse mapping of the paper (docs/paper.md §2.2, Eq. 1): for
// each output pixel, find the destination cell that contains it and its
// position (x, y) ∈ [0, 1]² in that cell by inverse bilinear interpolation,
// then read the source point with the bilinear form of Eq. (1) over the
// source cell's corners.

#include <optional>

#include <opencv2/core/types.hpp>

#include "toile/warp/control_mesh.hpp"
#include "toile/warp/sampling_map.hpp"

namespace toile {

/// Eq. (1): the point at (x, y) ∈ [0, 1]² of the cell with corners q0
/// top-left, q1 top-right, q2 bottom-right, q3 bottom-left.
cv::Point2f bilinear_point(const cv::Point2f q[4], float x, float y);

/// The inverse of bilinear_point() for a convex cell: (x, y) with
/// bilinear_point(q, x, y) == p, or nothing when p lies outside the cell
/// (beyond a tolerance of `eps` in cell units).
std::optional<cv::Point2f> inverse_bilinear(const cv::Point2f q[4], cv::Point2f p,
                                            float eps = 1e-4f);

/// The sampling map of the one-pass warp over `dst_roi`. Coverage is 1 for
/// pixel centres inside the destination mesh and 0 outside. Both meshes must
/// have the same topology and pass find_fold_over(…, true); the caller checks.
SamplingMap inverse_bilinear_sampling_map(const ControlMesh& src_mesh, const ControlMesh& dst_mesh,
                                          const cv::Rect& dst_roi);

}  // namespace toile
