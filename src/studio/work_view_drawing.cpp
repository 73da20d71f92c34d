// WorkView's painting (work_view.hpp): the photo and the mapped result as
// image pyramids under the scene, and the overlays (regions, handles, mesh,
// the outline being drawn, bands, the split line) over it at screen size.

#include <algorithm>
#include <cmath>

#include <QPainter>
#include <QPainterPath>

#include "studio/theme.hpp"
#include "studio/work_view.hpp"

namespace toile::studio {

void WorkView::draw_image(QPainter* painter, const std::vector<QImage>& levels, double scale,
                          const QRectF& clip) const {
  if (levels.empty()) return;
  // The coarsest level that still has a pixel per screen pixel.
  const double need = zoom() * devicePixelRatioF() / scale;
  std::size_t level = 0;
  while (level + 1 < levels.size() && need <= std::pow(0.5, static_cast<double>(level + 1))) {
    ++level;
  }
  const QImage& img = levels[level];
  const QRectF photo_rect = sceneRect();
  const QRectF target = photo_rect.intersected(clip);
  if (target.isEmpty()) return;
  const double sx = img.width() / photo_rect.width(), sy = img.height() / photo_rect.height();
  const QRectF source(target.x() * sx, target.y() * sy, target.width() * sx, target.height() * sy);
  painter->drawImage(target, img, source);
}

void WorkView::drawBackground(QPainter* painter, const QRectF& rect) {
  painter->fillRect(rect, theme::kCanvas);
  if (photo_levels_.empty()) return;
  const QRectF photo_rect = sceneRect();
  // A soft shadow under the photo, as a page lies on a desk.
  painter->save();
  painter->resetTransform();
  const QRect r = mapFromScene(photo_rect).boundingRect();
  for (int i = 1; i <= 6; ++i) {
    painter->fillRect(r.adjusted(-i, -i + 2, i, i + 2), QColor(0, 0, 0, 14));
  }
  painter->restore();
  painter->setRenderHint(QPainter::SmoothPixmapTransform, zoom() < 2.0);
  const QRectF visible = rect.intersected(photo_rect);
  draw_image(painter, photo_levels_, 1.0, visible);
  if (show_original_ || holding_compare_ || result_levels_.empty()) return;
  QRectF clip = visible;
  if (split_) clip.setRight(std::min(clip.right(), split_x_));
  draw_image(painter, result_levels_, result_scale_, clip);
}

// Photo pixels to viewport pixels: the overlays are drawn with the view's
// transform reset, so that pens and handles keep their screen size.
struct WorkView::ToView {
  QTransform transform;
  QPointF operator()(cv::Point2f p) const { return transform.map(to_qpoint(p)); }
  QPolygonF operator()(const Polygon& poly) const { return transform.map(to_qpolygon(poly)); }
};

void WorkView::drawForeground(QPainter* painter, const QRectF&) {
  if (photo_levels_.empty()) return;
  painter->save();
  painter->setRenderHint(QPainter::Antialiasing);
  const ToView v{painter->transform()};
  painter->resetTransform();
  draw_measure(painter, v);
  draw_regions(painter, v);
  draw_outline_handles(painter, v);
  draw_mesh(painter, v);
  draw_draft(painter, v);
  draw_band(painter, v);
  draw_split_line(painter, v);
  painter->restore();
}

// A measure's points and the line between them.
void WorkView::draw_measure(QPainter* painter, const ToView& v) const {
  if (measure_.empty()) return;
  painter->setPen(QPen(theme::kAccent, 2.0));
  if (measure_.size() == 2) painter->drawLine(v(measure_[0]), v(measure_[1]));
  painter->setBrush(Qt::white);
  for (const cv::Point2f& m : measure_) painter->drawEllipse(v(m), 4.0, 4.0);
  painter->setBrush(Qt::NoBrush);
}

// Every region's outline (dashed), the selected one filled and named on a tag.
void WorkView::draw_regions(QPainter* painter, const ToView& v) const {
  if (!show_regions_ && tool_ != Tool::kSelect && tool_ != Tool::kRegion) return;
  const MappingDocument& d = shown_doc();
  const int sel = doc_->selected();
  for (std::size_t i = 0; i < d.regions.size(); ++i) {
    const RegionShape& s = d.regions[i].shape;
    const bool is_sel = static_cast<int>(i) == sel;
    if (!is_sel && !show_regions_) continue;
    QPainterPath path;
    path.addPolygon(v(s.outline));
    path.closeSubpath();
    for (const Polygon& h : s.holes) {
      path.addPolygon(v(h));
      path.closeSubpath();
    }
    path.setFillRule(Qt::OddEvenFill);
    if (is_sel) {
      painter->fillPath(
          path, QColor(theme::kAccent.red(), theme::kAccent.green(), theme::kAccent.blue(), 28));
      painter->setPen(QPen(QColor(0, 0, 0, 120), 3.0));
      painter->drawPath(path);
      painter->setPen(QPen(theme::kAccent, 1.5));
    } else {
      painter->setPen(QPen(QColor(255, 255, 255, 170), 1.0, Qt::DashLine));
    }
    painter->drawPath(path);
    if (is_sel) {
      // The region's name on a tag at its top.
      const QRectF b = path.boundingRect();
      const QString name = QString::fromStdString(d.regions[i].name);
      const QFontMetrics fm(font());
      const QRectF tag(b.center().x() - fm.horizontalAdvance(name) / 2.0 - 6, b.top() - 24,
                       fm.horizontalAdvance(name) + 12, 18);
      painter->setPen(Qt::NoPen);
      painter->setBrush(theme::kAccent);
      painter->drawRoundedRect(tag, 4, 4);
      painter->setPen(Qt::white);
      painter->drawText(tag, Qt::AlignCenter, name);
    }
  }
}

// The select tool's handles on the selected region's outline points.
void WorkView::draw_outline_handles(QPainter* painter, const ToView& v) const {
  const RegionSpec* region = shown_selected();
  if (!region || tool_ != Tool::kSelect) return;
  painter->setBrush(Qt::white);
  painter->setPen(QPen(theme::kAccent, 1.5));
  for (std::size_t i = 0; i < region->shape.outline.size(); ++i) {
    const QPointF p = v(region->shape.outline[i]);
    const double s = static_cast<int>(i) == vertex_ ? 4.5 : 3.5;
    painter->drawRect(QRectF(p.x() - s, p.y() - s, 2 * s, 2 * s));
  }
}

// The selected region's destination mesh, its picked points, a refused move and the falloff.
void WorkView::draw_mesh(QPainter* painter, const ToView& v) const {
  const RegionSpec* region = shown_selected();
  if (!region || (!show_meshes_ && tool_ != Tool::kMesh)) return;
  const ControlMesh& m = region->dest_mesh;
  painter->setPen(QPen(QColor(120, 220, 255, 200), 1.0));
  for (int r = 0; r < m.rows; ++r) {
    QPolygonF line;
    for (int c = 0; c < m.cols; ++c) line << v(m.at(r, c));
    painter->drawPolyline(line);
  }
  for (int c = 0; c < m.cols; ++c) {
    QPolygonF line;
    for (int r = 0; r < m.rows; ++r) line << v(m.at(r, c));
    painter->drawPolyline(line);
  }
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const bool picked = std::find(selected_points_.begin(), selected_points_.end(),
                                  static_cast<int>(i)) != selected_points_.end();
    painter->setPen(QPen(QColor(10, 30, 40), 1.0));
    painter->setBrush(picked ? theme::kHighlight : QColor(120, 220, 255));
    painter->drawEllipse(v(m.points[i]), picked ? 5.0 : 3.5, picked ? 5.0 : 3.5);
  }
  if (refused_ && drag_ == Drag::kMeshPoints) {
    painter->setBrush(Qt::NoBrush);
    painter->setPen(QPen(theme::kError, 2.5));
    painter->drawEllipse(v(refused_at_), 11.0, 11.0);
  }
  if (falloff_px_ > 0 && drag_ == Drag::kMeshPoints) {
    painter->setPen(QPen(QColor(255, 200, 80, 150), 1.0, Qt::DotLine));
    painter->setBrush(Qt::NoBrush);
    const double rad = falloff_px_ * zoom();
    for (const int i : selected_points_) {
      painter->drawEllipse(v(m.points[static_cast<std::size_t>(i)]), rad, rad);
    }
  }
}

// The outline being drawn with the region tool, to the cursor.
void WorkView::draw_draft(QPainter* painter, const ToView& v) const {
  if (draft_.empty()) return;
  QPolygonF line = v(draft_);
  const bool closable = draft_.size() >= 3 && cv::norm(cursor_ - draft_.front()) <= grab_radius();
  if (cursor_.x >= 0) line << (closable ? v(draft_.front()) : v(cursor_));
  painter->setPen(QPen(QColor(0, 0, 0, 140), 3.0));
  painter->drawPolyline(line);
  painter->setPen(QPen(theme::kHighlight, 1.5));
  painter->drawPolyline(line);
  painter->setBrush(Qt::white);
  for (const cv::Point2f& p : draft_) painter->drawEllipse(v(p), 3.0, 3.0);
  painter->setBrush(closable ? theme::kOk : Qt::white);
  painter->drawEllipse(v(draft_.front()), 5.5, 5.5);
}

// The rubber band of a box selection or of the snap tool.
void WorkView::draw_band(QPainter* painter, const ToView& v) const {
  if (drag_ != Drag::kRubberBand && drag_ != Drag::kSnapRect) return;
  const QRectF r = v.transform.mapRect(band_);
  painter->setBrush(QColor(255, 255, 255, 24));
  painter->setPen(QPen(Qt::white, 1.0, Qt::DashLine));
  painter->drawRect(r);
}

// The before/after split line with its handle and labels.
void WorkView::draw_split_line(QPainter* painter, const ToView& v) const {
  if (!split_ || result_levels_.empty()) return;
  const QPointF top = v.transform.map(QPointF(split_x_, 0));
  const QPointF bottom = v.transform.map(QPointF(split_x_, sceneRect().height()));
  painter->setPen(QPen(Qt::white, 2.0));
  painter->drawLine(top, bottom);
  const QPointF mid = (top + bottom) / 2;
  painter->setBrush(Qt::white);
  painter->setPen(Qt::NoPen);
  painter->drawEllipse(mid, 9.0, 9.0);
  painter->setPen(QPen(QColor(40, 40, 40), 1.5));
  painter->drawLine(mid + QPointF(-4, 0), mid + QPointF(-1.5, -3));
  painter->drawLine(mid + QPointF(-4, 0), mid + QPointF(-1.5, 3));
  painter->drawLine(mid + QPointF(4, 0), mid + QPointF(1.5, -3));
  painter->drawLine(mid + QPointF(4, 0), mid + QPointF(1.5, 3));
  const QRectF vp(QPointF(0, 0), QSizeF(viewport()->size()));
  const double label_y = std::max(top.y(), vp.top()) + 10;
  for (const auto& [text, left] :
       {std::pair{tr("Mapped"), true}, std::pair{tr("Original"), false}}) {
    const QFontMetrics fm(font());
    const double w = fm.horizontalAdvance(text) + 14;
    const QRectF tag(left ? top.x() - w - 8 : top.x() + 8, label_y, w, 20);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(0, 0, 0, 150));
    painter->drawRoundedRect(tag, 4, 4);
    painter->setPen(Qt::white);
    painter->drawText(tag, Qt::AlignCenter, text);
  }
}

}  // namespace toile::studio
