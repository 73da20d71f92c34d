#include "studio/work_view.hpp"

#include <algorithm>
#include <cmath>

#include <QGestureEvent>
#include <QKeyEvent>
#include <QNativeGestureEvent>
#include <QPainter>
#include <QPinchGesture>
#include <QScrollBar>
#include <QWheelEvent>

#include "studio/document_edits.hpp"
#include "studio/image_convert.hpp"
#include "studio/mesh_edit.hpp"
#include "studio/theme.hpp"

namespace toile::studio {
namespace {

constexpr double kMinZoom = 0.02, kMaxZoom = 32.0;

float distance_to_segment(cv::Point2f p, cv::Point2f a, cv::Point2f b) {
  const cv::Point2f ab = b - a;
  const float len2 = ab.dot(ab);
  const float t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
  return static_cast<float>(cv::norm(p - (a + t * ab)));
}

}  // namespace

WorkView::WorkView(StudioDocument* doc, QWidget* parent) : QGraphicsView(parent), doc_(doc) {
  setScene(new QGraphicsScene(this));
  setBackgroundBrush(theme::kCanvas);
  setFrameShape(QFrame::NoFrame);
  setRenderHints(QPainter::Antialiasing | QPainter::SmoothPixmapTransform);
  setViewportUpdateMode(FullViewportUpdate);
  setTransformationAnchor(AnchorUnderMouse);
  setResizeAnchor(AnchorViewCenter);
  setMouseTracking(true);
  viewport()->setMouseTracking(true);
  viewport()->grabGesture(Qt::PinchGesture);
  setFocusPolicy(Qt::StrongFocus);
  connect(doc_, &StudioDocument::reloaded, this, &WorkView::on_reloaded);
  connect(doc_, &StudioDocument::changed, this, [this] { viewport()->update(); });
  connect(doc_, &StudioDocument::selection_changed, this, [this] {
    selected_points_.clear();
    viewport()->update();
  });
  update_cursor();
}

void WorkView::on_reloaded() {
  const cv::Mat& photo = doc_->photo();
  photo_levels_ = photo.empty() ? std::vector<QImage>{} : image_pyramid(photo);
  result_levels_.clear();
  shown_generation_ = 0;
  result_full_ = false;
  draft_.clear();
  live_.reset();
  drag_ = Drag::kNone;
  selected_points_.clear();
  scene()->setSceneRect(0, 0, photo.cols, photo.rows);
  split_x_ = photo.cols / 2.0;
  fitted_ = false;
  fit();
}

void WorkView::set_tool(Tool tool) {
  if (tool_ == Tool::kRegion && tool != Tool::kRegion) draft_.clear();
  tool_ = tool;
  setDragMode(tool == Tool::kPan ? ScrollHandDrag : NoDrag);
  update_cursor();
  viewport()->update();
}

void WorkView::update_cursor() {
  switch (tool_) {
    case Tool::kPan:
      viewport()->setCursor(Qt::OpenHandCursor);
      break;
    case Tool::kRegion:
    case Tool::kSnap:
      viewport()->setCursor(Qt::CrossCursor);
      break;
    default:
      viewport()->setCursor(Qt::ArrowCursor);
  }
  if (space_held_) viewport()->setCursor(Qt::OpenHandCursor);
}

void WorkView::show_result(const RenderResult& result) {
  if (result.generation < shown_generation_ || !result.error.isEmpty()) return;
  // A preview never replaces a full render of the same or a later state.
  if (!result.full && result_full_ && result.generation <= shown_generation_) return;
  shown_generation_ = result.generation;
  result_levels_ = result.levels;
  result_scale_ = result.scale;
  result_full_ = result.full;
  viewport()->update();
}

void WorkView::fit() {
  if (sceneRect().isEmpty()) return;
  fitInView(sceneRect().adjusted(-24, -24, 24, 24), Qt::KeepAspectRatio);
  fitted_ = true;
  emit zoom_changed(zoom());
}

void WorkView::actual_size() {
  const double z = zoom();
  if (z > 0) zoom_by(1.0 / z);
  fitted_ = false;
}

void WorkView::zoom_by(double factor) {
  const double z = zoom();
  factor = std::clamp(z * factor, kMinZoom, kMaxZoom) / z;
  scale(factor, factor);
  fitted_ = false;
  emit zoom_changed(zoom());
}

double WorkView::zoom() const {
  return transform().m11();
}

void WorkView::set_show_regions(bool on) {
  show_regions_ = on;
  viewport()->update();
}
void WorkView::set_show_meshes(bool on) {
  show_meshes_ = on;
  viewport()->update();
}
void WorkView::set_show_original(bool on) {
  show_original_ = on;
  viewport()->update();
}
void WorkView::set_split(bool on) {
  split_ = on;
  viewport()->update();
}

const RegionSpec* WorkView::shown_selected() const {
  const int i = doc_->selected();
  const MappingDocument& d = shown_doc();
  return i >= 0 && i < static_cast<int>(d.regions.size()) ? &d.regions[static_cast<std::size_t>(i)]
                                                          : nullptr;
}

float WorkView::grab_radius() const {
  return static_cast<float>(7.0 / std::max(zoom(), 1e-6));
}

cv::Point2f WorkView::to_photo(const QPoint& view_pos) const {
  const QPointF p = mapToScene(view_pos);
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

void WorkView::begin_live() {
  live_ = doc_->doc();
}

void WorkView::commit_live(const QString& text) {
  if (!live_) return;
  const MappingDocument after = std::move(*live_);
  live_.reset();
  doc_->edit(after, text);
  viewport()->update();
}

// ---- input --------------------------------------------------------------

void WorkView::start_measure() {
  measuring_ = true;
  measure_.clear();
  emit message(tr("Click the two ends of a length you know on the photo (Esc cancels)"));
  viewport()->update();
}

void WorkView::mousePressEvent(QMouseEvent* event) {
  const cv::Point2f p = to_photo(event->position().toPoint());
  press_ = p;
  if (measuring_ && event->button() == Qt::LeftButton) {
    measure_.push_back(p);
    viewport()->update();
    if (measure_.size() == 2) {
      measuring_ = false;
      emit measured(to_qpoint(measure_[0]), to_qpoint(measure_[1]));
    }
    return;
  }
  if (event->button() == Qt::MiddleButton || (space_held_ && event->button() == Qt::LeftButton)) {
    drag_ = Drag::kPan;
    pan_origin_ = event->position().toPoint();
    viewport()->setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (tool_ == Tool::kPan) {
    QGraphicsView::mousePressEvent(event);
    return;
  }
  if (event->button() != Qt::LeftButton && event->button() != Qt::RightButton) return;
  if (split_ && std::abs(p.x - split_x_) <= grab_radius() && event->button() == Qt::LeftButton) {
    drag_ = Drag::kSplit;
    return;
  }
  const RegionSpec* region = doc_->selected_region();
  switch (tool_) {
    case Tool::kRegion: {
      if (event->button() == Qt::RightButton) {
        close_draft();
        return;
      }
      if (draft_.size() >= 3 && cv::norm(p - draft_.front()) <= grab_radius()) {
        close_draft();
      } else {
        draft_.push_back(p);
        emit message(
            tr("%n point(s): click on the first point or press Enter to close, "
               "Backspace removes the last, Esc cancels",
               nullptr, static_cast<int>(draft_.size())));
      }
      break;
    }
    case Tool::kSelect: {
      vertex_ = -1;
      if (region) {
        const Polygon& o = region->shape.outline;
        for (std::size_t i = 0; i < o.size(); ++i) {
          if (cv::norm(o[i] - p) <= grab_radius()) vertex_ = static_cast<int>(i);
        }
      }
      if (vertex_ >= 0 && event->button() == Qt::RightButton) {
        delete_at_cursor();
      } else if (vertex_ >= 0) {
        drag_ = Drag::kVertex;
        begin_live();
      } else {
        doc_->select(region_at(doc_->doc(), p));
      }
      break;
    }
    case Tool::kMesh: {
      if (!region) {
        emit message(tr("Select a region first (V, then click it)"));
        return;
      }
      const int hit = nearest_point(region->dest_mesh, p, grab_radius());
      const bool shift = event->modifiers() & Qt::ShiftModifier;
      if (hit >= 0) {
        auto it = std::find(selected_points_.begin(), selected_points_.end(), hit);
        if (shift && it != selected_points_.end()) {
          selected_points_.erase(it);
          break;
        }
        if (shift) {
          selected_points_.push_back(hit);
        } else if (it == selected_points_.end()) {
          selected_points_ = {hit};
        }
        drag_ = Drag::kMeshPoints;
        drag_start_mesh_ = region->dest_mesh;
        refused_ = false;
        begin_live();
      } else {
        if (!shift) selected_points_.clear();
        drag_ = Drag::kRubberBand;
        band_ = QRectF(to_qpoint(p), to_qpoint(p));
      }
      break;
    }
    case Tool::kSnap:
      drag_ = Drag::kSnapRect;
      band_ = QRectF(to_qpoint(p), to_qpoint(p));
      break;
    case Tool::kPan:
      break;
  }
  viewport()->update();
}

void WorkView::mouseMoveEvent(QMouseEvent* event) {
  const cv::Point2f p = to_photo(event->position().toPoint());
  cursor_ = p;
  emit cursor_moved(to_qpoint(p));
  switch (drag_) {
    case Drag::kPan: {
      const QPoint d = event->position().toPoint() - pan_origin_;
      pan_origin_ = event->position().toPoint();
      horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
      verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
      return;
    }
    case Drag::kVertex: {
      RegionSpec& r = live_->regions[static_cast<std::size_t>(doc_->selected())];
      Polygon outline = r.shape.outline;
      outline[static_cast<std::size_t>(vertex_)] = p;
      set_outline(r, outline);
      emit live_changed(*live_);
      break;
    }
    case Drag::kMeshPoints: {
      RegionSpec& r = live_->regions[static_cast<std::size_t>(doc_->selected())];
      const MeshDrag drag = drag_mesh_points(drag_start_mesh_, selected_points_, p - press_,
                                             falloff_px_, r.method == WarpMethod::kInverseBilinear);
      r.dest_mesh = drag.mesh;
      if (drag.refused) {
        refused_at_ = drag.mesh.points[static_cast<std::size_t>(selected_points_.front())];
        if (!refused_)
          emit message(tr("Fold-over refused: %1").arg(QString::fromStdString(drag.reason)));
      }
      refused_ = drag.refused;
      emit live_changed(*live_);
      break;
    }
    case Drag::kRubberBand:
    case Drag::kSnapRect:
      band_ = QRectF(to_qpoint(press_), to_qpoint(p)).normalized();
      break;
    case Drag::kSplit:
      split_x_ = std::clamp(static_cast<double>(p.x), 0.0, sceneRect().width());
      break;
    case Drag::kNone:
      if (tool_ == Tool::kPan) QGraphicsView::mouseMoveEvent(event);
      break;
  }
  viewport()->update();
}

void WorkView::mouseReleaseEvent(QMouseEvent* event) {
  const Drag drag = std::exchange(drag_, Drag::kNone);
  switch (drag) {
    case Drag::kPan:
      update_cursor();
      break;
    case Drag::kVertex:
      commit_live(tr("Move outline point"));
      break;
    case Drag::kMeshPoints:
      commit_live(selected_points_.size() > 1
                      ? tr("Move %1 mesh points").arg(selected_points_.size())
                      : tr("Move mesh point"));
      break;
    case Drag::kRubberBand:
      if (const RegionSpec* r = doc_->selected_region()) {
        const cv::Rect2f rect(static_cast<float>(band_.x()), static_cast<float>(band_.y()),
                              static_cast<float>(band_.width()),
                              static_cast<float>(band_.height()));
        for (const int i : points_in_rect(r->dest_mesh, rect)) {
          if (std::find(selected_points_.begin(), selected_points_.end(), i) ==
              selected_points_.end())
            selected_points_.push_back(i);
        }
      }
      break;
    case Drag::kSnapRect:
      if (band_.width() * zoom() > 6 && band_.height() * zoom() > 6) emit snap_requested(band_);
      break;
    case Drag::kSplit:
    case Drag::kNone:
      if (tool_ == Tool::kPan) QGraphicsView::mouseReleaseEvent(event);
      break;
  }
  viewport()->update();
}

void WorkView::mouseDoubleClickEvent(QMouseEvent* event) {
  const RegionSpec* region = doc_->selected_region();
  if (tool_ != Tool::kSelect || !region) {
    mousePressEvent(event);
    return;
  }
  // Inserts a vertex on the outline edge under the cursor.
  const cv::Point2f p = to_photo(event->position().toPoint());
  const Polygon& o = region->shape.outline;
  for (std::size_t i = 0; i < o.size(); ++i) {
    if (distance_to_segment(p, o[i], o[(i + 1) % o.size()]) <= grab_radius()) {
      Polygon outline = o;
      outline.insert(outline.begin() + static_cast<std::ptrdiff_t>(i) + 1, p);
      doc_->edit_selected(tr("Insert outline point"),
                          [&](RegionSpec& r) { set_outline(r, outline); });
      vertex_ = static_cast<int>(i) + 1;
      return;
    }
  }
}

void WorkView::close_draft() {
  if (draft_.size() < 3) {
    emit message(tr("A region needs at least 3 points"));
    return;
  }
  MappingDocument after = doc_->doc();
  const std::string fabric = after.fabrics.empty() ? std::string() : after.fabrics.back().id;
  after.regions.push_back(make_region(draft_, unused_region_name(after), doc_->photo().size(),
                                      fabric, cv::Vec3b(200, 200, 200)));
  draft_.clear();
  doc_->edit(after, tr("Add region"), MergeKey::kNone, static_cast<int>(after.regions.size()) - 1);
  emit message(tr("Region added: pick a fabric or a colour, bend its mesh with the mesh tool (M)"));
}

void WorkView::nudge(cv::Point2f delta) {
  const RegionSpec* r = doc_->selected_region();
  if (!r || selected_points_.empty()) return;
  const MeshDrag drag = drag_mesh_points(r->dest_mesh, selected_points_, delta, falloff_px_,
                                         r->method == WarpMethod::kInverseBilinear);
  if (drag.refused)
    emit message(tr("Fold-over refused: %1").arg(QString::fromStdString(drag.reason)));
  doc_->edit_selected(tr("Nudge mesh points"), [&](RegionSpec& reg) { reg.dest_mesh = drag.mesh; });
}

void WorkView::delete_at_cursor() {
  const RegionSpec* r = doc_->selected_region();
  if (!r) return;
  if (vertex_ >= 0 && vertex_ < static_cast<int>(r->shape.outline.size())) {
    if (r->shape.outline.size() <= 3) {
      emit message(tr("An outline keeps at least 3 points"));
      return;
    }
    Polygon outline = r->shape.outline;
    outline.erase(outline.begin() + vertex_);
    doc_->edit_selected(tr("Delete outline point"),
                        [&](RegionSpec& reg) { set_outline(reg, outline); });
    vertex_ = -1;
    return;
  }
  MappingDocument after = doc_->doc();
  after.regions.erase(after.regions.begin() + doc_->selected());
  doc_->edit(after, tr("Delete region"), MergeKey::kNone, -1);
}

void WorkView::keyPressEvent(QKeyEvent* event) {
  const float step = event->modifiers() & Qt::ShiftModifier ? 10.0f : 1.0f;
  switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
      if (!draft_.empty()) close_draft();
      break;
    case Qt::Key_Escape:
      draft_.clear();
      selected_points_.clear();
      measuring_ = false;
      measure_.clear();
      break;
    case Qt::Key_Backspace:
      if (!draft_.empty()) {
        draft_.pop_back();
      } else if (tool_ == Tool::kSelect) {
        delete_at_cursor();
      }
      break;
    case Qt::Key_Delete:
      if (tool_ == Tool::kSelect) delete_at_cursor();
      break;
    case Qt::Key_Backslash:
      if (!event->isAutoRepeat()) holding_compare_ = true;
      break;
    case Qt::Key_Space:
      if (!event->isAutoRepeat()) {
        space_held_ = true;
        update_cursor();
      }
      break;
    case Qt::Key_Left:
      nudge({-step, 0});
      break;
    case Qt::Key_Right:
      nudge({step, 0});
      break;
    case Qt::Key_Up:
      nudge({0, -step});
      break;
    case Qt::Key_Down:
      nudge({0, step});
      break;
    default:
      QGraphicsView::keyPressEvent(event);
      return;
  }
  viewport()->update();
}

void WorkView::keyReleaseEvent(QKeyEvent* event) {
  if (event->isAutoRepeat()) return;
  if (event->key() == Qt::Key_Backslash) holding_compare_ = false;
  if (event->key() == Qt::Key_Space) {
    space_held_ = false;
    update_cursor();
  }
  viewport()->update();
}

void WorkView::wheelEvent(QWheelEvent* event) {
  if (event->modifiers() & Qt::ShiftModifier) {
    QGraphicsView::wheelEvent(event);  // scrolls
    return;
  }
  zoom_by(std::pow(1.0015, event->angleDelta().y()));
}

bool WorkView::viewportEvent(QEvent* event) {
  if (event->type() == QEvent::NativeGesture) {
    const auto* g = static_cast<QNativeGestureEvent*>(event);
    if (g->gestureType() == Qt::ZoomNativeGesture) {
      zoom_by(1.0 + g->value());
      return true;
    }
  }
  if (event->type() == QEvent::Gesture) {
    auto* g = static_cast<QGestureEvent*>(event);
    if (auto* pinch = static_cast<QPinchGesture*>(g->gesture(Qt::PinchGesture))) {
      if (pinch->changeFlags() & QPinchGesture::ScaleFactorChanged) zoom_by(pinch->scaleFactor());
      return true;
    }
  }
  return QGraphicsView::viewportEvent(event);
}

void WorkView::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (fitted_) fit();
}

}  // namespace toile::studio
