#include "studio/fabric_window.hpp"

#include <algorithm>
#include <cmath>

#include <QPainter>
#include <opencv2/imgproc.hpp>

#include "studio/image_convert.hpp"
#include "studio/studio_document.hpp"
#include "studio/theme.hpp"
#include "toile/mapping/fabric_placement.hpp"

namespace toile::studio {

cv::Mat source_plane_image(const RegionSpec& region, const FabricImage* fabric,
                           double px_per_photo_px) {
  const cv::Rect2f b = mesh_bounds(region.source_mesh);
  const cv::Size size(std::max(1, static_cast<int>(std::lround(b.width * px_per_photo_px))),
                      std::max(1, static_cast<int>(std::lround(b.height * px_per_photo_px))));
  if (region.color || !fabric || fabric->bgr.empty()) {
    const cv::Vec3b c = region.color.value_or(cv::Vec3b(128, 128, 128));
    return cv::Mat(size, CV_8UC3, cv::Scalar(c[0], c[1], c[2]));
  }
  // Where the window shows less than a pixel per texel, the fabric is
  // averaged down first, so that a plaid reads as a plaid and not as aliased
  // stripes.
  const double texels_per_px =
      fabric->texels_per_cm_x / (region.placement.px_per_cm * px_per_photo_px);
  cv::Mat src = fabric->bgr;
  double tx = fabric->texels_per_cm_x, ty = fabric->texels_per_cm_y;
  if (texels_per_px > 1.0) {
    const cv::Size small(std::max(1, static_cast<int>(std::lround(src.cols / texels_per_px))),
                         std::max(1, static_cast<int>(std::lround(src.rows / texels_per_px))));
    tx *= static_cast<double>(small.width) / src.cols;
    ty *= static_cast<double>(small.height) / src.rows;
    cv::resize(fabric->bgr, src, small, 0, 0, cv::INTER_AREA);
  }
  const cv::Matx23d m = placement_transform(region.placement, cv::Point2d(b.x, b.y), tx, ty);
  cv::Mat out(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y) {
    auto* row = out.ptr<cv::Vec3b>(y);
    const double py = b.y + (y + 0.5) / px_per_photo_px;
    for (int x = 0; x < size.width; ++x) {
      const double px = b.x + (x + 0.5) / px_per_photo_px;
      const double u = m(0, 0) * px + m(0, 1) * py + m(0, 2);
      const double v = m(1, 0) * px + m(1, 1) * py + m(1, 2);
      const auto wrap = [](double t, int n) {
        const int i = static_cast<int>(std::floor(t)) % n;
        return i < 0 ? i + n : i;
      };
      row[x] = src.at<cv::Vec3b>(wrap(v, src.rows), wrap(u, src.cols));
    }
  }
  return out;
}

FabricWindow::FabricWindow(StudioDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setMinimumSize(180, 180);
  connect(doc_, &StudioDocument::changed, this, &FabricWindow::rebuild);
  connect(doc_, &StudioDocument::selection_changed, this, &FabricWindow::rebuild);
}

void FabricWindow::resizeEvent(QResizeEvent*) {
  rebuild();
}

void FabricWindow::rebuild() {
  const RegionSpec* r = doc_->selected_region();
  image_ = QImage();
  caption_ = tr("No region selected");
  if (r) {
    const cv::Rect2f b = mesh_bounds(r->source_mesh);
    scale_ = std::min((width() - 16) / std::max(1.0f, b.width),
                      (height() - 36) / std::max(1.0f, b.height));
    scale_ = std::max(scale_, 0.01);
    const auto it = doc_->fabrics().find(r->fabric_id);
    const FabricImage* fabric = it == doc_->fabrics().end() ? nullptr : &it->second;
    image_ = to_qimage(source_plane_image(*r, fabric, scale_));
    if (r->color) {
      const cv::Vec3b c = *r->color;
      caption_ = tr("Solid colour %1").arg(QColor(c[2], c[1], c[0]).name());
    } else {
      caption_ = tr("%1 · %2 px/cm · %3°")
                     .arg(QString::fromStdString(r->fabric_id))
                     .arg(r->placement.px_per_cm, 0, 'f', 1)
                     .arg(r->placement.rotation_deg, 0, 'f', 0);
    }
  }
  update();
}

void FabricWindow::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), theme::kCanvas);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QColor(170, 170, 176));
  p.drawText(QRect(8, height() - 24, width() - 16, 20), Qt::AlignLeft | Qt::AlignVCenter, caption_);
  const RegionSpec* r = doc_->selected_region();
  if (image_.isNull() || !r) return;
  const QPointF origin((width() - image_.width()) / 2.0, (height() - 28 - image_.height()) / 2.0);
  p.drawImage(origin, image_);
  const cv::Rect2f b = mesh_bounds(r->source_mesh);
  const ControlMesh& m = r->source_mesh;
  auto at = [&](int row, int col) {
    const cv::Point2f q = m.at(row, col);
    return origin + QPointF((q.x - b.x) * scale_, (q.y - b.y) * scale_);
  };
  p.setPen(QPen(QColor(0, 0, 0, 110), 2.5));
  for (int pass = 0; pass < 2; ++pass) {
    for (int row = 0; row < m.rows; ++row) {
      for (int col = 0; col + 1 < m.cols; ++col) p.drawLine(at(row, col), at(row, col + 1));
    }
    for (int col = 0; col < m.cols; ++col) {
      for (int row = 0; row + 1 < m.rows; ++row) p.drawLine(at(row, col), at(row + 1, col));
    }
    p.setPen(QPen(QColor(120, 220, 255, 220), 1.0));
  }
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(120, 220, 255));
  for (int row = 0; row < m.rows; ++row) {
    for (int col = 0; col < m.cols; ++col) p.drawEllipse(at(row, col), 2.5, 2.5);
  }
}

}  // namespace toile::studio
