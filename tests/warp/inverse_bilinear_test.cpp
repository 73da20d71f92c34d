#include "toile/warp/inverse_bilinear_warp.hpp"

#include <random>

#include <gtest/gtest.h>

#include "warp/warp_test_util.hpp"

namespace toile {
namespace {

TEST(InverseBilinear, InvertsEquationOneOnRandomConvexCells) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> jitter(-12, 12), unit(0.02f, 0.98f);
  for (int k = 0; k < 500; ++k) {
    const cv::Point2f q[4] = {{0 + jitter(rng), 0 + jitter(rng)},
                              {100 + jitter(rng), 0 + jitter(rng)},
                              {100 + jitter(rng), 80 + jitter(rng)},
                              {0 + jitter(rng), 80 + jitter(rng)}};
    const float x = unit(rng), y = unit(rng);
    const cv::Point2f p = bilinear_point(q, x, y);
    const auto xy = inverse_bilinear(q, p);
    ASSERT_TRUE(xy.has_value()) << k;
    EXPECT_NEAR(xy->x, x, 1e-3f);
    EXPECT_NEAR(xy->y, y, 1e-3f);
  }
  const cv::Point2f square[4] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_FALSE(inverse_bilinear(square, {11, 5}).has_value());
  EXPECT_FALSE(inverse_bilinear(square, {5, -1}).has_value());
}

TEST(InverseBilinear, AKnownBilinearCellGivesTheHandComputedPoint) {
  // Destination: the axis-aligned cell [0,100]×[0,50], so a pixel's cell
  // position is known: x = px/100, y = py/50. Source: a skewed quad.
  const ControlMesh dst = make_control_mesh(cv::Rect2f(0, 0, 100, 50), 2, 2);
  // Row-major: top-left, top-right, bottom-left, bottom-right.
  const ControlMesh src{2, 2, {{10, 10}, {60, 20}, {0, 60}, {70, 90}}};
  const SamplingMap map = inverse_bilinear_sampling_map(src, dst, cv::Rect(0, 0, 100, 50));
  // Pixel (24, 9): centre (24.5, 9.5) → x = 0.245, y = 0.19.
  const float x = 0.245f, y = 0.19f;
  const float u01 = 10 + x * (60 - 10), u32 = 0 + x * (70 - 0);
  const float v01 = 10 + x * (20 - 10), v32 = 60 + x * (90 - 60);
  const cv::Vec2f uv = map.uv.at<cv::Vec2f>(9, 24);
  EXPECT_NEAR(uv[0], u01 + y * (u32 - u01), 1e-3f);
  EXPECT_NEAR(uv[1], v01 + y * (v32 - v01), 1e-3f);
  EXPECT_EQ(map.coverage.at<float>(9, 24), 1.0f);
}

TEST(InverseBilinear, IdentityTranslationAndAffineMapsAreExact) {
  const ControlMesh src = make_control_mesh(cv::Rect2f(20, 30, 200, 160), 5, 6);
  const cv::Matx23f maps[] = {
      {1, 0, 0, 0, 1, 0},                  // identity
      {1, 0, 10.3f, 0, 1, -4.2f},          // translation
      {1.2f, 0.15f, -8, -0.1f, 0.9f, 12},  // affine
  };
  for (const auto& a : maps) {
    const ControlMesh dst = test::transformed(src, a);
    const cv::Rect roi(0, 0, 300, 260);
    const SamplingMap map = inverse_bilinear_sampling_map(src, dst, roi);
    const cv::Matx22f lin(a(0, 0), a(0, 1), a(1, 0), a(1, 1));
    const cv::Matx22f inv = lin.inv();
    int inside = 0;
    for (int y = 0; y < roi.height; ++y)
      for (int x = 0; x < roi.width; ++x) {
        if (map.coverage.at<float>(y, x) == 0) continue;
        ++inside;
        const cv::Vec2f p(x + 0.5f - a(0, 2), y + 0.5f - a(1, 2));
        const cv::Vec2f expect = inv * p;
        const cv::Vec2f uv = map.uv.at<cv::Vec2f>(y, x);
        ASSERT_NEAR(uv[0], expect[0], 2e-3f) << x << "," << y;
        ASSERT_NEAR(uv[1], expect[1], 2e-3f) << x << "," << y;
      }
    // The mesh's area in pixels, within its perimeter.
    const double area = 200.0 * 160.0 * std::abs(cv::determinant(lin));
    EXPECT_NEAR(inside, area, 2 * (200 + 160) * 1.3);
  }
}

}  // namespace
}  // namespace toile
