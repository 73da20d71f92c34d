#include "studio/main_window.hpp"

#include <cstdio>

#include <QApplication>
#include <QDockWidget>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QScrollArea>
#include <QStackedWidget>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoGroup>
#include <QUndoView>

#include "studio/bars.hpp"
#include "studio/control_box.hpp"
#include "studio/fabric_window.hpp"
#include "studio/fitting_view.hpp"
#include "studio/fitting_workspace.hpp"
#include "studio/image_convert.hpp"
#include "studio/pattern_workspace.hpp"
#include "studio/photo_piece.hpp"
#include "studio/preview.hpp"
#include "studio/theme.hpp"
#include "studio/work_view.hpp"
#include "toile/avatar/avatar.hpp"
#include "toile/error.hpp"

namespace fs = std::filesystem;

namespace toile::studio {
namespace {

// --screenshot: writes the shot; the exit code of the studio (0, or 1 with
// the reason on stderr).
int save_screenshot(const QImage& shot, const fs::path& png) {
  try {
    save_png(shot, png);
    return 0;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "toile-studio: --screenshot: %s\n", e.what());
    return 1;
  }
}

}  // namespace

MainWindow::MainWindow(const StudioOptions& options, QWidget* parent)
    : QMainWindow(parent),
      options_(options),
      recovery_(options.recovery_dir.empty() ? default_recovery_dir() : options.recovery_dir,
                QCoreApplication::applicationPid()) {
  setWindowIcon(theme::icon("mesh"));
  library_ = open_catalog_library(options.library_dir.empty() ? default_library_dir()
                                                              : options.library_dir);
  doc_.set_fabric_resolver([this](const FabricRef& f) { return library_->resolve_fabric(f); });
  view_ = new WorkView(&doc_, this);
  stack_ = new QStackedWidget;
  stack_->addWidget(view_);
  pattern_ = new PatternWorkspace(this);
  stack_->addWidget(pattern_);
  connect(pattern_, &PatternWorkspace::status, this,
          [this](const QString& m) { statusBar()->showMessage(m, 10000); });
  connect(pattern_, &PatternWorkspace::error, this, &MainWindow::show_error);
  connect(pattern_, &PatternWorkspace::drape_requested, this,
          [this](const Garment& g, const PieceTextures& textures, const PieceFabrics& fabrics) {
            fitting()->set_garment(g, QString::fromStdString(g.name), textures, fabrics);
            fitting_->mark_from_pattern();
            set_workspace(Workspace::kFitting);
            if (!fitting_->body() && !fitting_->busy())
              fitting_->set_avatar(std::string(kDefaultAvatarSize));
          });
  connect(pattern_, &PatternWorkspace::photo_piece_requested, this, [this] {
    const RegionSpec* r = doc_.selected_region();
    if (!r) {
      show_error(tr("Piece from photo region"),
                 tr("Select a region in the Mapping workspace first."));
      return;
    }
    bool ok = false;
    // The region's fabric scale is the designer's own estimate of the photo's scale.
    const double scale = QInputDialog::getDouble(
        this, tr("Piece from photo region"),
        tr("Photo scale of '%1' (pixels per cm):").arg(QString::fromStdString(r->name)),
        r->placement.px_per_cm, 0.01, 10000, 2, &ok);
    if (ok) piece_from_selected_region(scale);
  });
  // The other way to the scale: two clicks on the photo and their real distance.
  connect(pattern_, &PatternWorkspace::photo_piece_measure_requested, this, [this] {
    if (!doc_.selected_region()) {
      show_error(tr("Piece from photo region"),
                 tr("Select a region in the Mapping workspace first."));
      return;
    }
    set_workspace(Workspace::kMapping);
    view_->start_measure();
  });
  connect(view_, &WorkView::measured, this, [this](QPointF a, QPointF b) {
    bool ok = false;
    const double cm = QInputDialog::getDouble(this, tr("Piece from photo region"),
                                              tr("The real distance between the two points (cm):"),
                                              50.0, 0.1, 10000, 1, &ok);
    if (ok) piece_from_measured_region(a, b, cm);
  });
  setCentralWidget(stack_);
  setDockOptions(AnimatedDocks | AllowNestedDocks);

  progress_ = new QProgressBar;
  progress_->setRange(0, 0);  // busy: loading and exports report no fraction
  progress_->setMaximumWidth(220);
  progress_->setTextVisible(true);
  progress_->hide();
  render_label_ = new QLabel;
  cursor_label_ = new QLabel;
  zoom_label_ = new QLabel;
  for (QLabel* l : {render_label_, cursor_label_, zoom_label_}) l->setMinimumWidth(90);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(render_label_);
  statusBar()->addPermanentWidget(cursor_label_);
  statusBar()->addPermanentWidget(zoom_label_);

  build_docks();
  build_actions();

  connect(&doc_, &StudioDocument::changed, this, [this] { request_render(false, doc_.doc()); });
  // The undo stack's index moves after the edit's changed(): only then does
  // modified() tell.
  connect(doc_.undo_stack(), &QUndoStack::indexChanged, this, [this] {
    if (doc_.modified()) autosave_timer_.start(options_.autosave_delay_ms);
  });
  connect(&doc_, &StudioDocument::title_changed, this, &MainWindow::update_title);
  connect(&doc_, &StudioDocument::reloaded, this, [this] { render_.set_photo(doc_.photo()); });
  connect(&render_, &RenderService::rendered, this, &MainWindow::on_rendered);
  connect(view_, &WorkView::live_changed, this,
          [this](const MappingDocument& live) { request_render(true, live); });
  connect(view_, &WorkView::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 6000); });
  connect(view_, &WorkView::zoom_changed, this, [this](double z) {
    zoom_label_->setText(QString("%1%").arg(z * 100, 0, 'f', 0));
    // Drags render at the resolution the view shows.
    render_.set_preview_scale(
        preview_scale_for_view(doc_.photo().size(), z * view_->devicePixelRatioF()));
  });
  connect(view_, &WorkView::cursor_moved, this, [this](QPointF p) {
    cursor_label_->setText(QString("%1, %2 px").arg(p.x(), 0, 'f', 0).arg(p.y(), 0, 'f', 0));
  });
  connect(view_, &WorkView::snap_requested, this, &MainWindow::snap_rect);
  autosave_timer_.setSingleShot(true);
  connect(&autosave_timer_, &QTimer::timeout, this, &MainWindow::autosave);

  resize(1600, 1000);
  update_title();
  if (options_.offer_recovery) QTimer::singleShot(0, this, &MainWindow::offer_recovery);
}

MainWindow::~MainWindow() {
  render_.wait_idle();
}

void MainWindow::build_docks() {
  auto dock = [this](const QString& title, QWidget* w, Qt::DockWidgetArea area, const char* name) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(w);
    d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                   QDockWidget::DockWidgetClosable);
    addDockWidget(area, d);
    return d;
  };
  style_bar_ = new StyleBar(library_.get());
  style_bar_->setMinimumWidth(128);
  connect(style_bar_, &StyleBar::photo_opened, this, &MainWindow::open_photo);
  dock(tr("Style"), style_bar_, Qt::LeftDockWidgetArea, "style");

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

  fabric_bar_ = new FabricBar(library_.get());
  fabric_bar_->setMinimumHeight(118);
  connect(fabric_bar_, &FabricBar::fabric_picked, this, &MainWindow::pick_fabric);
  connect(fabric_bar_, &FabricBar::error, this,
          [this](const QString& e) { show_error(tr("Add fabric"), e); });
  QDockWidget* fabrics = dock(tr("Fabrics"), fabric_bar_, Qt::BottomDockWidgetArea, "fabrics");
  color_bar_ = new ColorBar;
  connect(color_bar_, &ColorBar::color_picked, this, &MainWindow::pick_color);
  QDockWidget* colors = dock(tr("Colours"), color_bar_, Qt::BottomDockWidgetArea, "colors");
  splitDockWidget(fabrics, colors, Qt::Horizontal);
  resizeDocks({fabrics, colors}, {900, 260}, Qt::Horizontal);
  resizeDocks({control_dock, fabric_dock}, {560, 300}, Qt::Vertical);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
}

void MainWindow::set_workspace(Workspace w) {
  if (w == workspace_) return;
  if (workspace_ == Workspace::kMapping) {
    mapping_docks_.clear();
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
      mapping_docks_[d] = d->isVisible();
      d->hide();
    }
    tools_bar_->hide();
  }
  workspace_ = w;
  workspace_actions_.at(w)->setChecked(true);
  for (QAction* a : mapping_actions_) a->setVisible(w == Workspace::kMapping);
  undo_group_->setActiveStack(w == Workspace::kMapping   ? doc_.undo_stack()
                              : w == Workspace::kPattern ? pattern_->undo_stack()
                                                         : nullptr);
  if (w == Workspace::kMapping) {
    for (const auto& [d, visible] : mapping_docks_) d->setVisible(visible);
    tools_bar_->show();
    stack_->setCurrentWidget(view_);
  } else {
    stack_->setCurrentWidget(w == Workspace::kPattern ? static_cast<QWidget*>(pattern_)
                                                      : fitting());
  }
}

FittingWorkspace* MainWindow::fitting() {
  if (fitting_) return fitting_;
  fitting_ = new FittingWorkspace(this);
  stack_->addWidget(fitting_);
  connect(fitting_, &FittingWorkspace::status, this,
          [this](const QString& m) { statusBar()->showMessage(m, 10000); });
  connect(fitting_, &FittingWorkspace::error, this, &MainWindow::show_error);
  // A piece's fabric chosen in 3D goes with the pattern (saved with it),
  // when the 3D garment is the pattern workspace's.
  connect(fitting_, &FittingWorkspace::piece_fabrics_changed, this,
          [this](const PieceFabrics& fabrics) {
            if (fitting_->garment_from_pattern()) pattern_->set_piece_fabrics(fabrics);
          });
  return fitting_;
}

bool MainWindow::piece_from_measured_region(QPointF a, QPointF b, double distance_cm) {
  double px_per_cm = 0.0;
  try {
    px_per_cm = scale_from_two_points(
        cv::Point2f(static_cast<float>(a.x()), static_cast<float>(a.y())),
        cv::Point2f(static_cast<float>(b.x()), static_cast<float>(b.y())), distance_cm);
  } catch (const InputError& e) {
    show_error(tr("Piece from photo region"), QString::fromUtf8(e.what()));
    return false;
  }
  return piece_from_selected_region(px_per_cm);
}

bool MainWindow::piece_from_selected_region(double px_per_cm) {
  const RegionSpec* r = doc_.selected_region();
  if (!r) {
    show_error(tr("Piece from photo region"), tr("No region is selected."));
    return false;
  }
  try {
    Piece piece = piece_from_region(r->shape.outline, px_per_cm,
                                    r->name.empty() ? std::string("photo piece") : r->name);
    std::optional<GarmentTexture> texture;
    if (const auto f = doc_.fabrics().find(r->fabric_id); f != doc_.fabrics().end()) {
      texture = texture_of_fabric(f->second);
    } else if (r->color) {
      texture = texture_of_colour(*r->color);
    }
    pattern_->add_piece(std::move(piece), std::move(texture));
    set_workspace(Workspace::kPattern);
    return true;
  } catch (const InputError& e) {
    show_error(tr("Piece from photo region"), QString::fromUtf8(e.what()));
    return false;
  }
}

void MainWindow::set_tool(Tool tool) {
  view_->set_tool(tool);
  tool_actions_.at(tool)->setChecked(true);
}

void MainWindow::update_title() {
  const QString name = doc_.file().empty()
                           ? tr("Untitled")
                           : QString::fromStdString(doc_.file().filename().string());
  setWindowTitle(QString("%1[*] — Toile Studio").arg(name));
  setWindowModified(doc_.modified());
}

void MainWindow::show_error(const QString& title, const QString& text) {
  statusBar()->showMessage(title + ": " + text, 15000);
  if (screenshot_) {
    // Nobody sees a dialog in screenshot mode: the error goes to the caller.
    std::fprintf(stderr, "toile-studio: %s: %s\n", qPrintable(title), qPrintable(text));
    screenshot_.reset();
    // Queued: an error while opening comes before the event loop runs.
    QTimer::singleShot(0, [] { QCoreApplication::exit(1); });
    return;
  }
  if (options_.modal_errors) QMessageBox::warning(this, title, text);
}

void MainWindow::request_render(bool preview, const MappingDocument& doc) {
  if (doc_.photo().empty()) return;
  try {
    validate_mapping_document(doc, doc_.file().empty() ? "untitled" : doc_.file().string());
  } catch (const InputError& e) {
    render_label_->setText(tr("not mapped"));
    statusBar()->showMessage(QString::fromUtf8(e.what()), 10000);
    return;
  }
  last_requested_ = render_.request(doc.regions, doc_.fabrics(), preview);
}

void MainWindow::on_rendered(const RenderResult& result) {
  if (!result.error.isEmpty()) {
    statusBar()->showMessage(tr("Mapping failed: %1").arg(result.error), 10000);
    return;
  }
  view_->show_result(result);
  render_label_->setText(QString("%1 %2 ms")
                             .arg(result.full ? tr("full") : tr("preview"))
                             .arg(result.seconds * 1000, 0, 'f', 0));
  try_screenshot();
}

// ---- screenshot mode -----------------------------------------------------

void MainWindow::screenshot_when_ready(const fs::path& png) {
  screenshot_ = png;
  // A document that cannot be shown must not hang the caller.
  QTimer::singleShot(120000, this, [this] {
    if (!screenshot_) return;
    std::fprintf(stderr, "toile-studio: --screenshot: the mapping was not shown within 120 s\n");
    QCoreApplication::exit(1);
  });
  try_screenshot();
}

void MainWindow::screenshot_after_show(const fs::path& png) {
  QTimer::singleShot(
      300, this, [this, png] { QCoreApplication::exit(save_screenshot(grab().toImage(), png)); });
}

void MainWindow::screenshot_fitting_when_shown(const fs::path& png, bool draped) {
  screenshot_ = png;
  QTimer::singleShot(300000, this, [this] {
    if (!screenshot_) return;
    std::fprintf(stderr, "toile-studio: --screenshot: the garment was not shown within 300 s\n");
    QCoreApplication::exit(1);
  });
  connect(fitting(), &FittingWorkspace::shown, this, [this, draped](bool is_draped) {
    if (!screenshot_ || is_draped != draped) return;
    const fs::path out = *screenshot_;
    screenshot_.reset();
    QTimer::singleShot(100, this, [this, out] {
      fitting()->view()->wait_drawn();
      QCoreApplication::exit(save_screenshot(grab().toImage(), out));
    });
  });
}

void MainWindow::try_screenshot() {
  if (!screenshot_ || !loaded_once_ || busy() || render_.busy()) return;
  if (!view_->showing_full_result() || view_->shown_generation() < last_requested_) return;
  const fs::path out = *screenshot_;
  screenshot_.reset();
  // One more event-loop turn so that the last result is painted.
  QTimer::singleShot(
      50, this, [this, out] { QCoreApplication::exit(save_screenshot(grab().toImage(), out)); });
}

}  // namespace toile::studio
