#pragma once
// The pattern workspace's drawing board: a grid of a chosen spacing (cm,
// y up as patterns are authored) with the garment's pieces, their grain,
// seams (each side drawn with its direction; sides no gather could join in
// red)
// and pins. Tools: select and move pieces; draw a piece by clicking grid
// points in turn (the paper's method, docs/paper.md §3.1), closed by clicking
// the first point again or Enter (with Shift a point goes where clicked,
// off the grid: free points); sew by picking a span on one piece and a
// span on another (two outline vertices each); pin a piece point to a body
// landmark; bend a segment into a curve by dragging it (the curve passes
// through the cursor, flattened as the core flattens curved edges).

#include <array>
#include <optional>
#include <vector>

#include <QWidget>

#include "toile/pattern/garment.hpp"

class QPainter;

namespace toile::studio {

enum class PatternTool { kSelect, kDraw, kSew, kPin, kCurve };

class PatternCanvas : public QWidget {
  Q_OBJECT

 public:
  explicit PatternCanvas(Garment* garment, QWidget* parent = nullptr);

  void set_tool(PatternTool tool);
  PatternTool tool() const { return tool_; }
  void set_grid_cm(double spacing);
  double grid_cm() const { return grid_cm_; }
  /// The landmark a new pin is bound to.
  void set_pin_landmark(const std::string& landmark) { pin_landmark_ = landmark; }
  int selected() const { return selected_; }
  void select(int piece);
  /// Frames every piece (or the empty board), at the next paint.
  void fit();

  /// Where a pattern point (cm) is in the widget, and back.
  QPointF to_view(const Vec2& cm) const;
  Vec2 to_cm(const QPointF& view) const;
  /// The points clicked so far for the piece being drawn (cm).
  const std::vector<Vec2>& draft() const { return draft_; }

 signals:
  /// The garment was edited (a piece drawn or moved, a seam or pin added),
  /// `what` naming the edit as its undo step.
  void edited(const QString& what);
  void selection_changed(int piece);
  void message(const QString& text);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void fit_now();
  // paintEvent's layers, bottom to top.
  void draw_grid(QPainter& p) const;
  void draw_pieces(QPainter& p) const;
  void draw_marks(QPainter& p, const Piece& piece) const;
  void draw_seams(QPainter& p) const;
  void draw_pins_and_tools(QPainter& p) const;
  int piece_at(const Vec2& cm) const;
  // The outline vertex nearest the cursor within a few pixels: (piece, vertex).
  std::optional<std::pair<int, int>> vertex_at(const QPointF& view) const;
  void finish_draft();
  void sew_click(const QPointF& view);

  Garment* garment_;
  PatternTool tool_ = PatternTool::kSelect;
  double grid_cm_ = 2.0;
  double scale_ = 4.0;  // px per cm
  QPointF origin_;      // where (0, 0) cm is in the widget
  bool fitted_ = false;
  int selected_ = -1;
  std::vector<Vec2> draft_;
  bool draft_on_grid_ = true;  // every point a grid point (else free points)
  // A bend: the piece and segment dragged, and where the curve passes.
  std::optional<std::pair<int, int>> bend_;
  Vec2 bend_through_ = Vec2::Zero();
  // The segment (piece, first vertex) near a point in the widget, away from its ends.
  std::optional<std::pair<int, int>> segment_at(const QPointF& view) const;
  QPointF hover_;
  // A drag: moving a piece (by whole grid cells), or panning the board.
  std::optional<Vec2> drag_from_cm_;
  std::optional<QPointF> pan_from_;
  Vec2 moved_cm_ = Vec2::Zero();
  // The seam being picked: the first side once both its ends are picked.
  std::optional<std::pair<int, int>> sew_start_;  // piece, vertex
  std::optional<SeamSide> sew_first_;
  std::string pin_landmark_ = "waist_front";
};

}  // namespace toile::studio
