#include "studio/main_window.hpp"

#include <QCloseEvent>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QProgressBar>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTimer>
#include <QUndoGroup>

#include "studio/fitting_workspace.hpp"
#include "studio/pattern_workspace.hpp"
#include "studio/photo_piece.hpp"
#include "studio/qt_types.hpp"
#include "studio/theme.hpp"
#include "toile/avatar/avatar.hpp"
#include "toile/error.hpp"

namespace toile::studio {

MainWindow::MainWindow(const StudioOptions& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
  setWindowIcon(theme::icon("mesh"));
  library_ = open_catalog_library(options.library_dir.empty() ? default_library_dir()
                                                              : options.library_dir);
  stack_ = new QStackedWidget;
  mapping_ =
      new MappingWorkspace(library_.get(), {options.recovery_dir, options.autosave_delay_ms});
  stack_->addWidget(mapping_);
  pattern_ = new PatternWorkspace;
  stack_->addWidget(pattern_);
  setCentralWidget(stack_);
  build_status_bar();
  build_toolbar(build_menus());
  connect_mapping();
  connect_pattern();
  resize(1600, 1000);
  update_title();
  if (options_.offer_recovery) QTimer::singleShot(0, mapping_, &MappingWorkspace::offer_recovery);
}

MainWindow::~MainWindow() = default;

void MainWindow::connect_mapping() {
  StudioDocument& doc = mapping_->document();
  connect(&doc, &StudioDocument::title_changed, this, &MainWindow::update_title);
  connect(mapping_, &MappingWorkspace::status, this, &MainWindow::show_status);
  connect(mapping_, &MappingWorkspace::error, this, &MainWindow::show_error);
  connect(mapping_, &MappingWorkspace::progress, this, &MainWindow::show_progress);
  connect(mapping_->work_view(), &WorkView::measured, this, [this](QPointF a, QPointF b) {
    bool ok = false;
    const double cm = QInputDialog::getDouble(this, tr("Piece from photo region"),
                                              tr("The real distance between the two points (cm):"),
                                              50.0, 0.1, 10000, 1, &ok);
    if (ok) piece_from_measured_region(a, b, cm);
  });
}

void MainWindow::connect_pattern() {
  connect(pattern_, &PatternWorkspace::status, this,
          [this](const QString& m) { show_status(m, 10000); });
  connect(pattern_, &PatternWorkspace::error, this, &MainWindow::show_error);
  connect(pattern_, &PatternWorkspace::drape_requested, this,
          [this](const Garment& g, const PieceTextures& textures, const PieceFabrics& fabrics) {
            fitting()->set_garment(g, QString::fromStdString(g.name), textures, fabrics);
            fitting_->mark_from_pattern();
            set_workspace(Workspace::kFitting);
            if (!fitting_->body() && !fitting_->busy())
              fitting_->set_avatar(std::string(kDefaultAvatarSize));
          });
  connect(pattern_, &PatternWorkspace::photo_piece_requested, this,
          &MainWindow::ask_photo_piece_scale);
  // The other way to the scale: two clicks on the photo and their real distance.
  connect(pattern_, &PatternWorkspace::photo_piece_measure_requested, this, [this] {
    if (!selected_photo_region()) return;
    set_workspace(Workspace::kMapping);
    mapping_->work_view()->start_measure();
  });
}

// The mapping's selected region for a piece; null (and says so) when none is.
const RegionSpec* MainWindow::selected_photo_region() {
  const RegionSpec* r = mapping_->document().selected_region();
  if (!r) {
    show_error(tr("Piece from photo region"),
               tr("Select a region in the Mapping workspace first."));
  }
  return r;
}

// A piece from the selected photo region at the scale the designer gives.
void MainWindow::ask_photo_piece_scale() {
  const RegionSpec* r = selected_photo_region();
  if (!r) return;
  bool ok = false;
  // The region's fabric scale is the designer's own estimate of the photo's scale.
  const double scale = QInputDialog::getDouble(
      this, tr("Piece from photo region"),
      tr("Photo scale of '%1' (pixels per cm):").arg(QString::fromStdString(r->name)),
      r->placement.px_per_cm, 0.01, 10000, 2, &ok);
  if (ok) piece_from_selected_region(scale);
}

void MainWindow::set_workspace(Workspace w) {
  if (w == workspace_) return;
  workspace_ = w;
  workspace_actions_.at(w)->setChecked(true);
  const bool mapping = w == Workspace::kMapping;
  mapping_->set_actions_visible(mapping);
  for (QAction* s : mapping_separators_) s->setVisible(mapping);
  tools_menu_->menuAction()->setVisible(mapping);
  undo_group_->setActiveStack(mapping                    ? mapping_->document().undo_stack()
                              : w == Workspace::kPattern ? pattern_->undo_stack()
                                                         : nullptr);
  stack_->setCurrentWidget(mapping                    ? static_cast<QWidget*>(mapping_)
                           : w == Workspace::kPattern ? static_cast<QWidget*>(pattern_)
                                                      : fitting());
}

FittingWorkspace* MainWindow::fitting() {
  if (fitting_) return fitting_;
  fitting_ = new FittingWorkspace(this);
  stack_->addWidget(fitting_);
  connect(fitting_, &FittingWorkspace::status, this,
          [this](const QString& m) { show_status(m, 10000); });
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
  try {
    RegionPiece made = mapping_->selected_region_piece(px_per_cm);
    pattern_->add_piece(std::move(made.piece), std::move(made.texture));
  } catch (const InputError& e) {
    show_error(tr("Piece from photo region"), QString::fromUtf8(e.what()));
    return false;
  }
  set_workspace(Workspace::kPattern);
  return true;
}

void MainWindow::update_title() {
  const StudioDocument& doc = mapping_->document();
  const QString name = doc.file().empty() ? tr("Untitled") : to_qstring(doc.file().filename());
  setWindowTitle(QString("%1[*] — Toile Studio").arg(name));
  setWindowModified(doc.modified());
}

void MainWindow::show_status(const QString& text, int timeout_ms) {
  statusBar()->showMessage(text, timeout_ms);
}

void MainWindow::show_progress(const QString& what) {
  progress_->setFormat(what);
  progress_->setVisible(!what.isEmpty());
}

void MainWindow::show_error(const QString& title, const QString& text) {
  statusBar()->showMessage(title + ": " + text, 15000);
  if (options_.modal_errors) QMessageBox::warning(this, title, text);
  emit error_shown(title, text);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!mapping_->confirm_discard()) {
    event->ignore();
    return;
  }
  mapping_->close_cleanly();
  event->accept();
}

}  // namespace toile::studio
