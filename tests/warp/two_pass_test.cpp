#include "toile/warp/two_pass_warp.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "toile/warp/inverse_bilinear_warp.hpp"
#include "warp/warp_test_util.hpp"

namespace toile {
namespace {

// Largest error of the map against the exact inverse of an affine map, over
// pixels fully inside the destination mesh.
float affine_map_error(const SamplingMap& map, const cv::Matx23f& a) {
  const cv::Matx22f inv = cv::Matx22f(a(0, 0), a(0, 1), a(1, 0), a(1, 1)).inv();
  float worst = 0;
  for (int y = 0; y < map.roi.height; ++y)
    for (int x = 0; x < map.roi.width; ++x) {
      if (map.coverage.at<float>(y, x) < 0.999f) continue;
      const cv::Vec2f p(map.roi.x + x + 0.5f - a(0, 2), map.roi.y + y + 0.5f - a(1, 2));
      const cv::Vec2f e = inv * p;
      const cv::Vec2f uv = map.uv.at<cv::Vec2f>(y, x);
      worst = std::max({worst, std::abs(uv[0] - e[0]), std::abs(uv[1] - e[1])});
    }
  return worst;
}

TEST(TwoPassWarp, IdentityTranslationAndAffineMapsAreExact) {
  const ControlMesh src = make_control_mesh(cv::Rect2f(20, 30, 200, 160), 5, 6);
  const cv::Matx23f maps[] = {
      {1, 0, 0, 0, 1, 0},
      {1, 0, 10.3f, 0, 1, -4.2f},
      {1.2f, 0.15f, -8, -0.1f, 0.9f, 12},
      {0.45f, 0, 30, 0, 0.5f, 20},  // minifying: area averaging of a linear field
  };
  for (Interpolation interp : {Interpolation::kLinear, Interpolation::kMonotoneCubic}) {
    for (const auto& a : maps) {
      const ControlMesh dst = test::transformed(src, a);
      const SamplingMap map = two_pass_sampling_map(src, dst, cv::Rect(0, 0, 300, 260), interp);
      EXPECT_LT(affine_map_error(map, a), 0.02f);
    }
  }
}

TEST(TwoPassWarp, MapsOfOffsetRectanglesMatchTheFullMap) {
  // The mapper asks for the map of a region's rectangle, not of the photo.
  const ControlMesh src = make_control_mesh(cv::Rect2f(20, 30, 200, 160), 4, 5);
  const ControlMesh dst = test::gently_deformed(src, 10.0f, 9);
  for (Interpolation interp : {Interpolation::kLinear, Interpolation::kMonotoneCubic}) {
    const SamplingMap full = two_pass_sampling_map(src, dst, cv::Rect(0, 0, 260, 220), interp);
    const cv::Rect part(37, 41, 120, 90);
    const SamplingMap sub = two_pass_sampling_map(src, dst, part, interp);
    EXPECT_LT(cv::norm(sub.uv, full.uv(part), cv::NORM_INF), 1e-3);
    EXPECT_LT(cv::norm(sub.coverage, full.coverage(part), cv::NORM_INF), 1e-4);
  }
  // And the exact affine case on an offset rectangle.
  const cv::Matx23f a(1.1f, 0.1f, 5, -0.05f, 0.95f, 8);
  const SamplingMap m = two_pass_sampling_map(src, test::transformed(src, a),
                                              cv::Rect(50, 60, 100, 80), Interpolation::kLinear);
  EXPECT_LT(affine_map_error(m, a), 0.02f);
}

TEST(TwoPassWarp, CoverageIsOneInsideZeroOutsideAndFractionalOnTheEdge) {
  const ControlMesh src = make_control_mesh(cv::Rect2f(10, 10, 50, 40), 3, 3);
  const ControlMesh dst = make_control_mesh(cv::Rect2f(20.5f, 15.25f, 50, 40), 3, 3);
  const SamplingMap map =
      two_pass_sampling_map(src, dst, cv::Rect(0, 0, 100, 80), Interpolation::kLinear);
  EXPECT_FLOAT_EQ(map.coverage.at<float>(30, 40), 1.0f);
  EXPECT_FLOAT_EQ(map.coverage.at<float>(5, 5), 0.0f);
  EXPECT_FLOAT_EQ(map.coverage.at<float>(30, 75), 0.0f);
  EXPECT_NEAR(map.coverage.at<float>(30, 20), 0.5f, 1e-4f);   // x edge at 20.5
  EXPECT_NEAR(map.coverage.at<float>(15, 40), 0.75f, 1e-4f);  // y edge at 15.25
}

TEST(TwoPassWarp, MinifyingACheckerboardAveragesInsteadOfAliasing) {
  const cv::Mat board = test::checkerboard({400, 400}, 2);
  const ControlMesh src = make_control_mesh(cv::Rect2f(0, 0, 400, 400), 3, 3);
  const ControlMesh dst = make_control_mesh(cv::Rect2f(0, 0, 100, 100), 3, 3);  // 4× smaller
  const cv::Mat out =
      two_pass_mesh_warp(board, {0, 0}, src, dst, cv::Rect(0, 0, 100, 100), Interpolation::kLinear);
  cv::Mat value;
  cv::extractChannel(out, value, 0);
  cv::Scalar mean, stddev;
  cv::meanStdDev(value(cv::Rect(5, 5, 90, 90)), mean, stddev);
  EXPECT_NEAR(mean[0], 0.5, 0.01);
  EXPECT_LT(stddev[0], 0.05);  // point sampling would give 0s and 1s (stddev 0.5)
}

TEST(TwoPassWarp, AgreesWithTheInverseBilinearWarpOnADeformedMesh) {
  const ControlMesh src = make_control_mesh(cv::Rect2f(0, 0, 320, 240), 5, 5);
  const ControlMesh dst = test::gently_deformed(src, 12.0f, 11);
  ASSERT_FALSE(find_fold_over(dst, true).has_value());
  const cv::Rect roi(0, 0, 320, 240);
  const SamplingMap a = two_pass_sampling_map(src, dst, roi, Interpolation::kLinear);
  const SamplingMap b = inverse_bilinear_sampling_map(src, dst, roi);
  double sum = 0;
  int n = 0;
  for (int y = 0; y < roi.height; ++y)
    for (int x = 0; x < roi.width; ++x) {
      if (a.coverage.at<float>(y, x) < 1 || b.coverage.at<float>(y, x) < 1) continue;
      const cv::Vec2f d = a.uv.at<cv::Vec2f>(y, x) - b.uv.at<cv::Vec2f>(y, x);
      sum += std::hypot(d[0], d[1]);
      ++n;
    }
  ASSERT_GT(n, 60000);
  // The two methods interpolate cells differently (separable lines versus
  // bilinear patches) but must agree to within a fraction of a pixel on average.
  EXPECT_LT(sum / n, 0.6);

  // And the fabric they show: a checkerboard seen through both maps.
  const cv::Mat board = test::checkerboard({330, 250}, 16);
  const cv::Mat wa = sample_through_map(board, {0, 0}, a);
  const cv::Mat wb = sample_through_map(board, {0, 0}, b);
  EXPECT_LT(cv::mean(cv::abs(wa - wb))[0], 0.04);
}

TEST(TwoPassWarp, CoordinateMapEqualsTheGenericWarpOfACoordinateImage) {
  // two_pass_sampling_map computes the warp of the source plane's own
  // coordinates directly; warping an image of those coordinates with the
  // general two-pass warp must give the same map.
  const ControlMesh src = make_control_mesh(cv::Rect2f(4, 6, 300, 220), 5, 6);
  const ControlMesh dst = test::gently_deformed(src, 14.0f, 5);
  const cv::Rect roi(0, 0, 320, 240);
  for (Interpolation interp : {Interpolation::kLinear, Interpolation::kMonotoneCubic}) {
    cv::Mat coords(240, 320, CV_32FC2);
    for (int y = 0; y < coords.rows; ++y)
      for (int x = 0; x < coords.cols; ++x) coords.at<cv::Vec2f>(y, x) = {x + 0.5f, y + 0.5f};
    const cv::Mat warped = two_pass_mesh_warp(coords, {0, 0}, src, dst, roi, interp);
    const SamplingMap map = two_pass_sampling_map(src, dst, roi, interp);
    double worst = 0, coverage_worst = 0;
    for (int y = 0; y < roi.height; ++y)
      for (int x = 0; x < roi.width; ++x) {
        const cv::Vec3f g = warped.at<cv::Vec3f>(y, x);
        coverage_worst =
            std::max<double>(coverage_worst, std::abs(g[2] - map.coverage.at<float>(y, x)));
        if (g[2] < 0.999f) continue;
        const cv::Vec2f uv = map.uv.at<cv::Vec2f>(y, x);
        worst = std::max<double>({worst, std::abs(uv[0] - g[0]), std::abs(uv[1] - g[1])});
      }
    // The direct form takes mid-points where the general warp integrates.
    EXPECT_LT(worst, 0.06) << static_cast<int>(interp);
    EXPECT_LT(coverage_worst, 0.02);
  }
}

TEST(TwoPassWarp, WarpsAnImageSoSourceMeshPointsLandOnDestinationPoints) {
  // A single bright dot at a source mesh point must appear at the matching
  // destination point.
  cv::Mat img(200, 200, CV_32FC1, cv::Scalar(0));
  cv::circle(img, {100, 100}, 3, cv::Scalar(1), cv::FILLED);
  const ControlMesh src = make_control_mesh(cv::Rect2f(0.5f, 0.5f, 200, 200), 3, 3);
  ControlMesh dst = src;
  dst.at(1, 1) = {130.5f, 80.5f};
  const cv::Mat out = two_pass_mesh_warp(img, {0, 0}, src, dst, cv::Rect(0, 0, 200, 200),
                                         Interpolation::kMonotoneCubic);
  cv::Mat value;
  cv::extractChannel(out, value, 0);
  cv::Point peak;
  cv::minMaxLoc(value, nullptr, nullptr, nullptr, &peak);
  EXPECT_NEAR(peak.x, 130, 2);
  EXPECT_NEAR(peak.y, 80, 2);
}

}  // namespace
}  // namespace toile
