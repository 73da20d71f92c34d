#include "studio/mapping_workspace.hpp"

#include <utility>

#include <QAction>
#include <QCoreApplication>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QScrollArea>
#include <QTimer>
#include <QUndoView>

#include "studio/bars.hpp"
#include "studio/control_box.hpp"
#include "studio/fabric_window.hpp"
#include "studio/photo_piece.hpp"
#include "studio/preview.hpp"
#include "toile/error.hpp"

namespace fs = std::filesystem;

namespace toile::studio {

MappingWorkspace::MappingWorkspace(AssetLibrary* library, const MappingOptions& options,
                                   QWidget* parent)
    : QMainWindow(parent),
      library_(library),
      autosave_(&doc_,
                RecoveryStore(
                    options.recovery_dir.empty() ? default_recovery_dir() : options.recovery_dir,
                    QCoreApplication::applicationPid()),
                options.autosave_delay_ms) {
  doc_.set_fabric_resolver([this](const FabricRef& f) { return library_->resolve_fabric(f); });
  view_ = new WorkView(&doc_, this);
  setCentralWidget(view_);
  setDockOptions(AnimatedDocks | AllowNestedDocks);
  render_label_ = new QLabel;
  cursor_label_ = new QLabel;
  zoom_label_ = new QLabel;
  for (QLabel* l : {render_label_, cursor_label_, zoom_label_}) l->setMinimumWidth(90);
  build_docks();
  build_actions();
  build_toolbars();
  connect_view();
  connect(&autosave_, &Autosave::failed, this, [this](const QString& reason) {
    emit status(tr("Autosave failed: %1").arg(reason), 10000);
  });
}

MappingWorkspace::~MappingWorkspace() {
  render_.wait_idle();
}

// The bars and panels around the work window: Style (photos) on the left,
// the control box over the fabric window and the history on the right, the
// Fabrics and Colours bars below.
void MappingWorkspace::build_docks() {
  auto dock = [this](const QString& title, QWidget* w, Qt::DockWidgetArea area, const char* name) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(w);
    d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                   QDockWidget::DockWidgetClosable);
    addDockWidget(area, d);
    actions_.panels.push_back(d->toggleViewAction());
    return d;
  };
  style_bar_ = new StyleBar(library_);
  style_bar_->setMinimumWidth(128);
  connect(style_bar_, &StyleBar::photo_opened, this, &MappingWorkspace::open_photo);
  QDockWidget* style = dock(tr("Style"), style_bar_, Qt::LeftDockWidgetArea, "style");

  control_ = new ControlBox(&doc_);
  auto* scroll = new QScrollArea;
  scroll->setWidget(control_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setMinimumWidth(330);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  QDockWidget* control_dock = dock(tr("Control box"), scroll, Qt::RightDockWidgetArea, "control");
  connect(control_, &ControlBox::falloff_changed, view_, &WorkView::set_falloff);

  fabric_window_ = new FabricWindow(&doc_);
  QDockWidget* fabric_dock = dock(tr("Fabric"), fabric_window_, Qt::RightDockWidgetArea, "fabric");
  splitDockWidget(control_dock, fabric_dock, Qt::Vertical);
  // Every edit, as Photoshop's History panel lists them: click one to go back to it.
  auto* history = new QUndoView(doc_.undo_stack());
  history->setEmptyLabel(tr("Opened"));
  QDockWidget* history_dock = dock(tr("History"), history, Qt::RightDockWidgetArea, "history");
  tabifyDockWidget(fabric_dock, history_dock);
  fabric_dock->raise();

  fabric_bar_ = new FabricBar(library_);
  fabric_bar_->setMinimumHeight(118);
  connect(fabric_bar_, &FabricBar::fabric_picked, this, &MappingWorkspace::pick_fabric);
  connect(fabric_bar_, &FabricBar::error, this,
          [this](const QString& e) { emit error(tr("Add fabric"), e); });
  QDockWidget* fabrics = dock(tr("Fabrics"), fabric_bar_, Qt::BottomDockWidgetArea, "fabrics");
  color_bar_ = new ColorBar;
  connect(color_bar_, &ColorBar::color_picked, this, &MappingWorkspace::pick_color);
  QDockWidget* colors = dock(tr("Colours"), color_bar_, Qt::BottomDockWidgetArea, "colors");
  splitDockWidget(fabrics, colors, Qt::Horizontal);
  // The work window gets what the panels leave: the bars at their least.
  size_docks_ = [this, style, fabrics, colors, control_dock, fabric_dock] {
    resizeDocks({style}, {style_bar_->minimumWidth()}, Qt::Horizontal);
    resizeDocks({fabrics}, {fabric_bar_->minimumHeight()}, Qt::Vertical);
    resizeDocks({fabrics, colors}, {900, 260}, Qt::Horizontal);
    resizeDocks({control_dock, fabric_dock}, {560, 300}, Qt::Vertical);
  };
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
}

// Edits render (a preview while dragging, at the resolution the view shows);
// the status widgets follow the cursor and the zoom.
void MappingWorkspace::connect_view() {
  connect(&doc_, &StudioDocument::changed, this, [this] { request_render(false, doc_.doc()); });
  connect(&doc_, &StudioDocument::reloaded, this, [this] { render_.set_photo(doc_.photo()); });
  connect(&render_, &RenderService::rendered, this, &MappingWorkspace::on_rendered);
  connect(view_, &WorkView::live_changed, this,
          [this](const MappingDocument& live) { request_render(true, live); });
  connect(view_, &WorkView::message, this, [this](const QString& m) { emit status(m, 6000); });
  connect(view_, &WorkView::zoom_changed, this, [this](double z) {
    zoom_label_->setText(QString("%1%").arg(z * 100, 0, 'f', 0));
    render_.set_preview_scale(
        preview_scale_for_view(doc_.photo().size(), z * view_->devicePixelRatioF()));
  });
  connect(view_, &WorkView::cursor_moved, this, [this](QPointF p) {
    cursor_label_->setText(QString("%1, %2 px").arg(p.x(), 0, 'f', 0).arg(p.y(), 0, 'f', 0));
  });
  connect(view_, &WorkView::snap_requested, this, &MappingWorkspace::snap_rect);
}

void MappingWorkspace::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  // The docks' sizes take once the workspace is laid out at its own size.
  if (size_docks_) QTimer::singleShot(0, this, std::exchange(size_docks_, nullptr));
}

QList<QWidget*> MappingWorkspace::status_widgets() const {
  return {render_label_, cursor_label_, zoom_label_};
}

void MappingWorkspace::set_actions_visible(bool visible) {
  for (const QList<QAction*>* group : {&actions_.file, &actions_.scene, &actions_.toggles,
                                       &actions_.zoom, &actions_.tools, &actions_.panels}) {
    for (QAction* a : *group) a->setVisible(visible);
  }
  actions_.save_as->setVisible(visible);
  actions_.recent->menuAction()->setVisible(visible);
}

void MappingWorkspace::set_tool(Tool tool) {
  view_->set_tool(tool);
  tool_actions_.at(tool)->setChecked(true);
}

bool MappingWorkspace::settled() const {
  return loaded_once_ && !busy() && !render_.busy() && view_->showing_full_result() &&
         view_->shown_generation() >= last_requested_;
}

RegionPiece MappingWorkspace::selected_region_piece(double px_per_cm) const {
  const RegionSpec* r = doc_.selected_region();
  if (!r) throw InputError("no region is selected");
  RegionPiece made{piece_from_region(r->shape.outline, px_per_cm,
                                     r->name.empty() ? std::string("photo piece") : r->name),
                   std::nullopt};
  if (const auto f = doc_.fabrics().find(r->fabric_id); f != doc_.fabrics().end()) {
    made.texture = texture_of_fabric(f->second);
  } else if (r->color) {
    made.texture = texture_of_colour(*r->color);
  }
  return made;
}

void MappingWorkspace::request_render(bool preview, const MappingDocument& doc) {
  if (doc_.photo().empty()) return;
  try {
    validate_mapping_document(doc, doc_.file().empty() ? "untitled" : doc_.file().string());
  } catch (const InputError& e) {
    render_label_->setText(tr("not mapped"));
    emit status(QString::fromUtf8(e.what()), 10000);
    return;
  }
  last_requested_ = render_.request(doc.regions, doc_.fabrics(), preview);
}

void MappingWorkspace::on_rendered(const RenderResult& result) {
  if (!result.error.isEmpty()) {
    emit status(tr("Mapping failed: %1").arg(result.error), 10000);
    return;
  }
  view_->show_result(result);
  render_label_->setText(QString("%1 %2 ms")
                             .arg(result.full ? tr("full") : tr("preview"))
                             .arg(result.seconds * 1000, 0, 'f', 0));
  emit rendered();
}

}  // namespace toile::studio
