#pragma once
// From a photo region to a pattern piece (issue 7, the paper's stated next
// step): a region's outline, in photo pixels, becomes a piece outline in
// centimetres at a known scale, so the 3D garment can wear the region's
// fabric at the size the designer mapped it.

#include <string>

#include <opencv2/core.hpp>

#include "studio/fitting_workspace.hpp"
#include "toile/mapping/fabric.hpp"
#include "toile/mapping/region.hpp"
#include "toile/pattern/garment.hpp"

namespace toile::studio {

/// The piece of a region outline (photo pixels, y down) at `px_per_cm`:
/// simplified with cv::approxPolyDP to within `tolerance_cm` (a sensible
/// point count for sewing and draping), y flipped (patterns are y up),
/// counter-clockwise, its lowest-left corner at the origin. InputError for
/// a scale ≤ 0 or an outline that does not enclose an area.
Piece piece_from_region(const Polygon& outline, double px_per_cm, const std::string& name,
                        double tolerance_cm = 0.5);

/// The photo's scale (px per cm) from two points on it (photo pixels) that
/// are `distance_cm` apart in reality: the designer clicks the ends of a
/// length they know (a hem's width, a ruler in the shot). InputError for a
/// distance ≤ 0 or not finite, or points less than a pixel apart.
double scale_from_two_points(cv::Point2f a, cv::Point2f b, double distance_cm);

/// The fabric a piece made from a region wears: the fabric image at its
/// real size.
GarmentTexture texture_of_fabric(const FabricImage& fabric);
/// A region with a solid colour (BGR) instead: that colour.
GarmentTexture texture_of_colour(const cv::Vec3b& bgr);

}  // namespace toile::studio
