// PatternWorkspace's widgets (pattern_workspace.hpp): the toolbar of the
// pattern tools and the side panel's pieces, seams and pins groups.
#include "studio/pattern_workspace.hpp"

#include <QActionGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include "studio/pattern_edits.hpp"
#include "studio/theme.hpp"
#include "toile/error.hpp"

namespace toile::studio {

namespace {

// Landmarks a pin or a piece's start binds to (find_landmarks names them).
const char* const kLandmarks[] = {
    "neck_left",         "neck_right",         "shoulder_left", "shoulder_right",
    "mid_shoulder_left", "mid_shoulder_right", "bust_front",    "bust_back",
    "waist_front",       "waist_back",         "waist_left",    "waist_right",
    "hips_front",        "hips_back",          "hips_left",     "hips_right"};

}  // namespace

void PatternWorkspace::build_ui() {
  canvas_ = new PatternCanvas(&garment_);
  connect(canvas_, &PatternCanvas::edited, this, [this](const QString& what) {
    commit(what);
    refresh_lists();
  });
  connect(canvas_, &PatternCanvas::selection_changed, this, &PatternWorkspace::show_piece);
  connect(canvas_, &PatternCanvas::message, this, &PatternWorkspace::status);

  QToolBar* bar = build_toolbar();

  // The side panel: pieces, seams, pins.
  auto* panel = new QWidget;
  panel->setObjectName("workspace-panel");
  panel->setFixedWidth(300);
  auto* side = new QVBoxLayout(panel);
  side->setContentsMargins(10, 10, 10, 10);

  side->addWidget(build_pieces_group());

  side->addWidget(build_seams_group());

  side->addWidget(build_pins_group());
  side->addStretch(1);

  auto* left = new QVBoxLayout;
  left->setContentsMargins(0, 0, 0, 0);
  left->setSpacing(0);
  left->addWidget(bar);
  left->addWidget(canvas_, 1);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addLayout(left, 1);
  layout->addWidget(panel);
}

QToolBar* PatternWorkspace::build_toolbar() {
  auto* bar = new QToolBar;
  bar->setIconSize(QSize(18, 18));
  auto file_button = [&](const QString& icon, const QString& text, auto slot) {
    QAction* a = bar->addAction(icon.isEmpty() ? QIcon() : theme::icon(icon), text);
    connect(a, &QAction::triggered, this, slot);
    if (auto* b = qobject_cast<QToolButton*>(bar->widgetForAction(a)))
      b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    return a;
  };
  file_button("new", tr("New"), [this] {
    Garment blank;
    blank.name = "garment";
    set_garment(blank);
  });
  file_button("open", tr("Open…"), [this] {
    const QString f = QFileDialog::getOpenFileName(
        this, tr("Open pattern"), {},
        tr("Patterns (*.cloth *.json *.dxf *.DXF *.svg);;GarmentCode (*.json);;"
           "DXF-AAMA/ASTM (*.dxf *.DXF);;FreeSewing (*_parts.json *.svg)"));
    if (!f.isEmpty()) open_file(f.toStdString());
  });
  file_button("save", tr("Save…"), [this] {
    QString f = QFileDialog::getSaveFileName(
        this, tr("Save pattern"), {},
        tr(".cloth (*.cloth);;Pattern JSON (*.json);;DXF-AAMA, for CAD (*.dxf)"));
    if (f.isEmpty()) return;
    if (!f.endsWith(".cloth") && !f.endsWith(".json") && !f.endsWith(".dxf", Qt::CaseInsensitive))
      f += ".cloth";
    save_file(f.toStdString());
  });
  bar->addSeparator();
  auto* tools = new QActionGroup(this);
  const std::tuple<PatternTool, QString, QString, QString> tool_list[] = {
      {PatternTool::kSelect, "select", tr("Move"), "V"},
      {PatternTool::kDraw, "region", tr("Draw piece"), "D"},
      {PatternTool::kSew, "mesh", tr("Sew"), "S"},
      {PatternTool::kPin, "snap", tr("Pin"), "P"},
      {PatternTool::kCurve, "mesh", tr("Curve"), "C"}};
  for (const auto& [t, icon, text, key] : tool_list) {
    QAction* a = bar->addAction(theme::icon(icon), text);
    a->setCheckable(true);
    a->setShortcut(QKeySequence(key));
    a->setChecked(t == PatternTool::kSelect);
    tools->addAction(a);
    connect(a, &QAction::triggered, this, [this, t = t] { set_tool(t); });
    auto* b = qobject_cast<QToolButton*>(bar->widgetForAction(a));
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    tool_buttons_[t] = b;
  }
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" Grid ")));
  grid_ = new QDoubleSpinBox;
  grid_->setRange(0.5, 20.0);
  grid_->setSingleStep(0.5);
  grid_->setSuffix(" cm");
  grid_->setValue(canvas_->grid_cm());
  connect(grid_, &QDoubleSpinBox::valueChanged, this,
          [this](double v) { canvas_->set_grid_cm(v); });
  bar->addWidget(grid_);
  file_button("fit", tr("Fit"), [this] { canvas_->fit(); });
  auto* spacer = new QWidget;
  spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  bar->addWidget(spacer);
  file_button("region", tr("Piece from photo region"), [this] { emit photo_piece_requested(); });
  file_button("mesh", tr("…by two points"), [this] { emit photo_piece_measure_requested(); })
      ->setToolTip(tr("Piece from photo region, its scale from two clicks on the photo and "
                      "their real distance"));
  auto* drape = new QPushButton(theme::icon("fitting"), tr("Drape"));
  drape->setObjectName("accent");
  drape->setToolTip(tr("Sew and drape this garment in the 3D fitting workspace"));
  connect(drape, &QPushButton::clicked, this, [this] {
    try {
      validate_garment(garment_, 1e9);  // structure only: the drape checks the seams' lengths
    } catch (const InputError& e) {
      emit error(tr("Drape"), QString::fromUtf8(e.what()));
      return;
    }
    emit drape_requested(garment_, textures_, piece_fabrics_);
  });
  bar->addWidget(drape);
  return bar;
}

QGroupBox* PatternWorkspace::build_pieces_group() {
  auto* pieces_group = new QGroupBox(tr("Pieces"));
  auto* pl = new QVBoxLayout(pieces_group);
  pieces_ = new QListWidget;
  pieces_->setMaximumHeight(130);
  connect(pieces_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (!refreshing_) canvas_->select(row);
  });
  pl->addWidget(pieces_);
  auto* form = new QFormLayout;
  name_ = new QLineEdit;
  connect(name_, &QLineEdit::editingFinished, this,
          [this] { rename_selected(name_->text().trimmed().toStdString()); });
  form->addRow(tr("Name"), name_);
  side_ = new QComboBox;
  side_->addItems({tr("Front"), tr("Back")});
  connect(side_, &QComboBox::activated, this, [this](int i) {
    if (Piece* p = current()) {
      p->side = i == 0 ? PieceSide::kFront : PieceSide::kBack;
      if (p->arrangement) p->arrangement->side = p->side;
      commit(tr("Piece side"));
      refresh_lists();
    }
  });
  form->addRow(tr("Side"), side_);
  grain_ = new QDoubleSpinBox;
  grain_->setRange(-180, 180);
  grain_->setSuffix("°");
  connect(grain_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    if (Piece* p = current(); p && !refreshing_) {
      p->grain_deg = v;
      commit(tr("Grain"), kGrainMerge);
      canvas_->update();
    }
  });
  form->addRow(tr("Grain"), grain_);
  start_ = new QComboBox;
  start_->setObjectName("piece-start");
  start_->addItem(tr("automatic"));
  for (const char* l : kLandmarks) start_->addItem(l);
  // Any change of the start (landmark, offset, wrap) sets it whole.
  const auto arrangement_edited = [this] {
    if (refreshing_ || !current()) return;
    const int i = start_->currentIndex();
    set_arrangement(i == 0 ? std::string() : start_->itemText(i).toStdString(),
                    Vec3(offset_[0]->value(), offset_[1]->value(), offset_[2]->value()),
                    wrap_->value());
  };
  connect(start_, &QComboBox::activated, this, arrangement_edited);
  form->addRow(tr("Starts near"), start_);
  auto* offsets = new QHBoxLayout;
  const char* const axes[] = {"x", "y", "z"};
  for (std::size_t k = 0; k < 3; ++k) {
    offset_[k] = new QDoubleSpinBox;
    offset_[k]->setObjectName(QString("offset-") + axes[k]);
    offset_[k]->setRange(-100, 100);
    offset_[k]->setDecimals(1);
    offset_[k]->setPrefix(QString(axes[k]) + " ");
    offset_[k]->setToolTip(
        tr("Shift from the landmark (cm): x to the body's left, y up, z forward"));
    connect(offset_[k], &QDoubleSpinBox::valueChanged, this, arrangement_edited);
    offsets->addWidget(offset_[k]);
  }
  form->addRow(tr("Offset cm"), offsets);
  wrap_ = new QDoubleSpinBox;
  wrap_->setObjectName("wrap-radius");
  wrap_->setRange(0, 100);
  wrap_->setDecimals(1);
  wrap_->setSuffix(" cm");
  wrap_->setSpecialValueText(tr("flat"));
  wrap_->setToolTip(tr("Starts wrapped round a vertical cylinder of this radius"));
  connect(wrap_, &QDoubleSpinBox::valueChanged, this, arrangement_edited);
  form->addRow(tr("Wrap radius"), wrap_);
  pl->addLayout(form);
  auto* row = new QHBoxLayout;
  auto* mirror = new QPushButton(tr("Mirror"));
  mirror->setObjectName("mirror-piece");
  connect(mirror, &QPushButton::clicked, this, [this] {
    if (canvas_->selected() < 0) return;
    mirror_piece(garment_, canvas_->selected());
    commit(tr("Mirror piece"));
    refresh_lists();
  });
  auto* duplicate = new QPushButton(tr("Duplicate"));
  duplicate->setObjectName("duplicate-piece");
  connect(duplicate, &QPushButton::clicked, this, [this] {
    if (canvas_->selected() < 0) return;
    const int i = duplicate_piece(garment_, canvas_->selected());
    commit(tr("Duplicate piece"));
    refresh_lists();
    canvas_->select(i);
  });
  auto* remove = new QPushButton(tr("Delete"));
  connect(remove, &QPushButton::clicked, this, [this] {
    if (canvas_->selected() < 0) return;
    textures_.erase(garment_.pieces[static_cast<std::size_t>(canvas_->selected())].name);
    piece_fabrics_.erase(garment_.pieces[static_cast<std::size_t>(canvas_->selected())].name);
    remove_piece(garment_, canvas_->selected());
    commit(tr("Delete piece"));
    canvas_->select(-1);
    refresh_lists();
  });
  for (QPushButton* b : {mirror, duplicate, remove}) row->addWidget(b);
  pl->addLayout(row);
  return pieces_group;
}

QGroupBox* PatternWorkspace::build_seams_group() {
  auto* seams_group = new QGroupBox(tr("Seams"));
  auto* sl = new QVBoxLayout(seams_group);
  seams_ = new QListWidget;
  seams_->setMinimumHeight(120);
  seams_->setWordWrap(true);
  seams_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  sl->addWidget(seams_);
  auto* seam_row = new QHBoxLayout;
  auto* reverse = new QPushButton(tr("Reverse"));
  reverse->setToolTip(tr("Sew the second side the other way round"));
  connect(reverse, &QPushButton::clicked, this, [this] { reverse_seam(seams_->currentRow()); });
  auto* unsew = new QPushButton(tr("Delete"));
  connect(unsew, &QPushButton::clicked, this, [this] { remove_seam(seams_->currentRow()); });
  seam_row->addWidget(reverse);
  seam_row->addWidget(unsew);
  sl->addLayout(seam_row);
  return seams_group;
}

QGroupBox* PatternWorkspace::build_pins_group() {
  auto* pins_group = new QGroupBox(tr("Pins"));
  auto* pin_form = new QFormLayout(pins_group);
  pin_landmark_ = new QComboBox;
  for (const char* l : kLandmarks) pin_landmark_->addItem(l);
  pin_landmark_->setCurrentText("waist_front");
  connect(pin_landmark_, &QComboBox::currentTextChanged, this,
          [this](const QString& l) { canvas_->set_pin_landmark(l.toStdString()); });
  pin_form->addRow(tr("Landmark"), pin_landmark_);
  auto* clear_pins = new QPushButton(tr("Remove the selected piece's pins"));
  connect(clear_pins, &QPushButton::clicked, this, [this] {
    if (Piece* p = current()) {
      std::erase_if(garment_.constraints,
                    [&](const ConstraintPoint& c) { return c.piece == p->name; });
      commit(tr("Remove pins"));
      refresh_lists();
    }
  });
  pin_form->addRow(clear_pins);
  return pins_group;
}

}  // namespace toile::studio
