#pragma once
// The paper's two-pass mesh warp (docs/paper.md §2.2; Smythe 1990, Wolberg,
// "Digital Image Warping", §7.5): pass 1 resamples every row into an
// intermediate image whose mesh has the destination's x and the source's y;
// pass 2 resamples every column of it into the output. Each pass is a 1D
// monotone resampling with area averaging (exact integration of a linear
// reconstruction over each output pixel's preimage), so minified regions are
// anti-aliased and magnified ones interpolated.

#include <opencv2/core.hpp>

#include "toile/warp/control_mesh.hpp"
#include "toile/warp/curve.hpp"
#include "toile/warp/sampling_map.hpp"

namespace toile {

/// Warps `src` (CV_32FC1–CV_32FC3; its pixel (0, 0) sits at `src_origin`) so
/// that `src_mesh` lands on `dst_mesh`, producing the pixels of `dst_roi`.
/// Returns CV_32FC(n+1): the warped channels followed by coverage (the
/// fraction of each pixel inside the destination mesh); channels are zero
/// where coverage is zero. Both meshes must have the same topology and pass
/// find_fold_over(…, false); the caller checks.
cv::Mat two_pass_mesh_warp(const cv::Mat& src, cv::Point src_origin, const ControlMesh& src_mesh,
                           const ControlMesh& dst_mesh, const cv::Rect& dst_roi,
                           Interpolation interpolation);

/// The sampling map of the two-pass warp over `dst_roi`: the warp applied to
/// the source plane's own coordinates, computed directly from each pass's 1D
/// maps (the coordinates are smooth, so pass 2 reads pass 1 at the preimage's
/// mid-point instead of integrating over it). Agrees with two_pass_mesh_warp()
/// of a coordinate image to within 0.06 pixel (tests/warp/two_pass_test.cpp).
SamplingMap two_pass_sampling_map(const ControlMesh& src_mesh, const ControlMesh& dst_mesh,
                                  const cv::Rect& dst_roi, Interpolation interpolation);

}  // namespace toile
