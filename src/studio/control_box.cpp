#include "studio/control_box.hpp"

#include <cmath>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include "studio/document_edits.hpp"
#include "studio/studio_document.hpp"
#include "studio/theme.hpp"

namespace toile::studio {
namespace {

QDoubleSpinBox* spin(double lo, double hi, double step, int decimals, const QString& suffix) {
  auto* s = new QDoubleSpinBox;
  s->setRange(lo, hi);
  s->setSingleStep(step);
  s->setDecimals(decimals);
  s->setSuffix(suffix);
  s->setKeyboardTracking(false);
  s->setAccelerated(true);
  return s;
}

}  // namespace

QDoubleSpinBox* ControlBox::slider_pair(QSlider*& slider, double lo, double hi, double step,
                                        int decimals) {
  QDoubleSpinBox* box = spin(lo, hi, step, decimals, {});
  slider = new QSlider(Qt::Horizontal);
  slider->setRange(0, 100);
  connect(slider, &QSlider::valueChanged, box,
          [box, lo, hi](int v) { box->setValue(lo + (hi - lo) * v / 100.0); });
  connect(box, &QDoubleSpinBox::valueChanged, slider, [slider, lo, hi](double v) {
    const QSignalBlocker block(slider);
    slider->setValue(static_cast<int>(std::lround((v - lo) / (hi - lo) * 100)));
  });
  return box;
}

ControlBox::ControlBox(StudioDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(8, 6, 8, 8);
  layout->setSpacing(8);
  layout->addWidget(build_regions_group());
  layout->addWidget(build_placement_group());
  layout->addWidget(build_shading_group());
  layout->addWidget(build_mesh_group());
  layout->addStretch(1);
  connect_edits();

  connect(doc_, &StudioDocument::changed, this, &ControlBox::refresh);
  connect(doc_, &StudioDocument::selection_changed, this, &ControlBox::refresh);
  refresh();
}

QGroupBox* ControlBox::build_regions_group() {
  auto* regions_box = new QGroupBox(tr("Regions"));
  auto* rl = new QVBoxLayout(regions_box);
  regions_ = new QListWidget;
  regions_->setObjectName("regions");
  regions_->setMaximumHeight(110);
  name_ = new QLineEdit;
  name_->setPlaceholderText(tr("Region name"));
  delete_region_ = new QPushButton(tr("Delete"));
  auto* name_row = new QHBoxLayout;
  name_row->addWidget(name_, 1);
  name_row->addWidget(delete_region_);
  rl->addWidget(regions_);
  rl->addLayout(name_row);

  return regions_box;
}

QGroupBox* ControlBox::build_placement_group() {
  placement_box_ = new QGroupBox(tr("Fabric placement"));
  auto* pf = new QFormLayout(placement_box_);
  scale_ = spin(0.01, 10000, 0.5, 2, tr(" px/cm"));
  scale_->setObjectName("scale");
  rotation_ = spin(-180, 180, 1, 1, QStringLiteral("°"));
  rotation_->setWrapping(true);
  offset_x_ = spin(-1000, 1000, 0.25, 2, tr(" cm"));
  offset_y_ = spin(-1000, 1000, 0.25, 2, tr(" cm"));
  auto* offset_row = new QHBoxLayout;
  offset_row->addWidget(offset_x_);
  offset_row->addWidget(offset_y_);
  pf->addRow(tr("Scale"), scale_);
  pf->addRow(tr("Rotation"), rotation_);
  pf->addRow(tr("Offset"), offset_row);

  return placement_box_;
}

QGroupBox* ControlBox::build_shading_group() {
  shading_box_ = new QGroupBox(tr("Shading"));
  auto* sf = new QFormLayout(shading_box_);
  mode_ = new QComboBox;
  mode_->setObjectName("shading-mode");
  mode_->addItem(tr("Ratio (keeps the print)"), static_cast<int>(ShadingMode::kRatio));
  mode_->addItem(tr("Replace (paper, HSI)"), static_cast<int>(ShadingMode::kReplace));
  mode_->addItem(tr("Luminosity"), static_cast<int>(ShadingMode::kLuminosity));
  strength_ = slider_pair(strength_slider_, 0, 1, 0.05, 2);
  gloss_ = slider_pair(gloss_slider_, 0, 1, 0.05, 2);
  feather_ = spin(0, 50, 0.2, 1, tr(" px"));
  auto pair_row = [](QSlider* s, QDoubleSpinBox* b) {
    auto* row = new QHBoxLayout;
    row->addWidget(s, 1);
    b->setFixedWidth(64);
    row->addWidget(b);
    return row;
  };
  sf->addRow(tr("Mode"), mode_);
  sf->addRow(tr("Strength"), pair_row(strength_slider_, strength_));
  sf->addRow(tr("Gloss"), pair_row(gloss_slider_, gloss_));
  sf->addRow(tr("Feather"), feather_);

  return shading_box_;
}

QGroupBox* ControlBox::build_mesh_group() {
  mesh_box_ = new QGroupBox(tr("Mesh"));
  auto* mf = new QFormLayout(mesh_box_);
  rows_ = new QSpinBox;
  cols_ = new QSpinBox;
  for (QSpinBox* s : {rows_, cols_}) s->setRange(2, 60);
  rows_->setValue(kDefaultMeshRows);
  cols_->setValue(kDefaultMeshCols);
  auto* size_row = new QHBoxLayout;
  size_row->addWidget(rows_);
  size_row->addWidget(new QLabel(QStringLiteral("×")));
  size_row->addWidget(cols_);
  method_ = new QComboBox;
  method_->addItem(tr("Two-pass (paper)"), static_cast<int>(WarpMethod::kTwoPass));
  method_->addItem(tr("Inverse bilinear"), static_cast<int>(WarpMethod::kInverseBilinear));
  falloff_ = spin(0, 2000, 10, 0, tr(" px"));
  falloff_->setSpecialValueText(tr("off"));
  falloff_->setToolTip(
      tr("Soft falloff: points within this distance of a dragged point follow it"));
  generate_ = new QPushButton(theme::icon("meshes"), tr("Generate"));
  generate_->setToolTip(tr("A new rows × columns mesh over the region (its bends are lost)"));
  reset_ = new QPushButton(theme::icon("reset-mesh"), tr("Reset"));
  reset_->setToolTip(tr("Undo every bend: the destination mesh back on the source mesh"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(generate_);
  buttons->addWidget(reset_);
  mf->addRow(tr("Rows × cols"), size_row);
  mf->addRow(tr("Warp"), method_);
  mf->addRow(tr("Falloff"), falloff_);
  mf->addRow(buttons);
  return mesh_box_;
}

// Every control's change becomes an undoable edit of the selected region
// (none while refresh() sets the controls from the document).
void ControlBox::connect_edits() {
  auto edit = [this](const QString& text, MergeKey key, auto change) {
    if (!refreshing_) doc_->edit_selected(text, change, key);
  };
  connect(scale_, &QDoubleSpinBox::valueChanged, this, [=](double v) {
    edit(tr("Fabric scale"), MergeKey::kScale, [v](RegionSpec& r) { r.placement.px_per_cm = v; });
  });
  connect(rotation_, &QDoubleSpinBox::valueChanged, this, [=](double v) {
    edit(tr("Fabric rotation"), MergeKey::kRotation,
         [v](RegionSpec& r) { r.placement.rotation_deg = v; });
  });
  connect(offset_x_, &QDoubleSpinBox::valueChanged, this, [=](double v) {
    edit(tr("Fabric offset"), MergeKey::kOffset,
         [v](RegionSpec& r) { r.placement.offset_cm.x = v; });
  });
  connect(offset_y_, &QDoubleSpinBox::valueChanged, this, [=](double v) {
    edit(tr("Fabric offset"), MergeKey::kOffset,
         [v](RegionSpec& r) { r.placement.offset_cm.y = v; });
  });
  connect(mode_, &QComboBox::currentIndexChanged, this, [=, this](int) {
    const auto mode = static_cast<ShadingMode>(mode_->currentData().toInt());
    edit(tr("Shading mode"), MergeKey::kNone, [mode](RegionSpec& r) { r.shading.mode = mode; });
  });
  connect(strength_, &QDoubleSpinBox::valueChanged, this, [=](double v) {
    edit(tr("Shading strength"), MergeKey::kStrength,
         [v](RegionSpec& r) { r.shading.strength = static_cast<float>(v); });
  });
  connect(gloss_, &QDoubleSpinBox::valueChanged, this, [=](double v) {
    edit(tr("Gloss"), MergeKey::kGloss,
         [v](RegionSpec& r) { r.shading.gloss = static_cast<float>(v); });
  });
  connect(feather_, &QDoubleSpinBox::valueChanged, this, [=](double v) {
    edit(tr("Feather"), MergeKey::kFeather,
         [v](RegionSpec& r) { r.feather_px = static_cast<float>(v); });
  });
  connect(method_, &QComboBox::currentIndexChanged, this, [=, this](int) {
    const auto m = static_cast<WarpMethod>(method_->currentData().toInt());
    edit(tr("Warp method"), MergeKey::kNone, [m](RegionSpec& r) { r.method = m; });
  });
  connect(name_, &QLineEdit::editingFinished, this, [=, this] {
    const std::string name = name_->text().toStdString();
    edit(tr("Rename region"), MergeKey::kNone, [name](RegionSpec& r) { r.name = name; });
  });
  connect(delete_region_, &QPushButton::clicked, this, [this] {
    if (doc_->selected() < 0) return;
    MappingDocument after = doc_->doc();
    after.regions.erase(after.regions.begin() + doc_->selected());
    doc_->edit(after, tr("Delete region"), MergeKey::kNone, -1);
  });
  connect(regions_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (!refreshing_) doc_->select(row);
  });
  connect(generate_, &QPushButton::clicked, this, &ControlBox::generate_mesh);
  connect(reset_, &QPushButton::clicked, this, &ControlBox::reset_mesh);
  connect(falloff_, &QDoubleSpinBox::valueChanged, this,
          [this](double v) { emit falloff_changed(static_cast<float>(v)); });
}

void ControlBox::set_mesh_size(int rows, int cols) {
  rows_->setValue(rows);
  cols_->setValue(cols);
}

void ControlBox::generate_mesh() {
  const int rows = rows_->value(), cols = cols_->value();
  doc_->edit_selected(tr("Generate %1 × %2 mesh").arg(rows).arg(cols),
                      [=](RegionSpec& r) { regenerate_mesh(r, rows, cols); });
}

void ControlBox::reset_mesh() {
  doc_->edit_selected(tr("Reset mesh"), [](RegionSpec& r) { r.dest_mesh = r.source_mesh; });
}

void ControlBox::refresh_regions() {
  const MappingDocument& d = doc_->doc();
  regions_->clear();
  for (const RegionSpec& r : d.regions) {
    auto* item = new QListWidgetItem(QString::fromStdString(r.name.empty() ? "(unnamed)" : r.name));
    QPixmap swatch(14, 14);
    if (r.color) {
      swatch.fill(QColor((*r.color)[2], (*r.color)[1], (*r.color)[0]));
    } else {
      swatch.fill(theme::kAccent);
    }
    item->setIcon(QIcon(swatch));
    item->setToolTip(r.color ? tr("solid colour")
                             : tr("fabric '%1'").arg(QString::fromStdString(r.fabric_id)));
    regions_->addItem(item);
  }
  regions_->setCurrentRow(doc_->selected());
}

void ControlBox::refresh() {
  refreshing_ = true;
  refresh_regions();
  const RegionSpec* r = doc_->selected_region();
  for (QWidget* w : std::initializer_list<QWidget*>{placement_box_, shading_box_, mesh_box_, name_,
                                                    delete_region_}) {
    w->setEnabled(r != nullptr);
  }
  if (r) {
    name_->setText(QString::fromStdString(r->name));
    scale_->setValue(r->placement.px_per_cm);
    rotation_->setValue(std::remainder(r->placement.rotation_deg, 360.0));
    offset_x_->setValue(r->placement.offset_cm.x);
    offset_y_->setValue(r->placement.offset_cm.y);
    mode_->setCurrentIndex(mode_->findData(static_cast<int>(r->shading.mode)));
    strength_->setValue(r->shading.strength);
    gloss_->setValue(r->shading.gloss);
    feather_->setValue(r->feather_px);
    method_->setCurrentIndex(method_->findData(static_cast<int>(r->method)));
    rows_->setValue(r->dest_mesh.rows);
    cols_->setValue(r->dest_mesh.cols);
  }
  refreshing_ = false;
}

}  // namespace toile::studio
