#include "toile/warp/curve.hpp"

#include <algorithm>
#include <cmath>

#include "toile/geometry/monotone_cubic.hpp"

namespace toile {

Curve::Curve(std::span<const float> x, std::span<const float> y, Interpolation interpolation)
    : x_(x.begin(), x.end()) {
  const std::size_t n = x.size();
  std::vector<float> secant(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) secant[k] = (y[k + 1] - y[k]) / (x[k + 1] - x[k]);
  const bool cubic = interpolation == Interpolation::kMonotoneCubic && n > 2;
  std::vector<float> slope = cubic ? geometry::fritsch_carlson_slopes(x, y) : std::vector<float>(n);
  if (!cubic) {
    slope[0] = secant[0];
    slope[n - 1] = secant[n - 2];
  }
  coef_.resize(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (!cubic) {
      coef_[k] = {y[k], secant[k], 0.0f, 0.0f};
      continue;
    }
    // The cubic Hermite segment with end values y[k], y[k+1] and slopes
    // m0, m1, written as a polynomial in d = x − x[k].
    const float h = x[k + 1] - x[k], m0 = slope[k], m1 = slope[k + 1];
    coef_[k] = {y[k], m0, (3.0f * secant[k] - 2.0f * m0 - m1) / h,
                (m0 + m1 - 2.0f * secant[k]) / (h * h)};
  }
  slope_front_ = slope[0];
  slope_back_ = slope[n - 1];
}

float Curve::extrapolate(float x) const {
  if (x <= x_.front()) return coef_.front()[0] + slope_front_ * (x - x_.front());
  const std::size_t k = coef_.size() - 1;
  return segment(k, x_.back()) + slope_back_ * (x - x_.back());
}

float Curve::operator()(float x) const {
  if (x <= x_.front() || x >= x_.back()) return extrapolate(x);
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
  return segment(k, x);
}

void Curve::sample(float x0, float step, int n, float* out) const {
  std::size_t k = 0;
  const std::size_t last = coef_.size() - 1;
  for (int i = 0; i < n; ++i) {
    const float x = x0 + step * static_cast<float>(i);
    if (x <= x_.front() || x >= x_.back()) {
      out[i] = extrapolate(x);
      continue;
    }
    while (k < last && x >= x_[k + 1]) ++k;
    out[i] = segment(k, x);
  }
}

}  // namespace toile
