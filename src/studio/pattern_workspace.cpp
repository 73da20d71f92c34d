#include "studio/pattern_workspace.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QListWidget>
#include <QToolButton>

#include "studio/pattern_edits.hpp"
#include "studio/qt_types.hpp"
#include "studio/theme.hpp"
#include "toile/error.hpp"
#include "toile/pattern/cloth_format.hpp"
#include "toile/pattern/dxf_aama.hpp"
#include "toile/pattern/pattern_file.hpp"
#include "toile/pattern/pattern_json.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace fs = std::filesystem;

namespace toile::studio {
namespace {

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
      const bool bad = c.beyond_gather();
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
    loaded.keep_size({}, file.string());  // a graded pattern's sample size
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
    emit status(tr("Opened %1").arg(to_qstring(file)));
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
    } else if (std::string ext = file.extension().string(); ext == ".dxf" || ext == ".DXF") {
      // For CAD: what DXF-AAMA cannot hold (seams, placement) is said.
      std::vector<std::string> dropped;
      save_dxf_aama({garment_}, file, &dropped);
      QString left;
      for (const std::string& d : dropped) left += (left.isEmpty() ? "" : ", ") + to_qstring(d);
      emit status(left.isEmpty()
                      ? tr("Saved %1").arg(to_qstring(file))
                      : tr("Saved %1 (DXF-AAMA holds no %2)").arg(to_qstring(file), left));
      return true;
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
    emit status(tr("Saved %1").arg(to_qstring(file)));
    return true;
  } catch (const std::exception& e) {
    emit error(tr("Save pattern"), QString::fromUtf8(e.what()));
    return false;
  }
}

}  // namespace toile::studio
