#include "toile/mapping/region.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>
#include <opencv2/imgproc.hpp>

#include "toile/fast_math.hpp"
#include "toile/geometry/polygon.hpp"

namespace toile {

bool point_in_polygon(const Polygon& polygon, cv::Point2f p) {
  return geometry::polygon_contains(polygon, p);
}

double polygon_area(const Polygon& polygon) {
  return geometry::polygon_signed_area(polygon);
}

cv::Rect2f polygon_bounds(const Polygon& polygon) {
  if (polygon.empty()) return {};
  float x0 = polygon[0].x, x1 = x0, y0 = polygon[0].y, y1 = y0;
  for (const auto& p : polygon) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

cv::Rect region_bounds(const RegionShape& shape, float feather_px, cv::Size image_size) {
  if (shape.outline.size() < 3) return {};
  const cv::Rect2f b = polygon_bounds(shape.outline);
  const float x0 = b.x, y0 = b.y, x1 = b.x + b.width, y1 = b.y + b.height;
  const float grow = 3.0f * std::max(feather_px, 0.0f) + 1.0f;
  const cv::Rect r(
      cv::Point(static_cast<int>(std::floor(x0 - grow)), static_cast<int>(std::floor(y0 - grow))),
      cv::Point(static_cast<int>(std::ceil(x1 + grow)), static_cast<int>(std::ceil(y1 + grow))));
  return r & cv::Rect(cv::Point(0, 0), image_size);
}

namespace {

// Exact-area coverage by signed-area accumulation (the scanline technique of
// font rasterisers): every edge adds, to the cells it crosses, the signed
// area between it and the cell's right side; a running sum along each row
// then gives the winding-weighted coverage of every pixel. `acc` has
// (width + 2) floats per row.
// Adds one straight piece of an edge that stays within one scanline and
// within [0, width]: from x_a to x_b over signed height d.
void accumulate_piece(float* row, float xa, float xb, float d) {
  const float x_lo = std::min(xa, xb), x_hi = std::max(xa, xb);
  const int i_lo = floor_to_int(x_lo);
  const int i_hi = std::max(i_lo + 1, -floor_to_int(-x_hi));  // ceil
  if (i_hi == i_lo + 1) {
    // Within one pixel column: split by the mid-point's position.
    const float mid = 0.5f * (x_lo + x_hi) - static_cast<float>(i_lo);
    row[i_lo] += d * (1.0f - mid);
    row[i_lo + 1] += d * mid;
    return;
  }
  // Across several columns: with x uniform on [x_lo, x_hi] over the piece,
  // column i is covered by E[clamp(i + 1 − x, 0, 1)] = G(i + 1) − G(i),
  // G(t) = E[max(0, t − x)]; the buffer holds differences of coverage.
  const float inv = 1.0f / (x_hi - x_lo);
  const float mean = 0.5f * (x_lo + x_hi);
  const auto g = [&](float t) {
    if (t <= x_lo) return 0.0f;
    if (t >= x_hi) return t - mean;
    return 0.5f * (t - x_lo) * (t - x_lo) * inv;
  };
  float previous = 0.0f;
  for (int i = i_lo; i < i_hi; ++i) {
    const float c = g(static_cast<float>(i + 1)) - g(static_cast<float>(i));
    row[i] += d * (c - previous);
    previous = c;
  }
  row[i_hi] += d * (1.0f - previous);
}

// Adds an edge from p0 to p1 (rectangle-relative pixels). The parts of the
// edge left or right of the rectangle act as vertical edges on its border;
// each scanline piece is split where it crosses a border, so that clamping x
// keeps every pixel's coverage. Coordinates are bounded by validation; the
// edge's x is interpolated in double so steep or tiny edges stay finite.
void accumulate_edge(cv::Point2d p0, cv::Point2d p1, int width, int height,
                     std::vector<float>& acc) {
  if (!(p0.y != p1.y)) return;  // horizontal (or NaN): adds no winding
  const double dir = p0.y < p1.y ? 1.0 : -1.0;
  if (p0.y > p1.y) std::swap(p0, p1);
  const double w = width;
  const auto x_at = [&](double y) { return p0.x + (p1.x - p0.x) * ((y - p0.y) / (p1.y - p0.y)); };
  const int stride = width + 2;
  const int y_begin = static_cast<int>(std::clamp(std::floor(p0.y), 0.0, double(height)));
  const int y_end = static_cast<int>(std::clamp(std::ceil(p1.y), 0.0, double(height)));
  for (int y = y_begin; y < y_end; ++y) {
    const double ya = std::max<double>(y, p0.y), yb = std::min<double>(y + 1, p1.y);
    if (yb <= ya) continue;
    float* row = acc.data() + static_cast<std::size_t>(y) * stride;
    // Split points: where the piece crosses x = 0 or x = width.
    double cuts[4] = {ya, 0, 0, yb};
    int n = 1;
    const double xa = x_at(ya), xb = x_at(yb);
    for (const double border : {0.0, w}) {
      if ((xa - border) * (xb - border) < 0) {
        cuts[n++] = ya + (yb - ya) * (border - xa) / (xb - xa);
      }
    }
    if (n == 3 && cuts[1] > cuts[2]) std::swap(cuts[1], cuts[2]);
    cuts[n] = yb;
    for (int k = 0; k < n; ++k) {
      const double y0 = cuts[k], y1 = cuts[k + 1];
      if (y1 <= y0) continue;
      accumulate_piece(row, static_cast<float>(std::clamp(x_at(y0), 0.0, w)),
                       static_cast<float>(std::clamp(x_at(y1), 0.0, w)),
                       static_cast<float>((y1 - y0) * dir));
    }
  }
}

}  // namespace

cv::Mat rasterize_region(const RegionShape& shape, const cv::Rect& roi, float feather_px) {
  cv::Mat mask(roi.size(), CV_8UC1, cv::Scalar(0));
  if (roi.empty() || shape.outline.size() < 3) return mask;
  const int w = roi.width, h = roi.height;
  std::vector<float> acc(static_cast<std::size_t>(w + 2) * h, 0.0f);
  const cv::Point2d origin(roi.x, roi.y);
  auto add = [&](const Polygon& poly) {
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
      accumulate_edge(cv::Point2d(poly[j]) - origin, cv::Point2d(poly[i]) - origin, w, h, acc);
    }
  };
  add(shape.outline);
  for (const Polygon& hole : shape.holes) {
    if (hole.size() >= 3) add(hole);
  }
  tbb::parallel_for(0, h, [&](int y) {
    const float* a = acc.data() + static_cast<std::size_t>(y) * (w + 2);
    std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    float winding = 0.0f;
    for (int x = 0; x < w; ++x) {
      winding += a[x];
      // Even-odd rule on the fractional winding: distance to the nearest
      // even number, so holes cancel whatever their orientation.
      const float c = std::abs(winding - 2.0f * static_cast<float>(round_to_int(0.5f * winding)));
      m[x] = static_cast<std::uint8_t>(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f);
    }
  });
  if (feather_px > 8.0f) {
    // A wide feather is smooth at any scale: blur a reduced copy, so the cost
    // does not grow with the radius.
    const double scale = 4.0 / feather_px;
    cv::Mat small, blurred;
    cv::resize(mask, small, cv::Size(), scale, scale, cv::INTER_AREA);
    cv::GaussianBlur(small, blurred, cv::Size(0, 0), 4.0, 4.0, cv::BORDER_CONSTANT);
    cv::resize(blurred, mask, mask.size(), 0, 0, cv::INTER_LINEAR);
  } else if (feather_px > 0.0f) {
    cv::GaussianBlur(mask, mask, cv::Size(0, 0), feather_px, feather_px, cv::BORDER_CONSTANT);
  }
  return mask;
}

}  // namespace toile
