#pragma once
// The mapping workspace: the paper's 2.5D mapping screen (docs/paper.md §2)
// beside the pattern and fitting workspaces. It owns the mapping document
// and what edits it: the work window with its tools, the Style, Fabric and
// Colour bars, the control box, the fabric window and the history, the
// renders off the GUI thread, and the document's commands (new from a
// photo, open, save, export, recent files, autosave and crash recovery).
// It is a QMainWindow inside the studio's window so that its panels dock
// around the work window and hide with it; the studio's menus and toolbar
// show its actions (actions()).

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <QMainWindow>

#include "studio/asset_library.hpp"
#include "studio/autosave.hpp"
#include "studio/piece_fabrics.hpp"
#include "studio/render_service.hpp"
#include "studio/studio_document.hpp"
#include "studio/work_view.hpp"
#include "toile/pattern/garment.hpp"

class QAction;
class QKeySequence;
class QLabel;
class QMenu;

namespace toile::studio {

class ControlBox;
class FabricWindow;
class StyleBar;
class FabricBar;
class ColorBar;

struct MappingOptions {
  std::filesystem::path recovery_dir;  ///< default_recovery_dir() when empty
  int autosave_delay_ms = 3000;        ///< from the last edit to the recovery file
};

/// A pattern piece cut from a photo region, wearing the region's fabric
/// (or colour) when it has one.
struct RegionPiece {
  Piece piece;
  std::optional<GarmentTexture> texture;
};

class MappingWorkspace : public QMainWindow {
  Q_OBJECT

 public:
  /// The actions the studio's menus and toolbar show for this workspace,
  /// all of them hidden (so their shortcuts off) while another one is.
  struct Actions {
    QList<QAction*> file;  ///< new, open, save, export (the toolbar's)
    QAction* save_as = nullptr;
    QMenu* recent = nullptr;  ///< the recent documents
    QList<QAction*> scene;    ///< snap, generate mesh, reset mesh
    QList<QAction*> toggles;  ///< regions, meshes, original, split
    QList<QAction*> zoom;     ///< fit, 100%, in, out
    QList<QAction*> tools;    ///< the work window's tools
    QList<QAction*> panels;   ///< the docks' show/hide toggles
  };

  MappingWorkspace(AssetLibrary* library, const MappingOptions& options, QWidget* parent = nullptr);
  ~MappingWorkspace() override;

  StudioDocument& document() { return doc_; }
  RenderService& renderer() { return render_; }
  WorkView* work_view() { return view_; }
  ControlBox* control_box() { return control_; }
  FabricBar* fabric_bar() { return fabric_bar_; }
  ColorBar* color_bar() { return color_bar_; }
  StyleBar* style_bar() { return style_bar_; }
  const Actions& actions() const { return actions_; }
  /// The render time, cursor position and zoom, for the studio's status bar.
  QList<QWidget*> status_widgets() const;
  /// Shows or hides the workspace's actions (the studio shows one workspace).
  void set_actions_visible(bool visible);

  /// Opens a mapping document off the GUI thread; `loaded` follows. Errors
  /// are shown, and the current document stays.
  void open_document(const std::filesystem::path& file);
  /// Starts an untitled document on a photo file (no regions); the document
  /// names it `href` (a catalog reference) or, by default, its path.
  void new_document(const std::filesystem::path& photo, const std::string& href = {});
  /// Opens the document of a library photo, or starts one.
  void open_photo(const PhotoAsset& photo);
  /// Saves to `file`; returns false (and shows why) when it fails.
  bool save_to(const std::filesystem::path& file);
  /// Renders at full resolution and writes a PNG or JPEG, off the GUI thread.
  void export_to(const std::filesystem::path& file);
  /// Asks whether to save unsaved changes; false when the user cancels.
  bool confirm_discard();
  /// Offers the documents a crashed studio left for recovery (a question).
  void offer_recovery();
  /// The window closes: renders finish and the recovery file goes.
  void close_cleanly();

  /// Makes `tool` the work window's tool (and checks its button).
  void set_tool(Tool tool);
  /// Whether an open, export or snap is running.
  bool busy() const { return jobs_ > 0; }
  /// A document is loaded, nothing runs, and the work window shows the
  /// full-resolution mapping of its latest state.
  bool settled() const;
  /// The selected region as a pattern piece at `px_per_cm` photo pixels
  /// per cm (photo_piece.hpp). Throws InputError when no region is selected
  /// or its outline makes no piece.
  RegionPiece selected_region_piece(double px_per_cm) const;

 signals:
  /// A document was opened or started.
  void loaded();
  /// An export finished (`ok` false: it failed).
  void exported(bool ok);
  /// A snap finished.
  void snapped(bool ok);
  /// The work window shows a new render.
  void rendered();
  /// Long work started (`what`) or all of it ended (empty).
  void progress(const QString& what);
  void status(const QString& text, int timeout_ms);
  void error(const QString& title, const QString& text);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void build_docks();
  void build_actions();
  QList<QAction*> build_file_actions();
  QList<QAction*> build_scene_actions();
  QList<QAction*> build_tools();
  void build_view_actions();
  void build_toolbars();
  // An action with its icon (none when empty), shortcut and a tooltip
  // naming it, running `slot` (mapping_workspace_actions.cpp).
  template <typename Slot>
  QAction* action(const QString& icon, const QString& text, const QKeySequence& key, Slot slot);
  void connect_view();

  std::filesystem::path photo_file(const MappingDocument& doc,
                                   const std::filesystem::path& base_dir) const;
  void request_render(bool preview, const MappingDocument& doc);
  void on_rendered(const RenderResult& result);
  void add_recent(const std::filesystem::path& file);
  void rebuild_recent_menu();
  // Asks where to save the document (.xml added when no extension is given).
  std::optional<std::filesystem::path> ask_save_path();
  void save();
  void pick_fabric(const FabricAsset& fabric);
  void pick_color(const QColor& color);
  void snap_rect(const QRectF& rect);
  void snap_selected();
  // Runs `work` off the GUI thread, then `done` on it, with progress shown
  // meanwhile.
  template <typename T, typename Work, typename Done>
  void run_job(const QString& what, Work work, Done done);

  AssetLibrary* library_;
  StudioDocument doc_;
  RenderService render_;
  Autosave autosave_;
  int jobs_ = 0;

  WorkView* view_ = nullptr;
  ControlBox* control_ = nullptr;
  FabricWindow* fabric_window_ = nullptr;
  StyleBar* style_bar_ = nullptr;
  FabricBar* fabric_bar_ = nullptr;
  ColorBar* color_bar_ = nullptr;
  QLabel *render_label_ = nullptr, *cursor_label_ = nullptr, *zoom_label_ = nullptr;
  Actions actions_;
  std::map<Tool, QAction*> tool_actions_;

  std::uint64_t last_requested_ = 0;
  std::filesystem::path suggested_file_;  // where an untitled document of a catalog photo belongs
  bool loaded_once_ = false;
  std::function<void()> size_docks_;  // the docks' first sizes, set once shown
};

}  // namespace toile::studio
