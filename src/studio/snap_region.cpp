#include "studio/snap_region.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace toile::studio {
namespace {

constexpr int kIterations = 5;

struct Work {
  cv::Mat image;  // the photo downscaled by `scale`
  double scale;
};

Work downscale(const cv::Mat& photo) {
  const double s = std::min(1.0, static_cast<double>(kSnapSide) / std::max(photo.cols, photo.rows));
  Work w{photo, s};
  if (s < 1.0) cv::resize(photo, w.image, cv::Size(), s, s, cv::INTER_AREA);
  return w;
}

// The largest foreground component of a GrabCut mask as a polygon in photo
// pixels.
Polygon trace(const cv::Mat& mask, double scale, float tolerance_px) {
  cv::Mat fg = (mask == cv::GC_FGD) | (mask == cv::GC_PR_FGD);
  // Closing and opening remove the speckles GrabCut leaves at the edges.
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5));
  cv::morphologyEx(fg, fg, cv::MORPH_CLOSE, kernel);
  cv::morphologyEx(fg, fg, cv::MORPH_OPEN, kernel);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(fg, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return {};
  const auto largest = std::max_element(
      contours.begin(), contours.end(),
      [](const auto& a, const auto& b) { return cv::contourArea(a) < cv::contourArea(b); });
  std::vector<cv::Point> simple;
  cv::approxPolyDP(*largest, simple, std::max(0.5, tolerance_px * scale), true);
  if (simple.size() < 3) return {};
  Polygon out;
  // Contour points are pixel indices; the outline passes through pixel centres.
  for (const cv::Point& p : simple) {
    out.emplace_back(static_cast<float>((p.x + 0.5) / scale),
                     static_cast<float>((p.y + 0.5) / scale));
  }
  return out;
}

Polygon run(const Work& w, cv::Mat& mask, cv::Rect rect, int mode, float tolerance_px) {
  cv::Mat bgd, fgd;
  cv::grabCut(w.image, mask, rect, bgd, fgd, kIterations, mode);
  return trace(mask, w.scale, tolerance_px);
}

}  // namespace

Polygon snap_rect_to_garment(const cv::Mat& photo, const cv::Rect2f& rect, float tolerance_px) {
  const Work w = downscale(photo);
  const cv::Rect r = cv::Rect(cv::Point(static_cast<int>(std::floor(rect.x * w.scale)),
                                        static_cast<int>(std::floor(rect.y * w.scale))),
                              cv::Point(static_cast<int>(std::ceil(rect.br().x * w.scale)),
                                        static_cast<int>(std::ceil(rect.br().y * w.scale)))) &
                     cv::Rect(0, 0, w.image.cols, w.image.rows);
  if (r.width < 4 || r.height < 4) return {};
  cv::Mat mask(w.image.size(), CV_8UC1, cv::Scalar(cv::GC_BGD));
  return run(w, mask, r, cv::GC_INIT_WITH_RECT, tolerance_px);
}

Polygon snap_outline_to_garment(const cv::Mat& photo, const Polygon& rough, float tolerance_px) {
  if (rough.size() < 3) return {};
  const Work w = downscale(photo);
  std::vector<cv::Point> poly;
  for (const cv::Point2f& p : rough) {
    poly.emplace_back(static_cast<int>(std::lround(p.x * w.scale)),
                      static_cast<int>(std::lround(p.y * w.scale)));
  }
  cv::Mat inside(w.image.size(), CV_8UC1, cv::Scalar(0));
  cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255));
  const cv::Rect bounds = cv::boundingRect(poly);
  const int band = std::max(3, static_cast<int>(0.06 * std::max(bounds.width, bounds.height)));
  const cv::Mat kernel =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * band + 1, 2 * band + 1));
  cv::Mat grown, shrunk;
  cv::dilate(inside, grown, kernel);
  cv::erode(inside, shrunk, kernel);
  cv::Mat mask(w.image.size(), CV_8UC1, cv::Scalar(cv::GC_BGD));
  mask.setTo(cv::GC_PR_BGD, grown);
  mask.setTo(cv::GC_PR_FGD, inside);
  // The middle of a rough outline is garment for certain: it anchors the
  // colour model when the outline is loose.
  mask.setTo(cv::GC_FGD, shrunk);
  if (cv::countNonZero(inside) == 0) return {};
  return run(w, mask, cv::Rect(), cv::GC_INIT_WITH_MASK, tolerance_px);
}

}  // namespace toile::studio
