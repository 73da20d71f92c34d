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
#include "toile/pattern/cloth_format.hpp"
#include "toile/pattern/pattern_file.hpp"
#include "toile/pattern/pattern_json.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace fs = std::filesystem;

namespace toile::studio {
namespace {

// Landmarks a pin or a piece's start binds to (find_landmarks names them).
const char* const kLandmarks[] = {
    "neck_left",         "neck_right",         "shoulder_left", "shoulder_right",
    "mid_shoulder_left", "mid_shoulder_right", "bust_front",    "bust_back",
    "waist_front",       "waist_back",         "waist_left",    "waist_right",
    "hips_front",        "hips_back",          "hips_left",     "hips_right"};

}  // namespace

PatternWorkspace::PatternWorkspace(QWidget* parent) : QWidget(parent) {
  garment_.name = "garment";
  build_ui();
  refresh_lists();
}

void PatternWorkspace::build_ui() {
  canvas_ = new PatternCanvas(&garment_);
  connect(canvas_, &PatternCanvas::edited, this, &PatternWorkspace::refresh_lists);
  connect(canvas_, &PatternCanvas::selection_changed, this, &PatternWorkspace::show_piece);
  connect(canvas_, &PatternCanvas::message, this, &PatternWorkspace::status);

  auto* bar = new QToolBar;
  bar->setIconSize(QSize(18, 18));
  auto file_button = [&](const QString& icon, const QString& text, auto slot) {
    QAction* a = bar->addAction(icon.isEmpty() ? QIcon() : theme::icon(icon), text);
    connect(a, &QAction::triggered, this, slot);
    if (auto* b = qobject_cast<QToolButton*>(bar->widgetForAction(a)))
      b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    return a;
  };
  file_button("new", tr("New"), [this] { set_garment(Garment{"garment", {}, {}, {}, {}}); });
  file_button("open", tr("Open…"), [this] {
    const QString f = QFileDialog::getOpenFileName(
        this, tr("Open pattern"), {}, tr("Patterns (*.cloth *.json);;GarmentCode (*.json)"));
    if (!f.isEmpty()) open_file(f.toStdString());
  });
  file_button("save", tr("Save…"), [this] {
    QString f = QFileDialog::getSaveFileName(this, tr("Save pattern"), {},
                                             tr(".cloth (*.cloth);;Pattern JSON (*.json)"));
    if (f.isEmpty()) return;
    if (!f.endsWith(".cloth") && !f.endsWith(".json")) f += ".cloth";
    save_file(f.toStdString());
  });
  bar->addSeparator();
  auto* tools = new QActionGroup(this);
  const std::tuple<PatternTool, QString, QString, QString> tool_list[] = {
      {PatternTool::kSelect, "select", tr("Move"), "V"},
      {PatternTool::kDraw, "region", tr("Draw piece"), "D"},
      {PatternTool::kSew, "mesh", tr("Sew"), "S"},
      {PatternTool::kPin, "snap", tr("Pin"), "P"}};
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
    std::optional<GarmentTexture> texture;
    for (const Piece& p : garment_.pieces)
      if (!texture) texture = texture_of(p.name);
    emit drape_requested(garment_, texture);
  });
  bar->addWidget(drape);

  // The side panel: pieces, seams, pins.
  auto* panel = new QWidget;
  panel->setObjectName("workspace-panel");
  panel->setFixedWidth(300);
  auto* side = new QVBoxLayout(panel);
  side->setContentsMargins(10, 10, 10, 10);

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
  connect(name_, &QLineEdit::editingFinished, this, [this] {
    Piece* p = current();
    const std::string name = piece_name(name_->text().trimmed().toStdString());
    if (!p || name.empty() || name == p->name) return;
    if (garment_.find_piece(name)) {
      emit error(tr("Rename"), tr("A piece is already called %1").arg(name_->text()));
      return;
    }
    // Seams and pins name the piece: they follow it.
    for (Seam& s : garment_.seams)
      for (SeamSide* sd : {&s.a, &s.b})
        if (sd->piece == p->name) sd->piece = name;
    for (ConstraintPoint& c : garment_.constraints)
      if (c.piece == p->name) c.piece = name;
    if (auto t = textures_.extract(p->name)) {
      t.key() = name;
      textures_.insert(std::move(t));
    }
    p->name = name;
    refresh_lists();
  });
  form->addRow(tr("Name"), name_);
  side_ = new QComboBox;
  side_->addItems({tr("Front"), tr("Back")});
  connect(side_, &QComboBox::activated, this, [this](int i) {
    if (Piece* p = current()) {
      p->side = i == 0 ? PieceSide::kFront : PieceSide::kBack;
      if (p->arrangement) p->arrangement->side = p->side;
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
      canvas_->update();
    }
  });
  form->addRow(tr("Grain"), grain_);
  start_ = new QComboBox;
  start_->addItem(tr("automatic"));
  for (const char* l : kLandmarks) start_->addItem(l);
  connect(start_, &QComboBox::activated, this, [this](int i) {
    Piece* p = current();
    if (!p) return;
    if (i == 0) {
      p->arrangement.reset();
    } else {
      Arrangement a = p->arrangement.value_or(Arrangement{});
      a.landmark = start_->itemText(i).toStdString();
      a.side = p->side;
      p->arrangement = a;
    }
  });
  form->addRow(tr("Starts near"), start_);
  pl->addLayout(form);
  auto* row = new QHBoxLayout;
  auto* mirror = new QPushButton(tr("Mirror"));
  connect(mirror, &QPushButton::clicked, this, [this] {
    if (canvas_->selected() < 0) return;
    mirror_piece(garment_, canvas_->selected());
    refresh_lists();
  });
  auto* duplicate = new QPushButton(tr("Duplicate"));
  connect(duplicate, &QPushButton::clicked, this, [this] {
    if (canvas_->selected() < 0) return;
    const int i = duplicate_piece(garment_, canvas_->selected());
    refresh_lists();
    canvas_->select(i);
  });
  auto* remove = new QPushButton(tr("Delete"));
  connect(remove, &QPushButton::clicked, this, [this] {
    if (canvas_->selected() < 0) return;
    textures_.erase(garment_.pieces[static_cast<std::size_t>(canvas_->selected())].name);
    remove_piece(garment_, canvas_->selected());
    canvas_->select(-1);
    refresh_lists();
  });
  for (QPushButton* b : {mirror, duplicate, remove}) row->addWidget(b);
  pl->addLayout(row);
  side->addWidget(pieces_group);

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
  connect(unsew, &QPushButton::clicked, this, [this] {
    const int i = seams_->currentRow();
    if (i < 0 || i >= static_cast<int>(garment_.seams.size())) return;
    garment_.seams.erase(garment_.seams.begin() + i);
    refresh_lists();
  });
  seam_row->addWidget(reverse);
  seam_row->addWidget(unsew);
  sl->addLayout(seam_row);
  side->addWidget(seams_group);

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
      refresh_lists();
    }
  });
  pin_form->addRow(clear_pins);
  side->addWidget(pins_group);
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

Piece* PatternWorkspace::current() {
  const int i = canvas_->selected();
  if (i < 0 || i >= static_cast<int>(garment_.pieces.size())) return nullptr;
  return &garment_.pieces[static_cast<std::size_t>(i)];
}

void PatternWorkspace::set_tool(PatternTool tool) {
  canvas_->set_tool(tool);
  tool_buttons_.at(tool)->setChecked(true);
}

void PatternWorkspace::set_grid_cm(double spacing) {
  grid_->setValue(spacing);
}

void PatternWorkspace::set_garment(Garment garment) {
  garment_ = std::move(garment);
  lay_out_pieces(garment_);
  textures_.clear();
  canvas_->select(-1);
  refresh_lists();
  canvas_->fit();
}

void PatternWorkspace::refresh_lists() {
  refreshing_ = true;
  pieces_->clear();
  for (const Piece& p : garment_.pieces) {
    pieces_->addItem(QString("%1  ·  %2%3")
                         .arg(QString::fromStdString(p.name))
                         .arg(p.side == PieceSide::kFront ? tr("front") : tr("back"))
                         .arg(textures_.count(p.name) ? tr("  ·  photo fabric") : QString()));
  }
  pieces_->setCurrentRow(canvas_->selected());
  const int seam_row = seams_->currentRow();
  seams_->clear();
  for (const Seam& s : garment_.seams) {
    QString text = QString("%1 → %2").arg(QString::fromStdString(s.a.piece),
                                          QString::fromStdString(s.b.piece));
    try {
      const SeamCheck c = check_seam(garment_, s);
      const bool bad = c.mismatch_cm() > kSeamMismatchCm;
      text += QString("   %1 / %2 cm%3%4")
                  .arg(c.length_a_cm, 0, 'f', 1)
                  .arg(c.length_b_cm, 0, 'f', 1)
                  .arg(s.same_direction ? tr(" · same way") : QString())
                  .arg(bad ? tr("  ⚠ mismatch") : QString());
      auto* item = new QListWidgetItem(text);
      item->setToolTip(QString::fromStdString(s.name));
      if (bad) item->setForeground(theme::kError);
      seams_->addItem(item);
    } catch (const InputError&) {
      seams_->addItem(text + tr("   ⚠ invalid"));
    }
  }
  seams_->setCurrentRow(std::min(seam_row, seams_->count() - 1));
  refreshing_ = false;
  show_piece(canvas_->selected());
  canvas_->update();
}

void PatternWorkspace::show_piece(int index) {
  refreshing_ = true;
  pieces_->setCurrentRow(index);
  const Piece* p = current();
  for (QWidget* w : std::initializer_list<QWidget*>{name_, side_, grain_, start_}) w->setEnabled(p);
  if (p) {
    name_->setText(QString::fromStdString(p->name));
    side_->setCurrentIndex(p->side == PieceSide::kFront ? 0 : 1);
    grain_->setValue(p->grain_deg);
    const int i =
        p->arrangement ? start_->findText(QString::fromStdString(p->arrangement->landmark)) : 0;
    start_->setCurrentIndex(std::max(0, i));
  } else {
    name_->clear();
  }
  refreshing_ = false;
}

void PatternWorkspace::reverse_seam(int index) {
  if (index < 0 || index >= static_cast<int>(garment_.seams.size())) return;
  garment_.seams[static_cast<std::size_t>(index)].same_direction ^= true;
  refresh_lists();
  seams_->setCurrentRow(index);
}

void PatternWorkspace::add_piece(Piece piece, std::optional<GarmentTexture> texture) {
  piece.name = piece_name(piece.name);
  if (garment_.find_piece(piece.name)) piece.name = unused_piece_name(garment_, piece.name);
  if (texture) textures_[piece.name] = std::move(*texture);
  garment_.pieces.push_back(std::move(piece));
  refresh_lists();
  canvas_->select(static_cast<int>(garment_.pieces.size()) - 1);
  canvas_->fit();
}

std::optional<GarmentTexture> PatternWorkspace::texture_of(const std::string& piece) const {
  const auto it = textures_.find(piece);
  if (it == textures_.end()) return std::nullopt;
  return it->second;
}

// ---- files ---------------------------------------------------------------------

bool PatternWorkspace::open_file(const fs::path& file) {
  try {
    PatternFile loaded = load_pattern_file(file);
    if (loaded.cloth) set_grid_cm(loaded.cloth->grid_cm);
    Garment g = std::move(loaded.pattern.garments.at(0));
    if (g.name.empty()) g.name = file.stem().string();
    set_garment(std::move(g));
    emit status(tr("Opened %1").arg(QString::fromStdString(file.string())));
    return true;
  } catch (const std::exception& e) {
    emit error(tr("Open pattern"), QString::fromUtf8(e.what()));
    return false;
  }
}

bool PatternWorkspace::open(const std::string& file_or_sample) {
  for (const std::string& n : sample_garment_names()) {
    if (n != file_or_sample) continue;
    set_garment(make_sample_garment(n));
    return true;
  }
  return open_file(file_or_sample);
}

bool PatternWorkspace::save_file(const fs::path& file) {
  try {
    if (file.extension() == ".cloth") {
      ClothFile f;
      f.grid_cm = canvas_->grid_cm();
      f.garments.push_back(garment_to_cloth(garment_, f.grid_cm));
      for (const ClothPiece& p : f.garments.back().pieces) {
        f.workspace_width = std::max(f.workspace_width, p.width);
        f.workspace_height = std::max(f.workspace_height, p.height);
      }
      save_cloth(f, file);
    } else {
      save_pattern_json(Pattern{{garment_}}, file);
    }
    emit status(tr("Saved %1").arg(QString::fromStdString(file.string())));
    return true;
  } catch (const std::exception& e) {
    emit error(tr("Save pattern"), QString::fromUtf8(e.what()));
    return false;
  }
}

}  // namespace toile::studio
