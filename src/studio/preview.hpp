#pragma once
// The preview-resolution renderer: while a mesh point is dragged the work
// window shows the mapping rendered on a downscaled photo, with the regions
// and meshes scaled to match, through the core Mapper (so the preview is the
// same mapping, only coarser); the full-resolution render follows on release.

#include <vector>

#include <opencv2/core.hpp>

#include "toile/mapping/mapper.hpp"

namespace toile::studio {

/// Pixels of the preview photo at most: about a 1920 × 1080 screen. The
/// mapping's first render costs about 11 ns per photo pixel (benchmarks.md),
/// so this keeps a drag's update near 20 ms whatever the photo's size.
inline constexpr double kPreviewPixels = 2.1e6;

/// The factor (≤ 1) that brings `photo` down to at most `max_pixels` pixels.
double preview_scale(cv::Size photo, double max_pixels = kPreviewPixels);

/// The preview's factor for a view that shows `screen_px_per_photo_px`
/// screen pixels per photo pixel: screen resolution, rounded up to a power
/// of two (so zooming a little does not remake the preview photo), at most
/// preview_scale(photo, max_pixels) and 1.
double preview_scale_for_view(cv::Size photo, double screen_px_per_photo_px,
                              double max_pixels = kPreviewPixels);

/// `region` on a photo scaled by `s`: outline, holes, meshes and feather
/// scaled, and the fabric's scale (photo pixels per cm) with them, so the
/// fabric covers the same part of the garment.
RegionSpec scale_region(const RegionSpec& region, double s);

/// Renders a document's regions on a photo scaled by a fixed factor. Not
/// thread-safe (it owns a Mapper and its caches): use one from one thread at
/// a time.
class PreviewRenderer {
 public:
  /// `photo` is 8-bit BGR at full resolution; `scale` ≤ 1 (1: no preview).
  PreviewRenderer(const cv::Mat& photo, double scale);

  double scale() const { return scale_; }
  const cv::Mat& photo() const { return mapper_.photo(); }

  /// The mapping at the preview's scale; `regions` are at full resolution
  /// and must be valid (validate_mapping_document).
  cv::Mat render(const std::vector<RegionSpec>& regions, const FabricSet& fabrics,
                 MappingStats* stats = nullptr);

 private:
  double scale_;
  Mapper mapper_;
};

}  // namespace toile::studio
