// FittingWorkspace's widgets (fitting_workspace.hpp): the side panel's
// avatar, garment, simulation, display and export groups, and the 3D view
// with its camera bar.
#include "studio/fitting_workspace.hpp"

#include <algorithm>

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QToolBar>
#include <QVBoxLayout>

#include "studio/fitting_view.hpp"
#include "studio/theme.hpp"
#include "toile/avatar/avatar.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace toile::studio {

void FittingWorkspace::build_ui() {
  auto* panel = new QWidget;
  panel->setObjectName("workspace-panel");
  panel->setFixedWidth(300);
  auto* side = new QVBoxLayout(panel);
  side->setContentsMargins(10, 10, 10, 10);
  side->setSpacing(10);
  side->addWidget(build_body_group());
  side->addWidget(build_garment_group());
  side->addWidget(build_simulation_group());
  side->addWidget(build_display_group());
  side->addWidget(build_export_group());
  side->addStretch(1);
  QToolBar* bar = build_view_and_bar();
  // The bar's fit map button and the panel's box are one setting.
  connect(fit_map_action_, &QAction::toggled, fit_map_box_, &QCheckBox::setChecked);

  auto* right = new QVBoxLayout;
  right->setContentsMargins(0, 0, 0, 0);
  right->setSpacing(0);
  right->addWidget(bar);
  right->addWidget(view_, 1);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(panel);
  layout->addLayout(right, 1);
}

// The avatar's size, a body file to import and what is known of the body.
QGroupBox* FittingWorkspace::build_body_group() {
  auto* body_group = new QGroupBox(tr("Avatar"));
  auto* body_form = new QFormLayout(body_group);
  avatar_box_ = new QComboBox;
  for (const AvatarSize& s : avatar_sizes()) avatar_box_->addItem(QString::fromStdString(s.name));
  avatar_box_->setCurrentText(
      QString::fromUtf8(kDefaultAvatarSize.data(), static_cast<int>(kDefaultAvatarSize.size())));
  connect(avatar_box_, &QComboBox::activated, this,
          [this] { set_avatar(avatar_box_->currentText().toStdString()); });
  body_form->addRow(tr("Size"), avatar_box_);
  auto* import_body = new QPushButton(theme::icon("open"), tr("Import body…"));
  connect(import_body, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(
        this, tr("Body mesh"), {}, tr("Meshes (*.obj *.glb *.gltf *.fbx *.ply *.stl *.dae)"));
    if (!f.isEmpty()) load_body_file(f.toStdString());
  });
  body_form->addRow(import_body);
  body_label_ = new QLabel;
  body_label_->setWordWrap(true);
  body_label_->setObjectName("muted");
  body_form->addRow(body_label_);

  return body_group;
}

// The pattern (a sample or a file), the garment's fabric and a piece's own.
QGroupBox* FittingWorkspace::build_garment_group() {
  auto* garment_group = new QGroupBox(tr("Garment"));
  auto* garment_form = new QFormLayout(garment_group);
  garment_box_ = new QComboBox;
  for (const std::string& n : sample_garment_names())
    garment_box_->addItem(QString::fromStdString(n), QString::fromStdString(n));
  garment_box_->setCurrentIndex(garment_box_->findData(kDefaultSample));
  connect(garment_box_, &QComboBox::activated, this, [this] {
    const QString sample = garment_box_->currentData().toString();
    if (!sample.isEmpty()) set_sample(sample.toStdString());
  });
  garment_form->addRow(tr("Pattern"), garment_box_);
  auto* open_pattern = new QPushButton(theme::icon("open"), tr("Open pattern…"));
  connect(open_pattern, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(
        this, tr("Pattern"), {}, tr("Patterns (*.cloth *.json *.dxf *.DXF *.svg)"));
    if (!f.isEmpty()) open_garment(f.toStdString());
  });
  garment_form->addRow(open_pattern);
  fabric_box_ = new QComboBox;
  for (const FabricProperties& f : fabric_presets())
    fabric_box_->addItem(QString::fromStdString(f.name));
  fabric_box_->setCurrentText(QString::fromStdString(fabric_));
  connect(fabric_box_, &QComboBox::activated, this,
          [this] { set_fabric(fabric_box_->currentText().toStdString()); });
  garment_form->addRow(tr("Fabric"), fabric_box_);
  add_piece_fabric_rows(garment_form);
  return garment_group;
}

// A piece chosen by name and its own fabric ("the garment's" when none).
void FittingWorkspace::add_piece_fabric_rows(QFormLayout* garment_form) {
  piece_box_ = new QComboBox;
  piece_box_->setObjectName("piece");
  piece_fabric_box_ = new QComboBox;
  piece_fabric_box_->setObjectName("piece-fabric");
  piece_fabric_box_->addItem(tr("the garment's"), QString());
  for (const FabricProperties& f : fabric_presets())
    piece_fabric_box_->addItem(QString::fromStdString(f.name), QString::fromStdString(f.name));
  connect(piece_box_, &QComboBox::currentIndexChanged, this, [this] {
    const std::string piece = piece_box_->currentText().toStdString();
    const auto it = piece_fabrics_.find(piece);
    const QSignalBlocker block(piece_fabric_box_);
    piece_fabric_box_->setCurrentIndex(
        std::max(0, it == piece_fabrics_.end()
                        ? 0
                        : piece_fabric_box_->findData(QString::fromStdString(it->second))));
  });
  connect(piece_fabric_box_, &QComboBox::activated, this, [this] {
    set_piece_fabric(piece_box_->currentText().toStdString(),
                     piece_fabric_box_->currentData().toString().toStdString());
  });
  garment_form->addRow(tr("Piece"), piece_box_);
  garment_form->addRow(tr("Its fabric"), piece_fabric_box_);
}

// Simulate, pause, stop, reset; the progress, phase, seam gap and verdict.
QGroupBox* FittingWorkspace::build_simulation_group() {
  auto* sim_group = new QGroupBox(tr("Simulation"));
  auto* sim = new QVBoxLayout(sim_group);
  simulate_ = new QPushButton(theme::icon("simulate"), tr("Simulate"));
  simulate_->setObjectName("accent");
  simulate_->setMinimumHeight(34);
  connect(simulate_, &QPushButton::clicked, this, &FittingWorkspace::simulate);
  sim->addWidget(simulate_);
  auto* row = new QHBoxLayout;
  pause_ = new QPushButton(tr("Pause"));
  pause_->setCheckable(true);
  connect(pause_, &QPushButton::toggled, this, &FittingWorkspace::set_paused);
  stop_ = new QPushButton(tr("Stop"));
  connect(stop_, &QPushButton::clicked, this, &FittingWorkspace::stop);
  reset_ = new QPushButton(tr("Reset"));
  connect(reset_, &QPushButton::clicked, this, &FittingWorkspace::reset);
  for (QPushButton* b : {pause_, stop_, reset_}) row->addWidget(b);
  sim->addLayout(row);
  progress_ = new QProgressBar;
  progress_->setTextVisible(true);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  sim->addWidget(progress_);
  auto* readout = new QFormLayout;
  phase_label_ = new QLabel("—");
  gap_label_ = new QLabel("—");
  readout->addRow(tr("Phase"), phase_label_);
  readout->addRow(tr("Seam gap"), gap_label_);
  verdict_label_ = new QLabel("—");
  verdict_label_->setWordWrap(true);
  readout->addRow(tr("Verdict"), verdict_label_);
  sim->addLayout(readout);
  report_label_ = new QLabel;
  report_label_->setWordWrap(true);
  report_label_->setObjectName("muted");
  sim->addWidget(report_label_);

  return sim_group;
}

QGroupBox* FittingWorkspace::build_display_group() {
  auto* display_group = new QGroupBox(tr("Display"));
  auto* display = new QVBoxLayout(display_group);
  fit_map_box_ = new QCheckBox(tr("Fit map (strain)"));
  connect(fit_map_box_, &QCheckBox::toggled, this, &FittingWorkspace::set_fit_map);
  display->addWidget(fit_map_box_);

  return display_group;
}

// glTF, OBJ and the five PNG views.
QGroupBox* FittingWorkspace::build_export_group() {
  auto* export_group = new QGroupBox(tr("Export"));
  auto* exports = new QHBoxLayout(export_group);
  auto* glb = new QPushButton(tr("glTF…"));
  connect(glb, &QPushButton::clicked, this, [this] {
    QString f =
        QFileDialog::getSaveFileName(this, tr("Export glTF"), {}, tr("glTF binary (*.glb)"));
    if (f.isEmpty()) return;
    if (!f.endsWith(".glb")) f += ".glb";
    export_glb(f.toStdString());
  });
  auto* obj = new QPushButton(tr("OBJ…"));
  connect(obj, &QPushButton::clicked, this, [this] {
    QString f = QFileDialog::getSaveFileName(this, tr("Export OBJ"), {}, tr("OBJ (*.obj)"));
    if (f.isEmpty()) return;
    if (!f.endsWith(".obj")) f += ".obj";
    export_obj(f.toStdString());
  });
  auto* png = new QPushButton(tr("Views…"));
  png->setToolTip(tr("PNG of the front, back, left, right and three-quarter views"));
  connect(png, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Folder for the PNG views"));
    if (!d.isEmpty()) export_views(d.toStdString());
  });
  for (QPushButton* b : {glb, obj, png}) exports->addWidget(b);
  return export_group;
}

// The 3D view and its camera bar (named views, the fit map, the mouse's
// hints), which it returns.
QToolBar* FittingWorkspace::build_view_and_bar() {
  view_ = new FittingView;
  connect(view_, &FittingView::render_error, this,
          [this](const QString& e) { emit error(tr("3D view"), e); });
  auto* bar = new QToolBar;
  bar->setObjectName("view-bar");
  bar->setIconSize(QSize(18, 18));
  const std::pair<render::View, QString> views[] = {{render::View::front, tr("Front")},
                                                    {render::View::back, tr("Back")},
                                                    {render::View::left, tr("Left")},
                                                    {render::View::right, tr("Right")},
                                                    {render::View::three_quarter, tr("¾ view")}};
  for (const auto& [v, name] : views) {
    QAction* a = bar->addAction(name);
    a->setObjectName(QString("view-") + QString::fromUtf8(render::view_name(v).data()));
    connect(a, &QAction::triggered, this, [this, v = v] { view_->set_view(v); });
  }
  bar->addSeparator();
  fit_map_action_ = bar->addAction(tr("Fit map"));
  fit_map_action_->setCheckable(true);
  auto* hint = new QLabel(tr("  Drag: orbit · Right drag: pan · Wheel: zoom"));
  hint->setObjectName("muted");
  bar->addWidget(hint);

  return bar;
}

}  // namespace toile::studio
