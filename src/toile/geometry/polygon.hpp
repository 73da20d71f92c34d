#pragma once
// Plane polygons, for every module that has them: photo regions
// (cv::Point2f), pattern outlines and body sections (Eigen::Vector2d). One
// implementation, templated on the point type, so the even-odd rule and the
// shoelace formula are written once.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace toile::geometry {

/// A point's coordinates, whether the type has members (cv::Point2f) or
/// accessors (Eigen::Vector2d).
template <class Point>
double x_of(const Point& p) {
  if constexpr (requires { p.x(); }) {
    return static_cast<double>(p.x());
  } else {
    return static_cast<double>(p.x);
  }
}
template <class Point>
double y_of(const Point& p) {
  if constexpr (requires { p.y(); }) {
    return static_cast<double>(p.y());
  } else {
    return static_cast<double>(p.y);
  }
}

/// Whether `q` is inside the closed polygon, by the even-odd (crossing
/// number) rule: a ray from q crosses the outline an odd number of times.
/// A self-intersecting outline's overlaps count as outside.
template <class Polygon, class Point>
bool polygon_contains(const Polygon& polygon, const Point& q) {
  bool inside = false;
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  const double qx = x_of(q), qy = y_of(q);
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const double ax = x_of(polygon[i]), ay = y_of(polygon[i]);
    const double bx = x_of(polygon[j]), by = y_of(polygon[j]);
    if ((ay > qy) != (by > qy) && qx < (bx - ax) * (qy - ay) / (by - ay) + ax) inside = !inside;
  }
  return inside;
}

/// The signed area of a closed polygon (the shoelace formula): positive when
/// it runs counter-clockwise in a y-up frame.
template <class Polygon>
double polygon_signed_area(const Polygon& polygon) {
  double twice = 0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    twice += x_of(polygon[j]) * y_of(polygon[i]) - x_of(polygon[i]) * y_of(polygon[j]);
  }
  return 0.5 * twice;
}

/// The distance from `q` to the closed polygon's outline (not its inside).
template <class Polygon, class Point>
double polygon_outline_distance(const Polygon& polygon, const Point& q) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = polygon.size();
  const double qx = x_of(q), qy = y_of(q);
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const double ax = x_of(polygon[j]), ay = y_of(polygon[j]);
    const double dx = x_of(polygon[i]) - ax, dy = y_of(polygon[i]) - ay;
    const double length2 = std::max(dx * dx + dy * dy, 1e-300);
    const double t = std::clamp(((qx - ax) * dx + (qy - ay) * dy) / length2, 0.0, 1.0);
    best = std::min(best, std::hypot(ax + t * dx - qx, ay + t * dy - qy));
  }
  return best;
}

}  // namespace toile::geometry
