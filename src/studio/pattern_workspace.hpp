#pragma once
// The pattern workspace (issue 7): the drawing board (PatternCanvas) with
// its tools, the pieces (name, side, grain, where each starts around the
// body, mirror, duplicate, delete), the seams (with their lengths, flagged
// when they differ, reversed with one click), pins bound to landmarks, and
// the pattern files: .cloth and pattern JSON open and save, GarmentCode
// JSON import. Drape hands the garment to the 3D workspace. Every edit is
// one step of the workspace's undo stack holding the garment (and the
// fabrics its pieces wear) before and after, so undo restores it exactly.
// The pieces' own fabric presets are saved beside the pattern file
// (PATTERN.fabrics.json, docs/formats/studio-piece-fabrics.md).

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <QUndoStack>
#include <QWidget>

#include "studio/fitting_workspace.hpp"
#include "studio/pattern_canvas.hpp"
#include "toile/pattern/garment.hpp"

class QComboBox;
class QGroupBox;
class QToolBar;
class QDoubleSpinBox;
class QLineEdit;
class QListWidget;
class QToolButton;

namespace toile::studio {

class PatternWorkspace : public QWidget {
  Q_OBJECT

 public:
  explicit PatternWorkspace(QWidget* parent = nullptr);

  PatternCanvas* canvas() { return canvas_; }
  const Garment& garment() const { return garment_; }
  /// Replaces the garment (a new one, or one opened); the board is fitted to it.
  void set_garment(Garment garment);
  void set_tool(PatternTool tool);
  void set_grid_cm(double spacing);

  /// Opens a .cloth or .json pattern (load_pattern_file: GarmentCode JSON is
  /// told from Toile's by its content); the first garment. Errors are shown.
  bool open_file(const std::filesystem::path& file);
  /// A built-in sample garment by name (sample_garment_names()), or a file as open_file.
  bool open(const std::string& file_or_sample);
  /// Saves as .cloth (at the grid spacing) or pattern JSON, by extension.
  bool save_file(const std::filesystem::path& file);

  /// Adds a piece (from a photo region) that wears `texture` in the 3D view.
  void add_piece(Piece piece, std::optional<GarmentTexture> texture);
  /// The fabric a piece wears in the 3D view, if one was given.
  std::optional<GarmentTexture> texture_of(const std::string& piece) const;
  /// The fabric preset of each piece that has its own (chosen in the 3D
  /// workspace): one undo step, saved beside the pattern file.
  void set_piece_fabrics(const PieceFabrics& fabrics);
  const PieceFabrics& piece_fabrics() const { return piece_fabrics_; }

  void reverse_seam(int index);
  /// Where the selected piece starts around the body: next to `landmark`
  /// (empty: automatic), on its side, shifted by `offset_cm` (body frame:
  /// x to the body's left, y up, z forward) and wrapped round a cylinder of
  /// `wrap_radius_cm` (0: flat). Drape previews it (the 3D workspace shows
  /// the pieces arranged); .cloth saves it.
  void set_arrangement(const std::string& landmark, const Vec3& offset_cm, double wrap_radius_cm);
  /// Removes seam `index`.
  void remove_seam(int index);
  /// Renames the selected piece (seams, pins and its fabric follow).
  bool rename_selected(const std::string& name);

  /// The pattern's edits: undo and redo restore the garment exactly. A new
  /// or opened garment clears it.
  QUndoStack* undo_stack() { return &undo_; }

 signals:
  /// Drape: the garment, the fabric images its pieces wear and their presets.
  void drape_requested(const toile::Garment& garment, const toile::studio::PieceTextures& textures,
                       const toile::studio::PieceFabrics& fabrics);
  /// Asks for a piece made from the mapping document's selected region.
  void photo_piece_requested();
  /// The same, its scale measured by two clicks on the photo.
  void photo_piece_measure_requested();
  void status(const QString& text);
  void error(const QString& title, const QString& text);

 private:
  // The garment and the fabrics its pieces wear: one undo state.
  struct State {
    Garment garment;
    std::map<std::string, GarmentTexture> textures;
    PieceFabrics fabrics;
  };
  class EditCommand;

  // Undo merge ids.
  static constexpr int kGrainMerge = 1, kArrangementMerge = 2;

  void build_ui();
  // build_ui's parts: the board's toolbar and the side panel's groups.
  QToolBar* build_toolbar();
  QGroupBox* build_pieces_group();
  QGroupBox* build_seams_group();
  QGroupBox* build_pins_group();
  // Makes the edits since the last step one undo step named `what`; steps
  // with the same `merge` id (> 0) in a row become one (a spin box's turns).
  void commit(const QString& what, int merge = -1);
  // Shows `state` (undo, redo) without a new step.
  void restore(const State& state);
  void refresh_lists();
  void show_piece(int index);
  Piece* current();

  Garment garment_;
  std::map<std::string, GarmentTexture> textures_;  // by piece name
  PieceFabrics piece_fabrics_;
  PatternCanvas* canvas_ = nullptr;
  QListWidget *pieces_ = nullptr, *seams_ = nullptr;
  QLineEdit* name_ = nullptr;
  QComboBox *side_ = nullptr, *start_ = nullptr, *pin_landmark_ = nullptr;
  QDoubleSpinBox *grain_ = nullptr, *grid_ = nullptr, *wrap_ = nullptr;
  std::array<QDoubleSpinBox*, 3> offset_{};  // the start's offset x, y, z (cm)
  std::map<PatternTool, QToolButton*> tool_buttons_;
  bool refreshing_ = false;
  QUndoStack undo_;
  State committed_;  // the garment as of the last undo step
};

}  // namespace toile::studio
