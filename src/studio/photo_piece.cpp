#include "studio/photo_piece.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "toile/error.hpp"

namespace toile::studio {

Piece piece_from_region(const Polygon& outline, double px_per_cm, const std::string& name,
                        double tolerance_cm) {
  if (!(px_per_cm > 0)) throw InputError("the photo's scale must be > 0 px per cm");
  if (outline.size() < 3 || std::abs(polygon_area(outline)) <= 0)
    throw InputError("region '" + name + "' does not enclose an area");
  // A drawn or snapped outline has a point every few pixels: simplify it to
  // the tolerance, in pixels at the photo's scale.
  std::vector<cv::Point2f> simple;
  cv::approxPolyDP(outline, simple, tolerance_cm * px_per_cm, true);
  if (simple.size() < 3) simple = outline;
  Piece piece;
  piece.name = name;
  double min_x = 1e300, min_y = 1e300;
  for (const cv::Point2f& p : simple) {
    // Photo y runs down, pattern y up.
    const Vec2 cm(p.x / px_per_cm, -p.y / px_per_cm);
    piece.outline.push_back(cm);
    min_x = std::min(min_x, cm.x());
    min_y = std::min(min_y, cm.y());
  }
  for (Vec2& v : piece.outline) v -= Vec2(min_x, min_y);
  if (outline_area(piece.outline) < 0) std::reverse(piece.outline.begin(), piece.outline.end());
  return piece;
}

GarmentTexture texture_of_fabric(const FabricImage& fabric) {
  return {fabric.bgr, fabric.bgr.cols / fabric.texels_per_cm_x,
          fabric.bgr.rows / fabric.texels_per_cm_y};
}

GarmentTexture texture_of_colour(const cv::Vec3b& bgr) {
  return {cv::Mat(1, 1, CV_8UC3, cv::Scalar(bgr[0], bgr[1], bgr[2])), 1.0, 1.0};
}

double scale_from_two_points(cv::Point2f a, cv::Point2f b, double distance_cm) {
  if (!(distance_cm > 0) || !std::isfinite(distance_cm))
    throw InputError("the real distance between the two points must be > 0 cm");
  const double px = std::hypot(static_cast<double>(a.x - b.x), static_cast<double>(a.y - b.y));
  if (!(px >= 1.0)) throw InputError("the two points must be at least a pixel apart on the photo");
  return px / distance_cm;
}

}  // namespace toile::studio
