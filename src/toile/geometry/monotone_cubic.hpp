#pragma once
// Monotone piecewise-cubic interpolation (Fritsch & Carlson 1980, "Monotone
// piecewise cubic interpolation", SIAM J. Numer. Anal. 17(2)): the knot
// slopes of a cubic Hermite curve that never overshoots its knots, so
// monotone knots give a monotone curve. Shared by the warp's mesh curves
// (float) and the avatar's torso profiles (double).

#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace toile::geometry {

/// The slope at each knot (x strictly increasing, at least two knots):
/// averaged secants, zero at local extrema and at the ends of flat
/// segments, the ends' own secants, then each segment's two slopes shrunk
/// into the circle of radius 3 (in units of its secant) that guarantees
/// monotonicity.
template <class T>
std::vector<T> fritsch_carlson_slopes(std::span<const T> x, std::span<const T> y) {
  const std::size_t n = x.size();
  std::vector<T> secant(n - 1), slope(n);
  for (std::size_t k = 0; k + 1 < n; ++k) secant[k] = (y[k + 1] - y[k]) / (x[k + 1] - x[k]);
  slope[0] = secant[0];
  slope[n - 1] = secant[n - 2];
  for (std::size_t k = 1; k + 1 < n; ++k) {
    slope[k] = (secant[k - 1] * secant[k] <= T(0)) ? T(0) : T(0.5) * (secant[k - 1] + secant[k]);
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (secant[k] == T(0)) {
      slope[k] = slope[k + 1] = T(0);
      continue;
    }
    const T a = slope[k] / secant[k], b = slope[k + 1] / secant[k];
    const T r2 = a * a + b * b;
    if (r2 > T(9)) {
      const T t = T(3) / std::sqrt(r2);
      slope[k] = t * a * secant[k];
      slope[k + 1] = t * b * secant[k];
    }
  }
  return slope;
}

}  // namespace toile::geometry
