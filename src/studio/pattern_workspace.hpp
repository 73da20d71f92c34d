#pragma once
// The pattern workspace (issue 7): the drawing board (PatternCanvas) with
// its tools, the pieces (name, side, grain, where each starts around the
// body, mirror, duplicate, delete), the seams (with their lengths, flagged
// when they differ, reversed with one click), pins bound to landmarks, and
// the pattern files: .cloth and pattern JSON open and save, GarmentCode
// JSON import. Drape hands the garment to the 3D workspace.

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <QWidget>

#include "studio/fitting_workspace.hpp"
#include "studio/pattern_canvas.hpp"
#include "toile/pattern/garment.hpp"

class QComboBox;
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

  void reverse_seam(int index);

 signals:
  /// Drape: the garment, and the fabric its pieces wear.
  void drape_requested(const toile::Garment& garment,
                       std::optional<toile::studio::GarmentTexture> texture);
  /// Asks for a piece made from the mapping document's selected region.
  void photo_piece_requested();
  void status(const QString& text);
  void error(const QString& title, const QString& text);

 private:
  void build_ui();
  void refresh_lists();
  void show_piece(int index);
  Piece* current();

  Garment garment_;
  std::map<std::string, GarmentTexture> textures_;  // by piece name
  PatternCanvas* canvas_ = nullptr;
  QListWidget *pieces_ = nullptr, *seams_ = nullptr;
  QLineEdit* name_ = nullptr;
  QComboBox *side_ = nullptr, *start_ = nullptr, *pin_landmark_ = nullptr;
  QDoubleSpinBox *grain_ = nullptr, *grid_ = nullptr;
  std::map<PatternTool, QToolButton*> tool_buttons_;
  bool refreshing_ = false;
};

}  // namespace toile::studio
