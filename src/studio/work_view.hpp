#pragma once
// The work window (docs/paper.md §2: "a work window showing the model photo
// where meshes are created and deformed, paths drawn, mesh warps and 2.5D
// mapping run"): the photo with the mapped result over it, zoom and pan,
// and the region, mesh and snap tools. While a vertex or mesh point is
// dragged the view holds the document as dragged (`live`) and asks for
// previews of it; on release the drag becomes one undo step.

#include <optional>
#include <vector>

#include <QGraphicsView>
#include <QImage>
#include <QPolygonF>
#include <opencv2/core.hpp>

#include "studio/qt_types.hpp"
#include "studio/render_service.hpp"
#include "studio/studio_document.hpp"

namespace toile::studio {

enum class Tool { kSelect, kRegion, kMesh, kSnap, kPan };

class WorkView : public QGraphicsView {
  Q_OBJECT

 public:
  WorkView(StudioDocument* doc, QWidget* parent = nullptr);

  Tool tool() const { return tool_; }
  void set_tool(Tool tool);

  /// Shows a render; results older than the one shown are dropped.
  void show_result(const RenderResult& result);
  /// The generation of the result shown (0: none yet).
  std::uint64_t shown_generation() const { return shown_generation_; }
  bool showing_full_result() const { return result_full_; }

  void fit();
  void actual_size();
  void zoom_by(double factor);
  /// View pixels per photo pixel.
  double zoom() const;

  void set_show_regions(bool on);
  void set_show_meshes(bool on);
  /// Shows the photo without the mapping (compare); also while '\' is held.
  void set_show_original(bool on);
  /// Before/after split: the mapping left of a draggable line, the photo right.
  void set_split(bool on);
  /// Radius of the soft falloff of mesh drags, photo pixels (0: off).
  void set_falloff(float px) { falloff_px_ = px; }

  /// The outline being drawn with the region tool.
  const Polygon& draft() const { return draft_; }
  /// Closes the draft into a new region (at least 3 points).
  void close_draft();
  /// Mesh points selected for dragging (row-major indices).
  const std::vector<int>& selected_points() const { return selected_points_; }
  /// Whether the last mesh drag was stopped short by a fold-over.
  bool last_drag_refused() const { return refused_; }
  /// Measuring: the next two left clicks on the photo are the ends of a
  /// known length (measured follows); Esc cancels.
  void start_measure();
  bool measuring() const { return measuring_; }

 signals:
  /// The document as it is being dragged: render a preview of it.
  void live_changed(const toile::MappingDocument& live);
  void zoom_changed(double zoom);
  void cursor_moved(QPointF photo_pos);
  void message(const QString& text);
  /// The snap tool's rectangle, photo pixels.
  void snap_requested(const QRectF& rect);
  /// The two points of a measure (photo pixels).
  void measured(QPointF a, QPointF b);

 protected:
  void drawBackground(QPainter* painter, const QRectF& rect) override;
  void drawForeground(QPainter* painter, const QRectF& rect) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  bool viewportEvent(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  enum class Drag { kNone, kVertex, kMeshPoints, kRubberBand, kSnapRect, kSplit, kPan };

  void on_reloaded();
  const MappingDocument& shown_doc() const { return live_ ? *live_ : doc_->doc(); }
  const RegionSpec* shown_selected() const;
  // Grab radius in photo pixels: 7 screen pixels at the current zoom.
  float grab_radius() const;
  cv::Point2f to_photo(const QPoint& view_pos) const;
  void update_cursor();
  void begin_live();
  void commit_live(const QString& text);
  void draw_image(QPainter* painter, const std::vector<QImage>& levels, double scale,
                  const QRectF& clip) const;
  struct ToView;
  void draw_measure(QPainter* painter, const ToView& v) const;
  void draw_regions(QPainter* painter, const ToView& v) const;
  void draw_outline_handles(QPainter* painter, const ToView& v) const;
  void draw_mesh(QPainter* painter, const ToView& v) const;
  void draw_draft(QPainter* painter, const ToView& v) const;
  void draw_band(QPainter* painter, const ToView& v) const;
  void draw_split_line(QPainter* painter, const ToView& v) const;
  void nudge(cv::Point2f delta);
  void delete_at_cursor();

  StudioDocument* doc_;
  Tool tool_ = Tool::kSelect;
  std::vector<QImage> photo_levels_;
  std::vector<QImage> result_levels_;
  double result_scale_ = 1.0;
  bool result_full_ = false;
  std::uint64_t shown_generation_ = 0;
  bool show_regions_ = true, show_meshes_ = false, show_original_ = false, holding_compare_ = false;
  bool split_ = false;
  double split_x_ = 0.0;  // photo pixels
  float falloff_px_ = 0.0f;
  bool fitted_ = false;

  Polygon draft_;
  cv::Point2f cursor_{-1, -1};
  std::optional<MappingDocument> live_;
  Drag drag_ = Drag::kNone;
  cv::Point2f press_{0, 0};
  QPoint pan_origin_;
  int vertex_ = -1;  // the outline vertex dragged or last touched
  std::vector<int> selected_points_;
  ControlMesh drag_start_mesh_;
  bool refused_ = false;
  cv::Point2f refused_at_{0, 0};
  QRectF band_;  // rubber band or snap rectangle, photo pixels
  bool space_held_ = false;
  bool measuring_ = false;
  std::vector<cv::Point2f> measure_;  // the points clicked so far
};

}  // namespace toile::studio
