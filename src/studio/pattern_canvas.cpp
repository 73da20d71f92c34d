#include "studio/pattern_canvas.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include "studio/pattern_edits.hpp"
#include "studio/theme.hpp"
#include "toile/error.hpp"

namespace toile::studio {
namespace {

constexpr double kPickPx = 9.0;  // how near a click must be to a vertex

const QColor kFrontFill(46, 134, 222, 70), kBackFill(222, 150, 46, 70);
const QColor kFrontLine(110, 175, 240), kBackLine(240, 180, 90);

QColor seam_colour(int i) {
  static const QColor colours[] = {{120, 220, 140}, {230, 120, 220}, {120, 210, 230},
                                   {240, 220, 100}, {180, 150, 250}, {250, 150, 120}};
  return colours[i % 6];
}

// An arrowhead at `tip`, pointing from `from`.
void arrow(QPainter& p, QPointF from, QPointF tip) {
  const QPointF d = tip - from;
  const double len = std::hypot(d.x(), d.y());
  if (len < 1e-6) return;
  const QPointF u = d / len, n(-u.y(), u.x());
  QPolygonF head{tip, tip - 9 * u + 4.5 * n, tip - 9 * u - 4.5 * n};
  p.setBrush(p.pen().color());
  p.drawPolygon(head);
  p.setBrush(Qt::NoBrush);
}

}  // namespace

PatternCanvas::PatternCanvas(Garment* garment, QWidget* parent)
    : QWidget(parent), garment_(garment) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(400, 300);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void PatternCanvas::set_tool(PatternTool tool) {
  tool_ = tool;
  draft_.clear();
  sew_start_.reset();
  sew_first_.reset();
  setCursor(tool == PatternTool::kSelect ? Qt::ArrowCursor : Qt::CrossCursor);
  const char* hints[] = {"Drag a piece to move it; drag the board with the right button",
                         "Click grid points in turn; click the first again (or Enter) to close",
                         "Pick two outline points on one piece, then two on another",
                         "Click on a piece to pin it to the chosen landmark",
                         "Drag a segment of an outline to bend it into a curve"};
  emit message(tr(hints[static_cast<int>(tool)]));
  update();
}

void PatternCanvas::set_grid_cm(double spacing) {
  grid_cm_ = spacing;
  draft_.clear();
  update();
}

void PatternCanvas::select(int piece) {
  if (piece == selected_) return;
  selected_ = piece;
  emit selection_changed(piece);
  update();
}

void PatternCanvas::fit() {
  fitted_ = false;  // done at the next paint, when the board has its size
  update();
}

void PatternCanvas::fit_now() {
  Eigen::AlignedBox2d box;
  for (const Piece& p : garment_->pieces)
    for (const Vec2& v : p.outline) box.extend(v);
  if (box.isEmpty()) box = Eigen::AlignedBox2d(Vec2(0, 0), Vec2(100, 80));
  box.extend(box.min() - Vec2(10, 10));
  box.extend(box.max() + Vec2(10, 10));
  scale_ = std::min(width() / box.sizes().x(), height() / box.sizes().y());
  const Vec2 c = box.center();
  origin_ = QPointF(width() / 2.0 - c.x() * scale_, height() / 2.0 + c.y() * scale_);
  fitted_ = true;
}

QPointF PatternCanvas::to_view(const Vec2& cm) const {
  return {origin_.x() + cm.x() * scale_, origin_.y() - cm.y() * scale_};
}

Vec2 PatternCanvas::to_cm(const QPointF& v) const {
  return {(v.x() - origin_.x()) / scale_, (origin_.y() - v.y()) / scale_};
}

int PatternCanvas::piece_at(const Vec2& cm) const {
  for (int i = static_cast<int>(garment_->pieces.size()) - 1; i >= 0; --i) {
    QPolygonF poly;
    for (const Vec2& v : garment_->pieces[static_cast<std::size_t>(i)].outline)
      poly << QPointF(v.x(), v.y());
    if (poly.containsPoint(QPointF(cm.x(), cm.y()), Qt::OddEvenFill)) return i;
  }
  return -1;
}

std::optional<std::pair<int, int>> PatternCanvas::vertex_at(const QPointF& view) const {
  std::optional<std::pair<int, int>> best;
  double best_d = kPickPx;
  for (std::size_t i = 0; i < garment_->pieces.size(); ++i) {
    const auto& outline = garment_->pieces[i].outline;
    for (std::size_t k = 0; k < outline.size(); ++k) {
      const QPointF d = to_view(outline[k]) - view;
      const double dist = std::hypot(d.x(), d.y());
      if (dist < best_d) {
        best_d = dist;
        best = std::pair(static_cast<int>(i), static_cast<int>(k));
      }
    }
  }
  return best;
}

// ---- painting ----------------------------------------------------------------

void PatternCanvas::paintEvent(QPaintEvent*) {
  if (!fitted_) fit_now();
  QPainter p(this);
  p.fillRect(rect(), QColor(32, 32, 34));
  p.setRenderHint(QPainter::Antialiasing);
  draw_grid(p);
  draw_pieces(p);
  draw_seams(p);
  draw_pins_and_tools(p);
  // The scale, bottom left.
  p.setPen(QColor(160, 160, 166));
  p.drawText(QRectF(10, height() - 24, 300, 18), Qt::AlignLeft,
             tr("grid %1 cm · %2 pieces · %3 seams")
                 .arg(grid_cm_)
                 .arg(garment_->pieces.size())
                 .arg(garment_->seams.size()));
}

void PatternCanvas::draw_grid(QPainter& p) const {
  // The grid: every cell, with a stronger line every 10 cm.
  const Vec2 lo = to_cm(QPointF(0, height())), hi = to_cm(QPointF(width(), 0));
  const double step =
      grid_cm_ * scale_ < 5 ? grid_cm_ * std::ceil(5 / (grid_cm_ * scale_)) : grid_cm_;
  const QPen minor(QColor(52, 52, 56), 1.0), major(QColor(70, 70, 76), 1.0);
  for (double x = std::floor(lo.x() / step) * step; x <= hi.x(); x += step) {
    p.setPen(std::abs(std::remainder(x, 10.0)) < 1e-6 ? major : minor);
    p.drawLine(to_view({x, lo.y()}), to_view({x, hi.y()}));
  }
  for (double y = std::floor(lo.y() / step) * step; y <= hi.y(); y += step) {
    p.setPen(std::abs(std::remainder(y, 10.0)) < 1e-6 ? major : minor);
    p.drawLine(to_view({lo.x(), y}), to_view({hi.x(), y}));
  }
}

void PatternCanvas::draw_pieces(QPainter& p) const {
  // The pieces, with their names, grain arrows and size.
  for (std::size_t i = 0; i < garment_->pieces.size(); ++i) {
    const Piece& piece = garment_->pieces[i];
    QPolygonF poly;
    Eigen::AlignedBox2d box;
    for (const Vec2& v : piece.outline) {
      poly << to_view(v);
      box.extend(v);
    }
    const bool front = piece.side == PieceSide::kFront;
    const bool sel = static_cast<int>(i) == selected_;
    p.setBrush(front ? kFrontFill : kBackFill);
    p.setPen(QPen(sel ? theme::kHighlight : front ? kFrontLine : kBackLine, sel ? 2.5 : 1.6));
    p.drawPolygon(poly);
    p.setBrush(p.pen().color());
    for (const QPointF& v : poly) p.drawEllipse(v, 2.2, 2.2);
    p.setBrush(Qt::NoBrush);
    draw_marks(p, piece);
    // Grain: a double-headed arrow through the centre.
    const double g = piece.grain_deg * M_PI / 180.0;
    const Vec2 dir(-std::sin(g), std::cos(g));
    const double half = 0.3 * std::min(box.sizes().x(), box.sizes().y());
    const QPointF a = to_view(box.center() - half * dir), b = to_view(box.center() + half * dir);
    p.setPen(QPen(QColor(200, 200, 205, 170), 1.3));
    p.drawLine(a, b);
    arrow(p, a, b);
    arrow(p, b, a);
    p.setPen(QColor(230, 230, 234));
    QFont f = font();
    f.setBold(true);
    p.setFont(f);
    const QPointF label = to_view(box.center() + Vec2(0, 0.15 * box.sizes().y()));
    p.drawText(QRectF(label.x() - 100, label.y() - 20, 200, 18), Qt::AlignCenter,
               QString::fromStdString(piece.name));
    f.setBold(false);
    f.setPointSizeF(f.pointSizeF() * 0.85);
    p.setFont(f);
    p.setPen(QColor(170, 170, 176));
    p.drawText(QRectF(label.x() - 100, label.y(), 200, 16), Qt::AlignCenter,
               QString("%1 · %2 × %3 cm")
                   .arg(front ? tr("front") : tr("back"))
                   .arg(box.sizes().x(), 0, 'f', 1)
                   .arg(box.sizes().y(), 0, 'f', 1));
  }
}

void PatternCanvas::draw_marks(QPainter& p, const Piece& piece) const {
  // What a pattern maker's file carries: the cut line dashed outside the
  // sew line, internal lines, notches as ticks into the piece, drill holes.
  const QColor mark(200, 200, 205, 200);
  if (!piece.cut_outline.empty()) {
    QPolygonF cut;
    for (const Vec2& v : piece.cut_outline) cut << to_view(v);
    p.setPen(QPen(mark, 1.0, Qt::DashLine));
    p.drawPolygon(cut);
  }
  p.setPen(QPen(mark, 1.0));
  for (const auto& line : piece.internal_lines) {
    QPolygonF l;
    for (const Vec2& v : line) l << to_view(v);
    p.drawPolyline(l);
  }
  Eigen::AlignedBox2d box;
  for (const Vec2& v : piece.outline) box.extend(v);
  p.setPen(QPen(theme::kHighlight, 2.0));
  for (const Notch& n : piece.notches) {
    // Its direction when the file gives one, else towards the middle.
    const double a = n.angle_deg * M_PI / 180.0;
    Vec2 into = n.angle_deg != 0 ? Vec2(std::cos(a), std::sin(a)) : box.center() - n.at_cm;
    if (into.norm() > 0) into.normalize();
    const double depth = n.depth_cm > 0 ? n.depth_cm : 0.6;
    p.drawLine(to_view(n.at_cm), to_view(n.at_cm + depth * into));
  }
  for (const Vec2& d : piece.drill_holes) {
    const QPointF c = to_view(d);
    p.drawEllipse(c, 3.0, 3.0);
  }
}

void PatternCanvas::draw_seams(QPainter& p) const {
  // Seams: each side along its span with an arrow at its end; dashed
  // lines join the ends that meet. Red, with both lengths, when the drape
  // would refuse the seam (its sides differ more than any gather).
  for (std::size_t i = 0; i < garment_->seams.size(); ++i) {
    const Seam& s = garment_->seams[i];
    const Piece *pa = garment_->find_piece(s.a.piece), *pb = garment_->find_piece(s.b.piece);
    if (!pa || !pb) continue;
    const std::vector<Vec2> a = span_points(*pa, s.a.span), b = span_points(*pb, s.b.span);
    const SeamCheck check = check_seam(*garment_, s);
    const bool bad = check.beyond_gather();
    const QColor c = bad ? theme::kError : seam_colour(static_cast<int>(i));
    p.setPen(QPen(c, 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    for (const auto* side : {&a, &b}) {
      QPolygonF line;
      for (const Vec2& v : *side) line << to_view(v);
      p.drawPolyline(line);
      if (line.size() >= 2) arrow(p, line[line.size() - 2], line.back());
    }
    p.setPen(QPen(c, 1.0, Qt::DashLine));
    const Vec2 b_start = s.same_direction ? b.front() : b.back();
    const Vec2 b_end = s.same_direction ? b.back() : b.front();
    p.drawLine(to_view(a.front()), to_view(b_start));
    p.drawLine(to_view(a.back()), to_view(b_end));
    if (bad) {
      p.setPen(c);
      p.drawText(to_view(a[a.size() / 2]) + QPointF(6, -6), QString("⚠ %1 ≠ %2 cm")
                                                                .arg(check.length_a_cm, 0, 'f', 1)
                                                                .arg(check.length_b_cm, 0, 'f', 1));
    }
  }
}

void PatternCanvas::draw_pins_and_tools(QPainter& p) const {
  // Pins.
  for (const ConstraintPoint& c : garment_->constraints) {
    const QPointF v = to_view(c.point_cm);
    p.setPen(QPen(QColor(250, 250, 250), 1.5));
    p.setBrush(theme::kError);
    p.drawEllipse(v, 5, 5);
    p.setBrush(Qt::NoBrush);
    p.drawText(v + QPointF(8, 4), QString::fromStdString(c.landmark));
  }

  // The piece being drawn, and the seam side being picked.
  if (!draft_.empty()) {
    QPolygonF line;
    for (const Vec2& v : draft_) line << to_view(v);
    p.setPen(QPen(theme::kHighlight, 2.0));
    p.drawPolyline(line);
    p.setPen(QPen(theme::kHighlight, 1.0, Qt::DashLine));
    const Vec2 h = to_cm(hover_);
    p.drawLine(line.back(), to_view({std::round(h.x() / grid_cm_) * grid_cm_,
                                     std::round(h.y() / grid_cm_) * grid_cm_}));
    p.setBrush(theme::kHighlight);
    for (const QPointF& v : line) p.drawEllipse(v, 3.5, 3.5);
  }
  if (tool_ == PatternTool::kDraw) {
    const Vec2 h = to_cm(hover_);
    p.setPen(QPen(theme::kHighlight, 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(
        to_view({std::round(h.x() / grid_cm_) * grid_cm_, std::round(h.y() / grid_cm_) * grid_cm_}),
        5, 5);
  }
  p.setPen(QPen(theme::kHighlight, 4.0, Qt::SolidLine, Qt::RoundCap));
  if (sew_first_) {
    if (const Piece* piece = garment_->find_piece(sew_first_->piece)) {
      QPolygonF line;
      for (const Vec2& v : span_points(*piece, sew_first_->span)) line << to_view(v);
      p.drawPolyline(line);
    }
  }
  if (sew_start_) {
    const Vec2& v = garment_->pieces[static_cast<std::size_t>(sew_start_->first)]
                        .outline[static_cast<std::size_t>(sew_start_->second)];
    p.setBrush(theme::kHighlight);
    p.drawEllipse(to_view(v), 5, 5);
  }
  if (bend_) {
    const Piece& piece = garment_->pieces[static_cast<std::size_t>(bend_->first)];
    const Vec2 a = piece.outline[static_cast<std::size_t>(bend_->second)];
    const Vec2 b =
        piece.outline[static_cast<std::size_t>(bend_->second + 1) % piece.outline.size()];
    QPolygonF curve{to_view(a)};
    for (const Vec2& v :
         flatten_quadratic(a, quadratic_control(a, b, bend_through_), b, kCurveToleranceCm))
      curve << to_view(v);
    p.setPen(QPen(theme::kHighlight, 2.0));
    p.drawPolyline(curve);
  }
}

// ---- input -------------------------------------------------------------------

void PatternCanvas::mousePressEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
    pan_from_ = pos;
    return;
  }
  if (event->button() != Qt::LeftButton) return;
  const Vec2 cm = to_cm(pos);
  switch (tool_) {
    case PatternTool::kSelect: {
      select(piece_at(cm));
      if (selected_ >= 0) {
        drag_from_cm_ = cm;
        moved_cm_.setZero();
      }
      break;
    }
    case PatternTool::kDraw: {
      // A grid point, or with Shift the point clicked.
      const bool free = event->modifiers() & Qt::ShiftModifier;
      const Vec2 point = free ? cm
                              : Vec2(std::round(cm.x() / grid_cm_) * grid_cm_,
                                     std::round(cm.y() / grid_cm_) * grid_cm_);
      const double near_cm = kPickPx / scale_;
      if (draft_.size() >= 3 && (point - draft_.front()).norm() < (free ? near_cm : 1e-9)) {
        finish_draft();
      } else if (draft_.empty() || (point - draft_.back()).norm() > 1e-9) {
        if (draft_.empty()) draft_on_grid_ = true;
        draft_on_grid_ &= !free;
        draft_.push_back(point);
      }
      break;
    }
    case PatternTool::kCurve:
      bend_ = segment_at(pos);
      if (bend_) bend_through_ = cm;
      break;
    case PatternTool::kSew:
      sew_click(pos);
      break;
    case PatternTool::kPin: {
      const int i = piece_at(cm);
      if (i < 0) {
        emit message(tr("Click inside a piece to pin it"));
        break;
      }
      garment_->constraints.push_back(
          {garment_->pieces[static_cast<std::size_t>(i)].name, cm, pin_landmark_});
      emit edited(tr("Pin"));
      break;
    }
  }
  update();
}

void PatternCanvas::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  if (pan_from_) {
    origin_ += pos - *pan_from_;
    pan_from_ = pos;
  } else if (bend_) {
    bend_through_ = to_cm(pos);
  } else if (drag_from_cm_ && selected_ >= 0) {
    // Whole grid cells, so that drawn pieces stay on the grid.
    const Vec2 d = to_cm(pos) - *drag_from_cm_;
    const Vec2 snapped(std::round(d.x() / grid_cm_) * grid_cm_,
                       std::round(d.y() / grid_cm_) * grid_cm_);
    if (snapped != moved_cm_) {
      move_piece(*garment_, selected_, snapped - moved_cm_);
      moved_cm_ = snapped;
    }
  }
  hover_ = pos;
  update();
}

void PatternCanvas::mouseReleaseEvent(QMouseEvent* event) {
  pan_from_.reset();
  if (bend_) {
    const auto [piece, segment] = *bend_;
    bend_.reset();
    const Piece& p = garment_->pieces[static_cast<std::size_t>(piece)];
    const Vec2 a = p.outline[static_cast<std::size_t>(segment)];
    const Vec2 b = p.outline[static_cast<std::size_t>(segment + 1) % p.outline.size()];
    // A click without a drag, or a drag along the segment, bends nothing.
    const Vec2 through = to_cm(event->position());
    const Vec2 d = (b - a).normalized();
    const Vec2 off = through - a;
    if (std::abs(off.x() * d.y() - off.y() * d.x()) * scale_ >= 2.0) {
      const int added = bend_segment(*garment_, piece, segment, through);
      emit message(
          tr("Curved: %1 points, flattened to within %2 cm").arg(added + 2).arg(kCurveToleranceCm));
      emit edited(tr("Bend segment"));
    }
    update();
  }
  if (drag_from_cm_ && moved_cm_ != Vec2::Zero()) emit edited(tr("Move piece"));
  drag_from_cm_.reset();
}

void PatternCanvas::wheelEvent(QWheelEvent* event) {
  const QPointF at = event->position();
  const Vec2 before = to_cm(at);
  scale_ = std::clamp(scale_ * std::pow(1.15, event->angleDelta().y() / 120.0), 0.5, 80.0);
  origin_ += at - to_view(before);
  update();
}

void PatternCanvas::keyPressEvent(QKeyEvent* event) {
  if ((event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) && draft_.size() >= 3) {
    finish_draft();
  } else if (event->key() == Qt::Key_Escape) {
    draft_.clear();
    sew_start_.reset();
    sew_first_.reset();
    bend_.reset();
  } else {
    QWidget::keyPressEvent(event);
    return;
  }
  update();
}

std::optional<std::pair<int, int>> PatternCanvas::segment_at(const QPointF& view) const {
  std::optional<std::pair<int, int>> best;
  double best_px = kPickPx;
  for (std::size_t i = 0; i < garment_->pieces.size(); ++i) {
    const std::vector<Vec2>& o = garment_->pieces[i].outline;
    for (std::size_t k = 0; k < o.size(); ++k) {
      const QPointF a = to_view(o[k]), b = to_view(o[(k + 1) % o.size()]);
      const QPointF ab = b - a;
      const double len2 = QPointF::dotProduct(ab, ab);
      if (len2 < 1e-9) continue;
      const double t = QPointF::dotProduct(view - a, ab) / len2;
      // Away from the ends: those are the vertices' own.
      const double end_t = kPickPx / std::sqrt(len2);
      if (t <= end_t || t >= 1.0 - end_t) continue;
      const QPointF q = a + t * ab - view;
      const double px = std::hypot(q.x(), q.y());
      if (px < best_px) {
        best_px = px;
        best = std::pair(static_cast<int>(i), static_cast<int>(k));
      }
    }
  }
  return best;
}

void PatternCanvas::finish_draft() {
  try {
    const std::string name = unused_piece_name(*garment_, "piece");
    Piece piece;
    if (draft_on_grid_) {
      // The paper's method: the grid points selected in turn.
      std::vector<std::array<int, 2>> nodes;
      for (const Vec2& v : draft_)
        nodes.push_back({static_cast<int>(std::lround(v.x() / grid_cm_)),
                         static_cast<int>(std::lround(v.y() / grid_cm_))});
      piece = grid_piece(name, grid_cm_, nodes);
    } else {
      piece = free_piece(name, draft_);
    }
    garment_->pieces.push_back(std::move(piece));
    draft_.clear();
    selected_ = static_cast<int>(garment_->pieces.size()) - 1;
    emit edited(tr("Draw piece"));
    emit selection_changed(selected_);
  } catch (const InputError& e) {
    emit message(QString::fromUtf8(e.what()));
    draft_.clear();
  }
}

void PatternCanvas::sew_click(const QPointF& view) {
  const std::optional<std::pair<int, int>> v = vertex_at(view);
  if (!v) {
    emit message(tr("Click on an outline point"));
    return;
  }
  if (!sew_start_ || sew_start_->first != v->first) {
    if (sew_first_ &&
        garment_->pieces[static_cast<std::size_t>(v->first)].name == sew_first_->piece) {
      emit message(tr("Pick the second side on another piece"));
      return;
    }
    sew_start_ = v;
    return;
  }
  if (sew_start_->second == v->second) return;
  const SeamSide side{garment_->pieces[static_cast<std::size_t>(v->first)].name,
                      {sew_start_->second, v->second}};
  sew_start_.reset();
  if (!sew_first_) {
    sew_first_ = side;
    emit message(tr("Now pick the span to sew it to on another piece"));
    return;
  }
  Seam seam;
  seam.name = "seam_" + std::to_string(garment_->seams.size() + 1);
  seam.a = *sew_first_;
  seam.b = side;
  sew_first_.reset();
  garment_->seams.push_back(seam);
  const SeamCheck c = check_seam(*garment_, seam);
  const std::string fit = seam_fit(c);
  emit message(fit.empty() ? tr("Sewn: %1 cm").arg(c.length_a_cm, 0, 'f', 1)
                           : tr("Sewn: %1 cm to %2 cm, %3")
                                 .arg(c.length_a_cm, 0, 'f', 1)
                                 .arg(c.length_b_cm, 0, 'f', 1)
                                 .arg(QString::fromStdString(fit)));
  emit edited(tr("Sew"));
}

}  // namespace toile::studio
