#include "studio/main_window.hpp"

#include <cstdio>

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QScrollArea>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoGroup>
#include <QUndoView>
#include <QtConcurrent/QtConcurrentRun>

#include "studio/bars.hpp"
#include "studio/control_box.hpp"
#include "studio/document_edits.hpp"
#include "studio/fabric_window.hpp"
#include "studio/fitting_view.hpp"
#include "studio/fitting_workspace.hpp"
#include "studio/image_convert.hpp"
#include "studio/pattern_workspace.hpp"
#include "studio/photo_piece.hpp"
#include "studio/preview.hpp"
#include "studio/snap_region.hpp"
#include "studio/theme.hpp"
#include "studio/work_view.hpp"
#include "toile/avatar/avatar.hpp"
#include "toile/error.hpp"
#include "toile/image/image_io.hpp"

namespace fs = std::filesystem;

namespace toile::studio {
namespace {

constexpr int kMaxRecent = 8;

QString q(const fs::path& p) {
  return QString::fromStdString(p.string());
}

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

// A document to open: parsed on the GUI thread (the XML is small), its
// photo read off it (a large photo takes a while).
struct Loaded {
  MappingDocument doc;
  fs::path file, base_dir, photo_file;
  cv::Mat photo;
  QString error;
};

Loaded with_photo(Loaded l) {
  try {
    l.photo = load_image(l.photo_file);
  } catch (const std::exception& e) {
    l.error = QString::fromUtf8(
        ((l.file.empty() ? std::string() : l.file.string() + ": photo: ") + e.what()).c_str());
  }
  return l;
}

}  // namespace

template <typename T, typename Work, typename Done>
void MainWindow::run_job(const QString& what, Work work, Done done) {
  ++jobs_;
  progress_->setFormat(what);
  progress_->show();
  statusBar()->showMessage(what);
  auto* watcher = new QFutureWatcher<T>(this);
  connect(watcher, &QFutureWatcher<T>::finished, this, [this, watcher, done] {
    --jobs_;
    if (jobs_ == 0) progress_->hide();
    done(watcher->result());
    watcher->deleteLater();
  });
  watcher->setFuture(QtConcurrent::run(std::move(work)));
}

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

void MainWindow::build_actions() {
  auto action = [this](const QString& icon, const QString& text, const QKeySequence& key,
                       auto slot) {
    auto* a = new QAction(icon.isEmpty() ? QIcon() : theme::icon(icon), text, this);
    a->setShortcut(key);
    a->setToolTip(key.isEmpty()
                      ? text
                      : QString("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText)));
    connect(a, &QAction::triggered, this, slot);
    return a;
  };

  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* new_doc = action("new", tr("New from photo…"), QKeySequence::New, [this] {
    if (!confirm_discard()) return;
    const QString f = QFileDialog::getOpenFileName(
        this, tr("Model photo"), {}, tr("Images (*.png *.jpg *.jpeg *.tif *.tiff *.bmp *.webp)"));
    if (!f.isEmpty()) new_document(f.toStdString());
  });
  QAction* open = action("open", tr("Open…"), QKeySequence::Open, [this] {
    if (!confirm_discard()) return;
    const QString f = QFileDialog::getOpenFileName(this, tr("Open mapping document"), {},
                                                   tr("Mapping documents (*.xml)"));
    if (!f.isEmpty()) open_document(f.toStdString());
  });
  QAction* save = action("save", tr("Save"), QKeySequence::Save, [this] {
    if (!doc_.file().empty()) {
      save_to(doc_.file());
    } else if (const std::optional<fs::path> f = ask_save_path()) {
      save_to(*f);
    }
  });
  QAction* save_as = action({}, tr("Save As…"), QKeySequence::SaveAs, [this] {
    if (const std::optional<fs::path> f = ask_save_path()) save_to(*f);
  });
  QAction* exp = action("export", tr("Export result…"), QKeySequence(tr("Ctrl+E")), [this] {
    QString f = QFileDialog::getSaveFileName(this, tr("Export the mapped photo"), {},
                                             tr("PNG (*.png);;JPEG (*.jpg *.jpeg)"));
    if (f.isEmpty()) return;
    if (QFileInfo(f).suffix().isEmpty()) f += ".png";
    export_to(f.toStdString());
  });
  file->addActions({new_doc, open});
  recent_menu_ = file->addMenu(tr("Open recent"));
  rebuild_recent_menu();
  file->addSeparator();
  file->addActions({save, save_as, exp});
  file->addSeparator();
  file->addAction(action({}, tr("Quit"), QKeySequence::Quit, [this] { close(); }));

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  // Undo and redo act on the workspace shown: the mapping document's
  // stack or the pattern's (the 3D workspace has none).
  undo_group_ = new QUndoGroup(this);
  undo_group_->addStack(doc_.undo_stack());
  undo_group_->addStack(pattern_->undo_stack());
  undo_group_->setActiveStack(doc_.undo_stack());
  undo_ = undo_group_->createUndoAction(this, tr("Undo"));
  undo_->setIcon(theme::icon("undo"));
  undo_->setShortcut(QKeySequence::Undo);
  redo_ = undo_group_->createRedoAction(this, tr("Redo"));
  redo_->setIcon(theme::icon("redo"));
  // Both conventions, whatever the platform's own: designers come from either.
  redo_->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
  edit->addActions({undo_, redo_});
  edit->addSeparator();
  QAction* snap_sel = action("snap", tr("Snap region to garment"), QKeySequence(tr("Ctrl+G")),
                             [this] { snap_selected(); });
  QAction* gen = action("meshes", tr("Generate mesh"), QKeySequence(tr("Ctrl+Shift+G")),
                        [this] { control_->generate_mesh(); });
  QAction* reset = action("reset-mesh", tr("Reset mesh"), QKeySequence(tr("Ctrl+Shift+R")),
                          [this] { control_->reset_mesh(); });
  edit->addActions({snap_sel, gen, reset});

  // Tools: one of them is active.
  auto* tools = new QActionGroup(this);
  auto tool = [&](const QString& icon, const QString& text, const QString& key, Tool t) {
    QAction* a = action(icon, text, QKeySequence(key), [this, t] { set_tool(t); });
    a->setCheckable(true);
    a->setChecked(t == Tool::kSelect);
    tools->addAction(a);
    tool_actions_[t] = a;
    return a;
  };
  QAction* t_select = tool("select", tr("Select and edit regions"), "V", Tool::kSelect);
  QAction* t_region = tool("region", tr("Draw a region"), "R", Tool::kRegion);
  QAction* t_mesh = tool("mesh", tr("Bend the mesh"), "M", Tool::kMesh);
  QAction* t_snap = tool("snap", tr("Snap a garment (drag a rectangle)"), "G", Tool::kSnap);
  QAction* t_pan = tool("pan", tr("Pan"), "H", Tool::kPan);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  auto toggle = [&](const QString& icon, const QString& text, const QString& key, bool on,
                    auto slot) {
    QAction* a = action(icon, text, QKeySequence(key), [] {});
    a->setCheckable(true);
    a->setChecked(on);
    connect(a, &QAction::toggled, view_, slot);
    return a;
  };
  QAction* show_regions =
      toggle("regions", tr("Show regions"), "Shift+R", true, &WorkView::set_show_regions);
  QAction* show_meshes =
      toggle("meshes", tr("Show meshes"), "Shift+M", false, &WorkView::set_show_meshes);
  QAction* original = toggle("original", tr("Show the original photo (or hold \\)"), "O", false,
                             &WorkView::set_show_original);
  QAction* split =
      toggle("split", tr("Before/after split"), "Shift+S", false, &WorkView::set_split);
  QAction* fit =
      action("fit", tr("Fit in window"), QKeySequence(tr("Ctrl+0")), [this] { view_->fit(); });
  QAction* actual = action("actual", tr("Actual pixels (100%)"), QKeySequence(tr("Ctrl+1")),
                           [this] { view_->actual_size(); });
  QAction* zin =
      action("zoom-in", tr("Zoom in"), QKeySequence::ZoomIn, [this] { view_->zoom_by(1.25); });
  QAction* zout =
      action("zoom-out", tr("Zoom out"), QKeySequence::ZoomOut, [this] { view_->zoom_by(0.8); });
  view->addActions({show_regions, show_meshes, original, split});
  view->addSeparator();
  view->addActions({fit, actual, zin, zout});
  view->addSeparator();
  QMenu* tools_menu = menuBar()->addMenu(tr("&Tools"));
  tools_menu->addActions(tools->actions());
  QMenu* panels = view->addMenu(tr("Panels"));
  for (QDockWidget* d : findChildren<QDockWidget*>()) panels->addAction(d->toggleViewAction());

  QToolBar* top = addToolBar(tr("Document"));
  top->setObjectName("document-toolbar");
  top->setIconSize(QSize(20, 20));
  top->setMovable(false);
  top->addActions({new_doc, open, save, exp});
  top->addSeparator();
  top->addActions({undo_, redo_});
  // The mapping's scene tools act on its work view: shown in that workspace only.
  mapping_actions_ = {top->addSeparator()};
  top->addActions({snap_sel, gen, reset});
  mapping_actions_.push_back(top->addSeparator());
  top->addActions({show_regions, show_meshes, original, split});
  mapping_actions_.push_back(top->addSeparator());
  top->addActions({fit, actual, zin, zout});
  for (QAction* a :
       {snap_sel, gen, reset, show_regions, show_meshes, original, split, fit, actual, zin, zout})
    mapping_actions_.push_back(a);

  // The workspace switch, at the right end of the toolbar as in CLO3D.
  auto* spacer = new QWidget;
  spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  top->addWidget(spacer);
  auto* workspaces = new QActionGroup(this);
  const std::tuple<Workspace, QString, QString, QString> spaces[] = {
      {Workspace::kMapping, "region", tr("Mapping"), "Ctrl+F1"},
      {Workspace::kPattern, "pattern", tr("Pattern"), "Ctrl+F2"},
      {Workspace::kFitting, "fitting", tr("3D Fitting"), "Ctrl+F3"}};
  for (const auto& [w, icon, text, key] : spaces) {
    QAction* a = action(icon, text, QKeySequence(key), [this, w = w] { set_workspace(w); });
    a->setCheckable(true);
    a->setChecked(w == Workspace::kMapping);
    workspaces->addAction(a);
    workspace_actions_[w] = a;
    top->addAction(a);
    if (auto* b = top->widgetForAction(a)) {
      b->setObjectName("workspace");
      static_cast<QToolButton*>(b)->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    }
  }
  view->addSeparator();
  view->addActions(workspaces->actions());

  QToolBar* side = new QToolBar(tr("Tools"), this);
  tools_bar_ = side;
  side->setObjectName("tools-toolbar");
  side->setIconSize(QSize(24, 24));
  side->setMovable(false);
  side->addActions({t_select, t_region, t_mesh, t_snap, t_pan});
  addToolBar(Qt::LeftToolBarArea, side);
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
  const QString name = doc_.file().empty() ? tr("Untitled") : q(doc_.file().filename());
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

// ---- documents ----------------------------------------------------------

fs::path MainWindow::photo_file(const MappingDocument& doc, const fs::path& base_dir) {
  if (std::optional<fs::path> f = library_->resolve_photo(doc.photo_href)) return *f;
  return base_dir / doc.photo_href;
}

void MainWindow::open_document(const fs::path& file) {
  Loaded l;
  try {
    l.doc = load_mapping_document(file);
    validate_mapping_document(l.doc, file.string());
    l.file = file;
    l.base_dir = fs::absolute(file).parent_path();
    l.photo_file = photo_file(l.doc, l.base_dir);
  } catch (const std::exception& e) {
    show_error(tr("Open"), QString::fromUtf8(e.what()));
    return;
  }
  run_job<Loaded>(
      tr("Opening %1…").arg(q(file.filename())), [l] { return with_photo(l); },
      [this](const Loaded& r) {
        if (!r.error.isEmpty()) {
          show_error(tr("Open"), r.error);
          return;
        }
        try {
          doc_.reset(r.doc, r.photo, r.file, r.base_dir);
        } catch (const std::exception& e) {
          show_error(tr("Open"), QString::fromUtf8(e.what()));
          return;
        }
        add_recent(r.file);
        loaded_once_ = true;
        statusBar()->showMessage(tr("Opened %1").arg(q(r.file)), 4000);
        emit loaded();
      });
}

void MainWindow::new_document(const fs::path& photo, const std::string& href) {
  suggested_file_.clear();
  Loaded l;
  l.photo_file = fs::absolute(photo);
  l.doc.photo_href = href.empty() ? l.photo_file.generic_string() : href;
  run_job<Loaded>(
      tr("Loading %1…").arg(q(photo.filename())), [l] { return with_photo(l); },
      [this](const Loaded& r) {
        if (!r.error.isEmpty()) {
          show_error(tr("New document"), r.error);
          return;
        }
        doc_.reset(r.doc, r.photo, {}, {});
        loaded_once_ = true;
        view_->set_tool(Tool::kRegion);
        statusBar()->showMessage(
            tr("Outline a garment: click its outline point by point, "
               "or drag a rectangle around it with the snap tool (G)"));
        emit loaded();
      });
}

void MainWindow::open_photo(const PhotoAsset& photo) {
  if (!confirm_discard()) return;
  const fs::path doc = library_->document_for(photo);
  if (fs::exists(doc)) {
    open_document(doc);
  } else {
    new_document(photo.file, photo.href);
    // Saved there, the photo's document reopens from the Style bar.
    suggested_file_ = doc;
  }
}

bool MainWindow::save_to(const fs::path& file) {
  try {
    doc_.save(file);
  } catch (const std::exception& e) {
    show_error(tr("Save"), QString::fromUtf8(e.what()));
    return false;
  }
  recovery_.clear();
  add_recent(file);
  statusBar()->showMessage(tr("Saved %1").arg(q(file)), 4000);
  return true;
}

void MainWindow::export_to(const fs::path& file) {
  const MappingDocument doc = doc_.doc();
  const FabricSet fabrics = doc_.fabrics();
  const cv::Mat photo = doc_.photo();
  run_job<QString>(
      tr("Exporting %1 at full resolution…").arg(q(file.filename())),
      [=] {
        try {
          validate_mapping_document(doc, file.string());
          Mapper mapper(photo);
          save_image(file, mapper.render(doc.regions, fabrics));
        } catch (const std::exception& e) {
          return QString::fromUtf8(e.what());
        }
        return QString();
      },
      [this, file](const QString& error) {
        if (!error.isEmpty()) {
          show_error(tr("Export"), error);
        } else {
          statusBar()->showMessage(tr("Exported %1").arg(q(file)), 5000);
        }
        emit exported(error.isEmpty());
      });
}

void MainWindow::add_recent(const fs::path& file) {
  QSettings settings;
  QStringList recent = settings.value("recent").toStringList();
  const QString f = q(fs::absolute(file));
  recent.removeAll(f);
  recent.prepend(f);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue("recent", recent);
  rebuild_recent_menu();
}

void MainWindow::rebuild_recent_menu() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value("recent").toStringList();
  for (const QString& f : recent) {
    recent_menu_
        ->addAction(QFileInfo(f).fileName(), this,
                    [this, f] {
                      if (confirm_discard()) open_document(f.toStdString());
                    })
        ->setToolTip(f);
  }
  recent_menu_->setEnabled(!recent.isEmpty());
}

std::optional<fs::path> MainWindow::ask_save_path() {
  const fs::path start = doc_.file().empty() ? suggested_file_ : doc_.file();
  QString f = QFileDialog::getSaveFileName(this, tr("Save mapping document"), q(start),
                                           tr("Mapping documents (*.xml)"));
  if (f.isEmpty()) return std::nullopt;
  if (QFileInfo(f).suffix().isEmpty()) f += ".xml";
  return f.toStdString();
}

bool MainWindow::confirm_discard() {
  if (!doc_.modified()) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"),
      tr("%1 has changes that are not saved. Save them first?")
          .arg(doc_.file().empty() ? tr("This document") : q(doc_.file().filename())),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) {
    if (!doc_.file().empty()) return save_to(doc_.file());
    const std::optional<fs::path> f = ask_save_path();
    return f && save_to(*f);
  }
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!confirm_discard()) {
    event->ignore();
    return;
  }
  render_.wait_idle();
  recovery_.clear();
  event->accept();
}

void MainWindow::autosave() {
  if (!doc_.modified()) return;
  try {
    recovery_.write(doc_.doc(), doc_.file());
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromUtf8(e.what())), 10000);
  }
}

void MainWindow::offer_recovery() {
  const std::vector<RecoveredDocument> found = recovery_.left_by_crashes();
  if (found.empty()) return;
  const RecoveredDocument& r = found.front();
  const QString name = r.original.empty() ? tr("an untitled document") : q(r.original.filename());
  const auto answer = QMessageBox::question(
      this, tr("Recover unsaved changes"),
      tr("Toile Studio did not close normally. Changes to %1 from %2 were saved for recovery.\n\n"
         "Recover them?")
          .arg(name, r.saved.toLocalTime().toString(Qt::TextDate)),
      QMessageBox::Yes | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Yes);
  if (answer == QMessageBox::Cancel) return;
  if (answer == QMessageBox::Yes) {
    try {
      const cv::Mat photo = load_image(photo_file(r.doc, {}));
      doc_.reset(r.doc, photo, r.original, {});
      doc_.mark_modified();
      loaded_once_ = true;
      emit loaded();
    } catch (const std::exception& e) {
      show_error(tr("Recover"), QString::fromUtf8(e.what()));
      return;
    }
  }
  for (const RecoveredDocument& old : found) RecoveryStore::discard(old);
  if (answer == QMessageBox::Yes) autosave();  // keep it recoverable under this process
}

// ---- bars and snapping -----------------------------------------------------

void MainWindow::pick_fabric(const FabricAsset& fabric) {
  if (!doc_.selected_region()) {
    statusBar()->showMessage(
        tr("Select a region to map %1 into").arg(QString::fromStdString(fabric.name)), 5000);
    return;
  }
  MappingDocument after = doc_.doc();
  const std::string id = add_fabric(after, fabric.ref);
  RegionSpec& r = after.regions[static_cast<std::size_t>(doc_.selected())];
  r.fabric_id = id;
  r.color.reset();
  try {
    doc_.edit(after, tr("Fabric %1").arg(QString::fromStdString(fabric.name)));
  } catch (const std::exception& e) {
    show_error(tr("Fabric"), QString::fromUtf8(e.what()));
  }
}

void MainWindow::pick_color(const QColor& color) {
  doc_.edit_selected(tr("Colour %1").arg(color.name()), [&](RegionSpec& r) {
    r.color = cv::Vec3b(static_cast<uchar>(color.blue()), static_cast<uchar>(color.green()),
                        static_cast<uchar>(color.red()));
    r.fabric_id.clear();
  });
  if (!doc_.selected_region()) statusBar()->showMessage(tr("Select a region to colour"), 5000);
}

void MainWindow::snap_rect(const QRectF& rect) {
  const cv::Mat photo = doc_.photo();
  const cv::Rect2f r(static_cast<float>(rect.x()), static_cast<float>(rect.y()),
                     static_cast<float>(rect.width()), static_cast<float>(rect.height()));
  run_job<Polygon>(
      tr("Snapping to the garment…"), [photo, r] { return snap_rect_to_garment(photo, r); },
      [this](const Polygon& outline) {
        if (outline.size() < 3) {
          statusBar()->showMessage(tr("No garment found in the rectangle"), 6000);
          emit snapped(false);
          return;
        }
        MappingDocument after = doc_.doc();
        const std::string fabric = after.fabrics.empty() ? std::string() : after.fabrics.back().id;
        after.regions.push_back(make_region(outline, unused_region_name(after), doc_.photo().size(),
                                            fabric, cv::Vec3b(200, 200, 200)));
        doc_.edit(after, tr("Snap region"), MergeKey::kNone,
                  static_cast<int>(after.regions.size()) - 1);
        emit snapped(true);
      });
}

void MainWindow::snap_selected() {
  const RegionSpec* r = doc_.selected_region();
  if (!r) {
    statusBar()->showMessage(
        tr("Select a region to snap, or drag a rectangle with the snap tool (G)"), 6000);
    return;
  }
  const cv::Mat photo = doc_.photo();
  const Polygon rough = r->shape.outline;
  const int index = doc_.selected();
  run_job<Polygon>(
      tr("Snapping the region to the garment…"),
      [photo, rough] { return snap_outline_to_garment(photo, rough); },
      [this, index](const Polygon& outline) {
        if (outline.size() < 3 || index >= static_cast<int>(doc_.doc().regions.size())) {
          statusBar()->showMessage(tr("No garment found in the region"), 6000);
          emit snapped(false);
          return;
        }
        MappingDocument after = doc_.doc();
        set_outline(after.regions[static_cast<std::size_t>(index)], outline);
        doc_.edit(after, tr("Snap region to garment"));
        emit snapped(true);
      });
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
