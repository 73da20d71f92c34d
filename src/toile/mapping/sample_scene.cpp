#include "toile/mapping/sample_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace toile {
namespace {

constexpr int kWidth = 768, kHeight = 1024;
constexpr float kPi = std::numbers::pi_v<float>;

// The dress silhouette: half-widths around the centre line at given heights.
struct Profile {
  float y, half_width;
};
constexpr float kCentre = 384.0f;
constexpr Profile kDress[] = {{250, 70}, {262, 86},  {300, 98},  {340, 96},  {400, 80},
                              {430, 78}, {520, 104}, {620, 130}, {720, 156}, {800, 176}};

float half_width_at(float y) {
  const auto* p = std::begin(kDress);
  if (y <= p->y) return p->half_width;
  for (; p + 1 != std::end(kDress); ++p) {
    if (y <= (p + 1)->y) {
      const float t = (y - p->y) / ((p + 1)->y - p->y);
      return p->half_width + t * ((p + 1)->half_width - p->half_width);
    }
  }
  return p->half_width;
}

// The hem sags a little at the front: the bottom edge is a gentle curve.
float hem_y(float x) {
  const float t = (x - kCentre) / 176.0f;
  return 800.0f + 14.0f * (1.0f - t * t);
}

Polygon dress_outline() {
  Polygon left, right;
  for (const Profile& p : kDress) {
    left.emplace_back(kCentre - p.half_width, p.y);
    right.emplace_back(kCentre + p.half_width, p.y);
  }
  Polygon outline;
  // Neckline: a shallow scoop between the straps.
  outline.emplace_back(kCentre - 70, 250);
  outline.emplace_back(kCentre - 44, 250);
  for (int k = 1; k < 8; ++k) {
    const float t = static_cast<float>(k) / 8.0f;
    outline.emplace_back(kCentre - 44 + 88 * t, 250 + 34 * std::sin(kPi * t));
  }
  outline.emplace_back(kCentre + 44, 250);
  for (const auto& p : right) outline.push_back(p);
  for (int k = 1; k < 16; ++k) {  // hem, right to left
    const float x = kCentre + 176 - 352 * static_cast<float>(k) / 16.0f;
    outline.emplace_back(x, hem_y(x));
  }
  for (auto it = left.rbegin(); it != left.rend(); ++it) outline.push_back(*it);
  outline.pop_back();  // the first point is the neck corner already
  return outline;
}

// Surface height of the dress fabric (folds) at a point, in pixels; the folds
// start below the waist and deepen toward the hem.
float fold_height(float x, float y) {
  if (y < 430) return 0.0f;
  const float hw = half_width_at(std::min(y, 800.0f));
  const float u = (x - kCentre) / hw;  // −1 … 1 across the skirt
  const float depth = std::min(1.0f, (y - 430) / 300.0f);
  return depth * (7.0f * std::sin(5.5f * kPi * u + 0.6f) + 4.0f * std::sin(9.0f * kPi * u + 2.0f));
}

}  // namespace

SampleScene make_sample_scene(const std::string& fabric_spec) {
  SampleScene scene;
  cv::Mat img(kHeight, kWidth, CV_8UC3);
  // Studio backdrop: a soft vertical gradient with a floor shadow.
  for (int y = 0; y < kHeight; ++y) {
    const float g = 205.0f - 40.0f * static_cast<float>(y) / kHeight;
    img.row(y).setTo(cv::Scalar(g + 4, g + 2, g));
  }
  cv::ellipse(img, cv::Point(384, 985), cv::Size(150, 18), 0, 0, 360, cv::Scalar(130, 128, 125),
              cv::FILLED, cv::LINE_AA);
  const cv::Scalar skin(150, 172, 214), hair(40, 45, 60);
  // Legs, arms, neck and head under the dress.
  auto limb = [&](cv::Point a, cv::Point b, int thickness) {
    cv::line(img, a, b, skin, thickness, cv::LINE_AA);
  };
  limb({350, 800}, {352, 965}, 34);
  limb({418, 800}, {416, 965}, 34);
  limb({309, 262}, {262, 430}, 30);
  limb({262, 430}, {245, 560}, 26);
  limb({459, 262}, {506, 430}, 30);
  limb({506, 430}, {523, 560}, 26);
  limb({384, 200}, {384, 260}, 44);
  cv::ellipse(img, cv::Point(384, 150), cv::Size(52, 66), 0, 0, 360, skin, cv::FILLED, cv::LINE_AA);
  cv::ellipse(img, cv::Point(384, 126), cv::Size(58, 52), 0, 180, 360, hair, cv::FILLED,
              cv::LINE_AA);

  // The dress: white fabric lit from the upper left, rounded across the body
  // and folded on the skirt. The shading truth is kept for tests.
  const Polygon outline = dress_outline();
  scene.shading_truth = cv::Mat(kHeight, kWidth, CV_32F, cv::Scalar(0));
  const cv::Vec3f light = cv::normalize(cv::Vec3f(-0.45f, -0.55f, 0.70f));
  for (int y = 240; y < 830; ++y) {
    for (int x = 180; x < 590; ++x) {
      const cv::Point2f p(x + 0.5f, y + 0.5f);
      if (!point_in_polygon(outline, p)) continue;
      const float hw = half_width_at(std::min(p.y, 800.0f));
      const float u = std::clamp((p.x - kCentre) / hw, -0.98f, 0.98f);
      // Normal of a cylinder around the body, tilted by the folds' slope.
      const float eps = 0.5f;
      const float slope_x = (fold_height(p.x + eps, p.y) - fold_height(p.x - eps, p.y)) / (2 * eps);
      const float flare = p.y > 430 ? 0.25f : 0.0f;  // the skirt leans outward
      cv::Vec3f n(u - 0.9f * slope_x, -flare, std::sqrt(std::max(0.05f, 1.0f - u * u)));
      n = cv::normalize(n);
      const float diffuse = std::max(0.0f, n.dot(light));
      const float ambient = 0.30f;
      const float shade = std::min(1.0f, ambient + 0.78f * diffuse);
      scene.shading_truth.at<float>(y, x) = shade;
      const float base = 246.0f;
      img.at<cv::Vec3b>(y, x) = {cv::saturate_cast<uchar>(base * shade),
                                 cv::saturate_cast<uchar>(base * shade * 0.995f),
                                 cv::saturate_cast<uchar>(base * shade * 0.985f)};
    }
  }
  scene.photo = img;

  // The document: one region, the dress, with a 9 × 7 mesh whose destination
  // follows the silhouette so the fabric flares with the skirt.
  MappingDocument& doc = scene.document;
  doc.photo_href = "sample-photo.png";
  doc.fabrics.push_back({"fabric", "", fabric_spec, {}, {}});
  RegionSpec region;
  region.name = "dress";
  region.fabric_id = "fabric";
  region.shape.outline = outline;
  region.feather_px = 0.8f;
  region.placement.px_per_cm = 9.0;
  region.shading = {ShadingMode::kRatio, 1.0f, 0.35f, 0.9f};
  region.method = WarpMethod::kTwoPass;
  region.interpolation = Interpolation::kMonotoneCubic;
  const int rows = 9, cols = 7;
  const float top = 244, bottom = 822;
  region.source_mesh =
      make_control_mesh(cv::Rect2f(kCentre - 120, top, 240, bottom - top), rows, cols);
  region.dest_mesh = region.source_mesh;
  for (int r = 0; r < rows; ++r) {
    const float y = top + (bottom - top) * static_cast<float>(r) / (rows - 1);
    const float hw = half_width_at(std::min(y, 800.0f)) + 8.0f;
    for (int c = 0; c < cols; ++c) {
      const float t = static_cast<float>(c) / (cols - 1);
      const float x = kCentre - hw + 2 * hw * t;
      // Rows sag with the hem toward the bottom.
      const float sag = r == rows - 1 ? hem_y(x) + 8.0f - y : 0.0f;
      region.dest_mesh.at(r, c) = {x, y + sag};
    }
  }
  doc.regions.push_back(region);
  return scene;
}

}  // namespace toile
