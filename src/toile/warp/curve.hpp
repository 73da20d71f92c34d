#pragma once
// One-dimensional interpolating curves through mesh rows and columns, used by
// the two-pass warp: linear, or monotone cubic (Fritsch–Carlson,
// geometry/monotone_cubic.hpp), which never overshoots its knots, so a
// monotone set of knots gives a monotone curve.

#include <array>
#include <span>
#include <vector>

namespace toile {

enum class Interpolation { kLinear, kMonotoneCubic };

/// y(x) through knots with strictly increasing x (at least two). Outside
/// [x.front(), x.back()] the curve continues as a straight line with its end
/// slope, so that a warp line that leaves one mesh row's span early still
/// sees the row's continuation (an affine mesh stays exactly affine).
class Curve {
 public:
  Curve() = default;
  Curve(std::span<const float> x, std::span<const float> y, Interpolation interpolation);

  float operator()(float x) const;
  /// Evaluates at x0, x0 + step, …, n points (step > 0), walking the knots
  /// once instead of searching for each point.
  void sample(float x0, float step, int n, float* out) const;

 private:
  // Segment k as a polynomial in d = x − x_[k]: c0 + c1·d + c2·d² + c3·d³.
  float segment(std::size_t k, float x) const {
    const auto& c = coef_[k];
    const float d = x - x_[k];
    return c[0] + d * (c[1] + d * (c[2] + d * c[3]));
  }
  float extrapolate(float x) const;

  std::vector<float> x_;
  std::vector<std::array<float, 4>> coef_;  // one per segment
  float slope_front_ = 0, slope_back_ = 0;
};

}  // namespace toile
