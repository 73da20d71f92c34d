#include <cmath>

#include <gtest/gtest.h>

#include "toile/error.hpp"
#include "toile/mapping/fabric.hpp"
#include "toile/mapping/fabric_placement.hpp"
#include "toile/mapping/procedural_fabric.hpp"

namespace toile {
namespace {

double column_difference(const cv::Mat& img, int a, int b) {
  cv::Mat d;
  cv::absdiff(img.col(a), img.col(b), d);
  return cv::mean(d)[0] + cv::mean(d)[1] + cv::mean(d)[2];
}
double row_difference(const cv::Mat& img, int a, int b) {
  cv::Mat d;
  cv::absdiff(img.row(a), img.row(b), d);
  return cv::mean(d)[0] + cv::mean(d)[1] + cv::mean(d)[2];
}

TEST(ProceduralFabric, EveryGeneratorTilesWithoutASeam) {
  for (const std::string& name : procedural_fabric_names()) {
    const FabricImage f = make_procedural_fabric(name);
    ASSERT_FALSE(f.bgr.empty()) << name;
    const int w = f.bgr.cols, h = f.bgr.rows;
    // The step across the wrap (last column → first) must look like any step
    // between neighbouring columns inside the image.
    double worst_inside_x = 0, worst_inside_y = 0;
    for (int x = 0; x + 1 < w; ++x)
      worst_inside_x = std::max(worst_inside_x, column_difference(f.bgr, x, x + 1));
    for (int y = 0; y + 1 < h; ++y)
      worst_inside_y = std::max(worst_inside_y, row_difference(f.bgr, y, y + 1));
    EXPECT_LE(column_difference(f.bgr, w - 1, 0), worst_inside_x + 1e-9) << name;
    EXPECT_LE(row_difference(f.bgr, h - 1, 0), worst_inside_y + 1e-9) << name;
  }
}

TEST(ProceduralFabric, ParametersAreReadAndCheckedByName) {
  const FabricImage f = make_procedural_fabric("stripes:colors=ff0000/0000ff,period=1,ppcm=20");
  EXPECT_EQ(f.bgr.cols, 20);
  EXPECT_EQ(f.texels_per_cm_x, 20.0);
  const cv::Vec3b first = f.bgr.at<cv::Vec3b>(0, 0);
  EXPECT_GT(first[2], 200);  // red, BGR order
  EXPECT_LT(first[0], 30);
  EXPECT_THROW(make_procedural_fabric("paisley"), InputError);
  EXPECT_THROW(make_procedural_fabric("dots:period=-1"), InputError);
  EXPECT_THROW(make_procedural_fabric("dots:colors=zzz"), InputError);
  EXPECT_THROW(make_procedural_fabric("dots:size=3"), InputError);
}

TEST(FabricTexture, MipChainHalvesDownToOneTexelAndKeepsTheMeanColour) {
  FabricImage f = make_procedural_fabric("plaid");
  const FabricTexture t = prepare_fabric_texture(f, ShadingMode::kRatio);
  ASSERT_GT(t.levels.size(), 3u);
  EXPECT_EQ(t.levels.back().size(), cv::Size(1, 1));
  const cv::Scalar mean = cv::mean(f.bgr);
  const cv::Vec4f top = t.levels.back().at<cv::Vec4f>(0, 0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(top[c] * 255.0, mean[c], 3.0);
}

TEST(FabricTexture, ResamplingToPowerOfTwoKeepsTheRepeatAndItsSize) {
  // One period of a sinusoid across 100 texels (2.5 cm): after resampling to
  // 128 texels every texel must still lie on the same sinusoid, including
  // those next to the wrap.
  cv::Mat img(4, 100, CV_8UC3);
  for (int x = 0; x < 100; ++x) {
    const double v = 127.5 + 100 * std::sin(2 * CV_PI * (x + 0.5) / 100.0);
    img.col(x).setTo(cv::Scalar::all(v));
  }
  const FabricTexture t = prepare_fabric_texture(FabricImage{img, 40, 40}, ShadingMode::kRatio);
  const cv::Mat& l = t.levels[0];
  ASSERT_EQ(l.cols, 128);
  EXPECT_NEAR(l.cols / t.texels_per_cm_x, 2.5, 1e-12);
  EXPECT_NEAR(l.rows / t.texels_per_cm_y, 4 / 40.0, 1e-12);
  for (int x = 0; x < 128; ++x) {
    const double expect = (127.5 + 100 * std::sin(2 * CV_PI * (x + 0.5) / 128.0)) / 255.0;
    EXPECT_NEAR(l.at<cv::Vec4f>(1, x)[1], expect, 0.01) << x;
  }
}

TEST(FabricTexture, ReplaceModeTexelsCarryChromaticityAndIntensity) {
  const FabricImage f = solid_fabric({51, 102, 204});  // BGR
  const FabricTexture t = prepare_fabric_texture(f, ShadingMode::kReplace);
  const cv::Vec4f v = t.levels[0].at<cv::Vec4f>(0, 0);
  const float i = (51 + 102 + 204) / 3.0f / 255.0f;
  EXPECT_NEAR(v[3], i, 1e-6f);
  EXPECT_NEAR(v[0] * v[3], 51 / 255.0f, 1e-6f);
  EXPECT_NEAR(v[0] + v[1] + v[2], 3.0f, 1e-5f);  // 3 × normalised chromaticity
  // Black has no hue: it becomes grey at whatever intensity the photo gives.
  const cv::Vec4f b = prepare_fabric_texture(solid_fabric({0, 0, 0}), ShadingMode::kReplace)
                          .levels[0]
                          .at<cv::Vec4f>(0, 0);
  EXPECT_EQ(b, cv::Vec4f(1, 1, 1, 0));
}

TEST(FabricPlacement, ScaleRotationAndOffsetMapPhotoPixelsToTexels) {
  FabricPlacement p;
  p.px_per_cm = 10;  // 10 photo pixels show 1 cm
  const cv::Point2d origin(100, 50);
  auto apply = [](const cv::Matx23d& a, cv::Point2d q) {
    return cv::Point2d(a(0, 0) * q.x + a(0, 1) * q.y + a(0, 2),
                       a(1, 0) * q.x + a(1, 1) * q.y + a(1, 2));
  };
  cv::Matx23d a = placement_transform(p, origin, 40, 40);
  EXPECT_NEAR(apply(a, origin).x, 0, 1e-9);
  EXPECT_NEAR(apply(a, {110, 50}).x, 40, 1e-9);  // 1 cm right = 40 texels
  p.rotation_deg = 90;  // counter-clockwise on screen: the fabric's +x now points up
  a = placement_transform(p, origin, 40, 40);
  const cv::Point2d up = apply(a, {100, 40});  // 1 cm up on screen
  EXPECT_NEAR(up.x, 40, 1e-9);                 // shows the fabric's +x (its weft) after a 90° turn
  EXPECT_NEAR(up.y, 0, 1e-9);
  p.rotation_deg = 0;
  p.offset_cm = {0.5, 0.25};
  a = placement_transform(p, origin, 40, 40);
  EXPECT_NEAR(apply(a, origin).x, -20, 1e-9);
  EXPECT_NEAR(apply(a, origin).y, -10, 1e-9);
}

}  // namespace
}  // namespace toile
