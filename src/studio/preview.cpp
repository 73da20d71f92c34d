#include "studio/preview.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace toile::studio {

double preview_scale(cv::Size photo, double max_pixels) {
  const double pixels = static_cast<double>(photo.width) * photo.height;
  return pixels <= max_pixels ? 1.0 : std::sqrt(max_pixels / pixels);
}

double preview_scale_for_view(cv::Size photo, double screen_px_per_photo_px, double max_pixels) {
  const double cap = preview_scale(photo, max_pixels);
  if (!(screen_px_per_photo_px > 0)) return cap;
  return std::min(cap, std::exp2(std::ceil(std::log2(screen_px_per_photo_px))));
}

namespace {
void scale_points(std::vector<cv::Point2f>& points, float s) {
  for (cv::Point2f& p : points) p *= s;
}

cv::Mat scaled_photo(const cv::Mat& photo, double s) {
  if (s >= 1.0) return photo;
  cv::Mat out;
  const cv::Size size(std::max(1, static_cast<int>(std::lround(photo.cols * s))),
                      std::max(1, static_cast<int>(std::lround(photo.rows * s))));
  cv::resize(photo, out, size, 0, 0, cv::INTER_AREA);
  return out;
}
}  // namespace

RegionSpec scale_region(const RegionSpec& region, double s) {
  RegionSpec r = region;
  const auto f = static_cast<float>(s);
  scale_points(r.shape.outline, f);
  for (Polygon& h : r.shape.holes) scale_points(h, f);
  scale_points(r.source_mesh.points, f);
  scale_points(r.dest_mesh.points, f);
  r.feather_px *= f;
  r.placement.px_per_cm *= s;
  return r;
}

PreviewRenderer::PreviewRenderer(const cv::Mat& photo, double scale)
    : scale_(std::min(scale, 1.0)), mapper_(scaled_photo(photo, scale)) {}

cv::Mat PreviewRenderer::render(const std::vector<RegionSpec>& regions, const FabricSet& fabrics,
                                MappingStats* stats) {
  if (scale_ >= 1.0) return mapper_.render(regions, fabrics, stats);
  std::vector<RegionSpec> scaled;
  scaled.reserve(regions.size());
  for (const RegionSpec& r : regions) scaled.push_back(scale_region(r, scale_));
  return mapper_.render(scaled, fabrics, stats);
}

}  // namespace toile::studio
