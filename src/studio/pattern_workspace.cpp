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

// Undo merge ids.
constexpr int kGrainMerge = 1, kArrangementMerge = 2;

bool same_textures(const std::map<std::string, GarmentTexture>& a,
                   const std::map<std::string, GarmentTexture>& b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](const auto& x, const auto& y) {
           return x.first == y.first && x.second.bgr.data == y.second.bgr.data &&
                  x.second.width_cm == y.second.width_cm &&
                  x.second.height_cm == y.second.height_cm;
         });
}

}  // namespace

// One edit: the workspace's state before and after.
class PatternWorkspace::EditCommand : public QUndoCommand {
 public:
  EditCommand(PatternWorkspace* ws, State before, State after, const QString& text, int merge)
      : QUndoCommand(text),
        ws_(ws),
        before_(std::move(before)),
        after_(std::move(after)),
        merge_(merge) {}
  void undo() override { ws_->restore(before_); }
  void redo() override {
    // Pushed after the edit was made: the first redo has nothing to do.
    if (first_) {
      first_ = false;
      return;
    }
    ws_->restore(after_);
  }
  int id() const override { return merge_; }
  bool mergeWith(const QUndoCommand* other) override {
    if (other->id() != id()) return false;
    after_ = static_cast<const EditCommand*>(other)->after_;
    return true;
  }

 private:
  PatternWorkspace* ws_;
  State before_, after_;
  int merge_;
  bool first_ = true;
};

PatternWorkspace::PatternWorkspace(QWidget* parent) : QWidget(parent) {
  garment_.name = "garment";
  committed_.garment = garment_;
  build_ui();
  refresh_lists();
}

void PatternWorkspace::commit(const QString& what, int merge) {
  if (garment_ == committed_.garment && same_textures(textures_, committed_.textures) &&
      piece_fabrics_ == committed_.fabrics)
    return;
  State now{garment_, textures_, piece_fabrics_};
  undo_.push(new EditCommand(this, std::move(committed_), now, what, merge));
  committed_ = std::move(now);
}

void PatternWorkspace::restore(const State& state) {
  garment_ = state.garment;
  textures_ = state.textures;
  piece_fabrics_ = state.fabrics;
  committed_ = state;
  if (canvas_->selected() >= static_cast<int>(garment_.pieces.size())) canvas_->select(-1);
  refresh_lists();
}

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
  piece_fabrics_.clear();
  undo_.clear();
  committed_ = State{garment_, textures_, piece_fabrics_};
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
                         .arg(textures_.count(p.name) ? tr("  ·  photo fabric") : QString()) +
                     (piece_fabrics_.count(p.name)
                          ? "  ·  " + QString::fromStdString(piece_fabrics_.at(p.name))
                          : QString()));
  }
  pieces_->setCurrentRow(canvas_->selected());
  const int seam_row = seams_->currentRow();
  seams_->clear();
  for (const Seam& s : garment_.seams) {
    QString text = QString("%1 → %2").arg(QString::fromStdString(s.a.piece),
                                          QString::fromStdString(s.b.piece));
    try {
      const SeamCheck c = check_seam(garment_, s);
      const bool bad = seam_refused(c);
      const std::string fit = seam_fit(c);
      text += QString("   %1 / %2 cm%3%4")
                  .arg(c.length_a_cm, 0, 'f', 1)
                  .arg(c.length_b_cm, 0, 'f', 1)
                  .arg(s.same_direction ? tr(" · same way") : QString())
                  .arg(fit.empty() ? QString() : "  " + QString::fromStdString(fit));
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
  // An automatic start has no offset or wrap of its own.
  for (QWidget* w : std::initializer_list<QWidget*>{offset_[0], offset_[1], offset_[2], wrap_})
    w->setEnabled(p && p->arrangement);
  if (p) {
    name_->setText(QString::fromStdString(p->name));
    side_->setCurrentIndex(p->side == PieceSide::kFront ? 0 : 1);
    grain_->setValue(p->grain_deg);
    const int i =
        p->arrangement ? start_->findText(QString::fromStdString(p->arrangement->landmark)) : 0;
    start_->setCurrentIndex(std::max(0, i));
    const Arrangement a = p->arrangement.value_or(Arrangement{});
    for (int k = 0; k < 3; ++k) offset_[static_cast<std::size_t>(k)]->setValue(a.offset_cm[k]);
    wrap_->setValue(a.wrap_radius_cm);
  } else {
    name_->clear();
  }
  refreshing_ = false;
}

void PatternWorkspace::reverse_seam(int index) {
  if (index < 0 || index >= static_cast<int>(garment_.seams.size())) return;
  garment_.seams[static_cast<std::size_t>(index)].same_direction ^= true;
  commit(tr("Reverse seam"));
  refresh_lists();
  seams_->setCurrentRow(index);
}

void PatternWorkspace::set_arrangement(const std::string& landmark, const Vec3& offset_cm,
                                       double wrap_radius_cm) {
  Piece* p = current();
  if (!p) return;
  if (landmark.empty()) {
    p->arrangement.reset();
  } else {
    p->arrangement = Arrangement{landmark, p->side, offset_cm, std::max(0.0, wrap_radius_cm)};
  }
  commit(tr("Piece start"), kArrangementMerge);
  show_piece(canvas_->selected());
}

void PatternWorkspace::remove_seam(int index) {
  if (index < 0 || index >= static_cast<int>(garment_.seams.size())) return;
  garment_.seams.erase(garment_.seams.begin() + index);
  commit(tr("Delete seam"));
  refresh_lists();
}

bool PatternWorkspace::rename_selected(const std::string& text) {
  Piece* p = current();
  const std::string name = piece_name(text);
  if (!p || name.empty() || name == p->name) return false;
  if (garment_.find_piece(name)) {
    emit error(tr("Rename"), tr("A piece is already called %1").arg(QString::fromStdString(name)));
    return false;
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
  if (auto f = piece_fabrics_.extract(p->name)) {
    f.key() = name;
    piece_fabrics_.insert(std::move(f));
  }
  p->name = name;
  commit(tr("Rename piece"));
  refresh_lists();
  return true;
}

void PatternWorkspace::add_piece(Piece piece, std::optional<GarmentTexture> texture) {
  piece.name = piece_name(piece.name);
  if (garment_.find_piece(piece.name)) piece.name = unused_piece_name(garment_, piece.name);
  if (texture) textures_[piece.name] = std::move(*texture);
  garment_.pieces.push_back(std::move(piece));
  commit(tr("Piece from photo region"));
  refresh_lists();
  canvas_->select(static_cast<int>(garment_.pieces.size()) - 1);
  canvas_->fit();
}

void PatternWorkspace::set_piece_fabrics(const PieceFabrics& fabrics) {
  piece_fabrics_.clear();
  for (const auto& [piece, fabric] : fabrics)
    if (garment_.find_piece(piece)) piece_fabrics_[piece] = fabric;
  commit(tr("Piece fabric"));
  refresh_lists();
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
    // The pieces' own fabrics, if the studio saved them beside the file.
    PieceFabrics fabrics;
    if (const fs::path side = piece_fabrics_file(file); fs::exists(side))
      fabrics = load_piece_fabrics(side);
    set_garment(std::move(g));
    for (const auto& [piece, fabric] : fabrics)
      if (garment_.find_piece(piece)) piece_fabrics_[piece] = fabric;
    committed_.fabrics = piece_fabrics_;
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
    // The pieces' own fabrics beside it; none: no side file (an old one goes).
    const fs::path side = piece_fabrics_file(file);
    if (!piece_fabrics_.empty()) {
      save_piece_fabrics(side, piece_fabrics_);
    } else if (fs::exists(side)) {
      fs::remove(side);
    }
    emit status(tr("Saved %1").arg(QString::fromStdString(file.string())));
    return true;
  } catch (const std::exception& e) {
    emit error(tr("Save pattern"), QString::fromUtf8(e.what()));
    return false;
  }
}

}  // namespace toile::studio
