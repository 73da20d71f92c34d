#pragma once
// Where the fabric lies on the source plane of a region's mesh: its scale in
// photo pixels, the direction of its grain, and an offset. The fabric repeats
// (tiles) without end in every direction.

#include <opencv2/core.hpp>

#include "toile/mapping/fabric.hpp"

namespace toile {

struct FabricPlacement {
  /// Photo pixels per centimetre of fabric on the (undeformed) source mesh.
  double px_per_cm = 10.0;
  /// Grain direction: the fabric's rotation, degrees counter-clockwise as
  /// seen in the photo.
  double rotation_deg = 0.0;
  /// Shift of the fabric, in centimetres of fabric along its own axes.
  cv::Point2d offset_cm{0.0, 0.0};
  friend bool operator==(const FabricPlacement&, const FabricPlacement&) = default;
};

/// The affine map from a source-plane point (photo pixels) to level-0 texel
/// coordinates of the fabric, with fabric texel (0, 0) at `origin` before the
/// offset is applied.
cv::Matx23d placement_transform(const FabricPlacement& placement, cv::Point2d origin,
                                double texels_per_cm_x, double texels_per_cm_y);

}  // namespace toile
