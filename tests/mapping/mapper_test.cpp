#include "toile/mapping/mapper.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "test_util.hpp"
#include "toile/image/hsi.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/procedural_fabric.hpp"
#include "toile/mapping/sample_scene.hpp"

namespace toile {
namespace {

// A square region over pixels [20, 80)² of a 100 × 100 photo, identity mesh,
// fabric texels aligned 1:1 with photo pixels (so no interpolation; the
// fabrics are 128 × 128 so the renderer need not resample them).
RegionSpec aligned_square(ShadingMode mode) {
  RegionSpec r;
  r.name = "square";
  r.fabric_id = "f";
  r.shape.outline = {{20, 20}, {80, 20}, {80, 80}, {20, 80}};
  r.placement.px_per_cm = 40;  // = the fabric's texels per cm
  r.shading = {mode, 1.0f, 0.0f, 0.9f};
  r.source_mesh = make_control_mesh(cv::Rect2f(0, 0, 100, 100), 3, 3);
  r.dest_mesh = r.source_mesh;
  r.method = WarpMethod::kInverseBilinear;
  return r;
}

cv::Mat noise_image(cv::Size size, unsigned seed) {
  cv::Mat img(size, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(img, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(256));
  return img;
}

TEST(Mapper, OutsideEveryRegionThePhotoIsUntouchedBitForBit) {
  const cv::Mat photo = noise_image({100, 100}, 1);
  FabricSet fabrics{{"f", FabricImage{noise_image({128, 128}, 2), 40, 40}}};
  RegionSpec r = aligned_square(ShadingMode::kRatio);
  r.feather_px = 2.0f;
  Mapper mapper(photo);
  const cv::Mat out = mapper.render({r}, fabrics);
  const cv::Rect touched = region_bounds(r.shape, r.feather_px, photo.size());
  int changed_inside = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) {
      const bool same = out.at<cv::Vec3b>(y, x) == photo.at<cv::Vec3b>(y, x);
      if (!touched.contains({x, y})) {
        ASSERT_TRUE(same) << x << "," << y;
      }
      if (x >= 30 && x < 70 && y >= 30 && y < 70 && !same) ++changed_inside;
    }
  EXPECT_GT(changed_inside, 1500);
}

TEST(Mapper, ReplaceModeEqualsTheLiteralHsiReplacement) {
  // The renderer's fast form c·I_photo must give HSI→RGB(H_fabric, S_fabric,
  // I_photo) of Eq. (2)–(6), clipped keeping hue.
  const cv::Mat photo = noise_image({100, 100}, 3);
  const cv::Mat fabric_img = noise_image({128, 128}, 4);
  FabricSet fabrics{{"f", FabricImage{fabric_img, 40, 40}}};
  Mapper mapper(photo);
  const cv::Mat out = mapper.render({aligned_square(ShadingMode::kReplace)}, fabrics);
  int checked = 0;
  for (int y = 25; y < 75; ++y)
    for (int x = 25; x < 75; ++x) {
      const cv::Vec3b f = fabric_img.at<cv::Vec3b>(y, x), p = photo.at<cv::Vec3b>(y, x);
      const Hsi fh = rgb_to_hsi({f[2] / 255.0f, f[1] / 255.0f, f[0] / 255.0f});
      const float i = hsi_intensity({p[2] / 255.0f, p[1] / 255.0f, p[0] / 255.0f});
      const Rgb expect = clip_to_gamut_keeping_hue(hsi_to_rgb({fh.h, fh.s, i}));
      const cv::Vec3b o = out.at<cv::Vec3b>(y, x);
      ASSERT_NEAR(o[2], expect.r * 255, 1.01) << x << "," << y;
      ASSERT_NEAR(o[1], expect.g * 255, 1.01);
      ASSERT_NEAR(o[0], expect.b * 255, 1.01);
      ++checked;
    }
  EXPECT_EQ(checked, 2500);
}

TEST(Mapper, RatioModeShowsTheFabricAsIsWherePhotoIsAtItsReferenceLevel) {
  const cv::Mat photo(100, 100, CV_8UC3, cv::Scalar(180, 180, 180));
  const cv::Mat fabric_img = noise_image({128, 128}, 5);
  FabricSet fabrics{{"f", FabricImage{fabric_img, 40, 40}}};
  Mapper mapper(photo);
  const cv::Mat out = mapper.render({aligned_square(ShadingMode::kRatio)}, fabrics);
  EXPECT_LE(
      cv::norm(out(cv::Rect(25, 25, 50, 50)), fabric_img(cv::Rect(25, 25, 50, 50)), cv::NORM_INF),
      1.0);
}

TEST(Mapper, TheFabricStartsAtTheSourceMeshsTopLeftCorner) {
  // Placement: fabric texel (0, 0) sits at the source mesh's top-left corner
  // (37, 21) here, 1 photo pixel per texel; ratio mode on a uniform photo
  // shows the fabric as it is, so pixel (x, y) shows texel (x − 37, y − 21).
  const cv::Mat photo(120, 120, CV_8UC3, cv::Scalar(180, 180, 180));
  const cv::Mat fabric_img = noise_image({128, 128}, 6);
  FabricSet fabrics{{"f", FabricImage{fabric_img, 40, 40}}};
  RegionSpec r = aligned_square(ShadingMode::kRatio);
  r.shape.outline = {{40, 30}, {100, 30}, {100, 100}, {40, 100}};
  r.source_mesh = make_control_mesh(cv::Rect2f(37, 21, 80, 90), 3, 3);
  r.dest_mesh = r.source_mesh;
  Mapper mapper(photo);
  const cv::Mat out = mapper.render({r}, fabrics);
  EXPECT_LE(cv::norm(out(cv::Rect(45, 35, 50, 60)), fabric_img(cv::Rect(45 - 37, 35 - 21, 50, 60)),
                     cv::NORM_INF),
            1.0);
}

TEST(Mapper, LuminosityModeGivesTheFabricsMeanLumaWherePhotoIsAtItsReference) {
  // Uniform photo: Y_photo = Y_ref everywhere, so every output pixel's luma
  // is K, the fabric's mean luma, and its chromaticity is the fabric's.
  const cv::Mat photo(100, 100, CV_8UC3, cv::Scalar(150, 150, 150));
  const cv::Mat fabric_img = noise_image({128, 128}, 8);
  FabricSet fabrics{{"f", FabricImage{fabric_img, 40, 40}}};
  Mapper mapper(photo);
  const cv::Mat out = mapper.render({aligned_square(ShadingMode::kLuminosity)}, fabrics);
  const float k = prepare_fabric_texture(fabrics.at("f"), ShadingMode::kLuminosity).k;
  for (int y = 30; y < 70; y += 3)
    for (int x = 30; x < 70; x += 3) {
      const cv::Vec3b o = out.at<cv::Vec3b>(y, x), f = fabric_img.at<cv::Vec3b>(y, x);
      const Rgb oc{o[2] / 255.0f, o[1] / 255.0f, o[0] / 255.0f};
      const Rgb fc{f[2] / 255.0f, f[1] / 255.0f, f[0] / 255.0f};
      if (std::max({fc.r, fc.g, fc.b}) / std::max(luma(fc), 1e-3f) * k > 1.0f) continue;  // clipped
      EXPECT_NEAR(luma(oc), k, 3.0f / 255) << x << "," << y;
      if (luma(fc) > 0.1f) {
        EXPECT_NEAR(oc.r / luma(oc), fc.r / luma(fc), 0.05f);
      }
    }
}

TEST(Mapper, GlossAddsThePartAboveTheDiffuseLevel) {
  // A grey photo (I = 100/255) with a small bright spot (200/255, 29 pixels).
  // The diffuse level is a local mean over a box of at least 27 × 27 pixels
  // for this 320-pixel region, so at the spot it lies between 100 and
  // 100 + 29 · 100 / 729 ≈ 104: gloss 1 adds 96–100 levels there.
  cv::Mat photo(400, 400, CV_8UC3, cv::Scalar(100, 100, 100));
  cv::circle(photo, {200, 200}, 3, cv::Scalar(200, 200, 200), cv::FILLED);
  FabricSet fabrics{{"f", solid_fabric({60, 60, 60})}};
  RegionSpec matte = aligned_square(ShadingMode::kRatio);
  matte.shape.outline = {{40, 40}, {360, 40}, {360, 360}, {40, 360}};
  matte.source_mesh = make_control_mesh(cv::Rect2f(0, 0, 400, 400), 3, 3);
  matte.dest_mesh = matte.source_mesh;
  RegionSpec glossy = matte;
  glossy.shading.gloss = 1.0f;
  Mapper mapper(photo);
  const cv::Mat a = mapper.render({matte}, fabrics), b = mapper.render({glossy}, fabrics);
  const int added = b.at<cv::Vec3b>(200, 200)[1] - a.at<cv::Vec3b>(200, 200)[1];
  EXPECT_GE(added, 95);
  EXPECT_LE(added, 101);
  EXPECT_LE(std::abs(b.at<cv::Vec3b>(100, 100)[1] - a.at<cv::Vec3b>(100, 100)[1]), 1);
}

TEST(Mapper, AColourUnderThePhotosShadingKeepsItsHue) {
  SampleScene scene = make_sample_scene();
  RegionSpec& r = scene.document.regions[0];
  r.fabric_id.clear();
  r.color = cv::Vec3b(40, 40, 200);  // a red, BGR
  r.shading.mode = ShadingMode::kReplace;
  r.shading.gloss = 0;
  Mapper mapper(scene.photo);
  const cv::Mat out = mapper.render(scene.document.regions, {});
  const Hsi want = rgb_to_hsi({200 / 255.0f, 40 / 255.0f, 40 / 255.0f});
  int n = 0;
  for (int y = 300; y < 780; y += 7) {
    const cv::Vec3b o = out.at<cv::Vec3b>(y, 384), p = scene.photo.at<cv::Vec3b>(y, 384);
    const Hsi h = rgb_to_hsi({o[2] / 255.0f, o[1] / 255.0f, o[0] / 255.0f});
    const float i_photo = (p[0] + p[1] + p[2]) / 765.0f;
    EXPECT_NEAR(h.h, want.h, 2.0f);
    EXPECT_NEAR(h.i, i_photo, 0.01f);
    ++n;
  }
  EXPECT_GT(n, 50);
}

TEST(Mapper, FoldsOfTheSamplePhotoSurviveTheMapping) {
  // The mapped dress's lightness must follow the illumination the photo was
  // drawn with: a plain fabric in ratio mode correlates with it strongly.
  SampleScene scene = make_sample_scene();
  RegionSpec& r = scene.document.regions[0];
  r.fabric_id.clear();
  r.color = cv::Vec3b(120, 160, 90);
  r.shading.gloss = 0;
  Mapper mapper(scene.photo);
  const cv::Mat out = mapper.render(scene.document.regions, {});
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int n = 0;
  for (int y = 460; y < 790; ++y)
    for (int x = 250; x < 520; ++x) {
      const float truth = scene.shading_truth.at<float>(y, x);
      if (truth <= 0) continue;
      const cv::Vec3b o = out.at<cv::Vec3b>(y, x);
      const double l = (o[0] + o[1] + o[2]) / 765.0;
      sx += truth;
      sy += l;
      sxx += truth * truth;
      syy += l * l;
      sxy += truth * l;
      ++n;
    }
  const double cov = sxy / n - sx / n * sy / n;
  const double corr = cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
  EXPECT_GT(n, 40000);
  EXPECT_GT(corr, 0.97);
}

TEST(Mapper, SwappingTheFabricReusesTheRegionCache) {
  SampleScene scene = make_sample_scene();
  Mapper mapper(scene.photo);
  FabricSet fabrics{{"fabric", make_procedural_fabric("plaid")}};
  MappingStats stats;
  const cv::Mat first = mapper.render(scene.document.regions, fabrics, &stats);
  EXPECT_EQ(stats.cache_hits, 0u);
  fabrics["fabric"] = make_procedural_fabric("dots");
  const cv::Mat second = mapper.render(scene.document.regions, fabrics, &stats);
  EXPECT_EQ(stats.cache_hits, 1u);
  EXPECT_GT(cv::norm(first, second, cv::NORM_L1), 0.0);
  // The cached render equals a render from scratch.
  Mapper fresh(scene.photo);
  EXPECT_EQ(cv::norm(fresh.render(scene.document.regions, fabrics), second, cv::NORM_INF), 0.0);
  // Moving a mesh point rebuilds the cache.
  scene.document.regions[0].dest_mesh.at(4, 3).x += 6;
  mapper.render(scene.document.regions, fabrics, &stats);
  EXPECT_EQ(stats.cache_hits, 0u);
}

TEST(Mapper, BothWarpMethodsGiveNearlyTheSameResult) {
  SampleScene scene = make_sample_scene("stripes");
  const FabricSet fabrics = load_fabrics(scene.document, {});
  Mapper a(scene.photo), b(scene.photo);
  const cv::Mat two_pass = a.render(scene.document.regions, fabrics);
  scene.document.regions[0].method = WarpMethod::kInverseBilinear;
  const cv::Mat one_pass = b.render(scene.document.regions, fabrics);
  // Compare over the dress only (most of the photo is untouched by both).
  const cv::Rect dress = region_bounds(scene.document.regions[0].shape, 1, scene.photo.size());
  cv::Mat diff;
  cv::absdiff(two_pass(dress), one_pass(dress), diff);
  EXPECT_LT(cv::mean(diff)[0], 12.0);
}

TEST(Mapper, VectorAndOnePixelRenderersAgree) {
  if (!use_vector_renderer()) GTEST_SKIP() << "this CPU has no AVX2: only one renderer";
  // A mesh that compresses and stretches the fabric so that pixels fall on
  // many mip levels and blends, a feathered edge for partial alpha, gloss.
  SampleScene scene = make_sample_scene("twill");
  scene.document.regions[0].dest_mesh.at(5, 3).x += 25;
  scene.document.regions[0].placement.rotation_deg = 17;
  const FabricSet fabrics = load_fabrics(scene.document, {});
  const RegionCache cache = build_region(scene.photo, scene.document.regions[0]);
  const FabricTexture tex = prepare_fabric_texture(fabrics.at("fabric"), ShadingMode::kRatio);
  cv::Mat vector_out = scene.photo.clone(), scalar_out = scene.photo.clone();
  render_region(cache, tex, scene.document.regions[0].placement, 0.4f, vector_out);
  set_vector_renderer_enabled(false);
  render_region(cache, tex, scene.document.regions[0].placement, 0.4f, scalar_out);
  set_vector_renderer_enabled(true);
  EXPECT_LE(cv::norm(vector_out, scalar_out, cv::NORM_INF), 1.0);
  EXPECT_GT(cv::norm(vector_out, scene.photo, cv::NORM_L1), 0.0);
}

TEST(Mapper, MapsARealFabricOntoARealPhoto) {
  const auto data = test::shared_data();
  if (data.empty()) GTEST_SKIP() << "../shared/data is absent: real photo test skipped";
  const cv::Mat photo = load_image(data / "photos/ootd_model_9_white_dress_fullbody.png");
  FabricImage fabric;
  fabric.bgr = load_image(data / "fabrics/openclipart_pattern-checkers-2.png");
  fabric.texels_per_cm_x = fabric.texels_per_cm_y = fabric.bgr.cols / 4.0;
  RegionSpec r;
  r.fabric_id = "checks";
  r.shape.outline = {{300, 400}, {470, 400}, {480, 600}, {290, 600}};
  r.source_mesh = make_control_mesh(polygon_bounds(r.shape.outline), 4, 4);
  r.dest_mesh = r.source_mesh;
  Mapper mapper(photo);
  MappingStats stats;
  const cv::Mat out = mapper.render({r}, {{"checks", fabric}}, &stats);
  EXPECT_GT(stats.mapped_pixels, 30000u);
  EXPECT_EQ(cv::norm(out(cv::Rect(0, 0, 200, 200)), photo(cv::Rect(0, 0, 200, 200)), cv::NORM_INF),
            0.0);
}

}  // namespace
}  // namespace toile
