#include "toile/mapping/fabric_placement.hpp"

#include <cmath>
#include <numbers>

namespace toile {

cv::Matx23d placement_transform(const FabricPlacement& placement, cv::Point2d origin,
                                double texels_per_cm_x, double texels_per_cm_y) {
  // d = (p − origin) / px_per_cm in cm on the photo; with y pointing down, the
  // fabric turned counter-clockwise by θ on screen shows at d its own point
  // q = [[cos θ, −sin θ], [sin θ, cos θ]] · d; then offset and texel scale.
  const double t = placement.rotation_deg * std::numbers::pi / 180.0;
  const double c = std::cos(t), s = std::sin(t);
  const double k = 1.0 / placement.px_per_cm;
  const cv::Matx22d m(texels_per_cm_x * c * k, -texels_per_cm_x * s * k,  //
                      texels_per_cm_y * s * k, texels_per_cm_y * c * k);
  const cv::Vec2d shift =
      -(m * cv::Vec2d(origin.x, origin.y)) -
      cv::Vec2d(placement.offset_cm.x * texels_per_cm_x, placement.offset_cm.y * texels_per_cm_y);
  return {m(0, 0), m(0, 1), shift[0], m(1, 0), m(1, 1), shift[1]};
}

}  // namespace toile
