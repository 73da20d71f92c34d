#pragma once
// Semi-automatic region extraction: GrabCut (Rother, Kolmogorov & Blake
// 2004, "GrabCut — interactive foreground extraction using iterated graph
// cuts", OpenCV's cv::grabCut) snaps a rough outline or a rectangle to the
// garment it surrounds.

#include <opencv2/core.hpp>

#include "toile/mapping/region.hpp"

namespace toile::studio {

/// Largest side of the image GrabCut runs on; the photo is downscaled to it
/// (GrabCut's graph cut grows faster than linearly with the pixels, and a
/// designer edits the snapped outline anyway).
inline constexpr int kSnapSide = 640;

/// The outline of the garment inside `rect` (photo pixels) of `photo`
/// (8-bit BGR): GrabCut initialised with everything outside the rectangle
/// as background, its largest foreground component traced and simplified
/// to within `tolerance_px` photo pixels. Returns an empty polygon when
/// nothing is found.
Polygon snap_rect_to_garment(const cv::Mat& photo, const cv::Rect2f& rect,
                             float tolerance_px = 2.0f);

/// The same from a rough outline: inside it probably garment, a band of a
/// few percent of its size around it undecided, outside it background.
Polygon snap_outline_to_garment(const cv::Mat& photo, const Polygon& rough,
                                float tolerance_px = 2.0f);

}  // namespace toile::studio
