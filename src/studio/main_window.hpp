#pragma once
// The studio's main window: the paper's 2.5D mapping screen (toolbar,
// Style, Fabric and Color bars, control box, fabric window, work window),
// document commands, autosave and recovery, and the screenshot mode.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <QMainWindow>
#include <QTimer>

#include "studio/asset_library.hpp"
#include "studio/recovery.hpp"
#include "studio/render_service.hpp"
#include "studio/studio_document.hpp"
#include "studio/work_view.hpp"

class QAction;
class QKeySequence;
class QLabel;
class QDockWidget;
class QMenu;
class QToolBar;
class QProgressBar;
class QStackedWidget;
class QUndoGroup;

namespace toile::studio {

class ControlBox;
class FabricWindow;
class StyleBar;
class FabricBar;
class ColorBar;
class FittingWorkspace;
class PatternWorkspace;

/// The main window's screens: the 2.5D mapping of a photo, the 2D pattern
/// pieces and the 3D fitting of a garment on a body.
enum class Workspace { kMapping, kPattern, kFitting };

struct StudioOptions {
  std::filesystem::path library_dir;   ///< default_library_dir() when empty
  std::filesystem::path recovery_dir;  ///< default_recovery_dir() when empty
  bool offer_recovery = true;          ///< ask about documents left by a crash at start
  bool modal_errors = true;            ///< errors in message boxes (tests: status bar only)
  int autosave_delay_ms = 3000;        ///< from the last edit to the recovery file
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(const StudioOptions& options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  StudioDocument& document() { return doc_; }
  RenderService& renderer() { return render_; }
  WorkView* work_view() { return view_; }
  ControlBox* control_box() { return control_; }
  FabricBar* fabric_bar() { return fabric_bar_; }
  ColorBar* color_bar() { return color_bar_; }
  StyleBar* style_bar() { return style_bar_; }
  /// The 3D workspace, made when first asked for: its view starts a render
  /// thread with an OpenGL context, which the mapping alone does not need.
  FittingWorkspace* fitting();
  PatternWorkspace* pattern() { return pattern_; }
  /// Adds a piece to the pattern workspace from the selected region of the
  /// mapping document, at `px_per_cm` photo pixels per cm, wearing the
  /// region's fabric (or colour). Returns false (and says why) when no
  /// region is selected or it cannot be made.
  bool piece_from_selected_region(double px_per_cm);
  /// The same at the scale of two photo points `distance_cm` apart in
  /// reality (scale_from_two_points).
  bool piece_from_measured_region(QPointF a, QPointF b, double distance_cm);

  /// Shows a workspace; the mapping's panels and tools show with it only.
  void set_workspace(Workspace w);
  Workspace workspace() const { return workspace_; }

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
  /// Makes `tool` the work window's tool (and checks its button).
  void set_tool(Tool tool);
  /// Whether an open, export or snap is running.
  bool busy() const { return jobs_ > 0; }

  /// Writes a PNG of the whole window once the document is loaded and its
  /// full-resolution mapping shown, then quits the application (exit code 0,
  /// or 1 when it failed).
  void screenshot_when_ready(const std::filesystem::path& png);

  /// Writes a PNG of the whole window once the 3D workspace shows its
  /// garment (draped, when `draped`), then quits (exit code 0, or 1 when
  /// it failed or the garment could not be shown).
  void screenshot_fitting_when_shown(const std::filesystem::path& png, bool draped);

  /// Writes a PNG of the whole window once it is shown and laid out, then quits.
  void screenshot_after_show(const std::filesystem::path& png);

  /// Shows an error: a message box, or the status bar in tests.
  void show_error(const QString& title, const QString& text);

 signals:
  /// A document was opened or started.
  void loaded();
  /// An export finished (`ok` false: it failed).
  void exported(bool ok);
  /// A snap finished.
  void snapped(bool ok);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  std::filesystem::path photo_file(const MappingDocument& doc,
                                   const std::filesystem::path& base_dir);
  void build_actions();
  void build_docks();
  // An action with its icon (none when empty), shortcut and a tooltip
  // naming it, running `slot` (main_window_menus.cpp).
  template <typename Slot>
  QAction* action(const QString& icon, const QString& text, const QKeySequence& key, Slot slot);
  struct ViewActions {
    QMenu* menu;
    QList<QAction*> toggles;  // regions, meshes, original, split
    QList<QAction*> zoom;     // fit, 100%, in, out
  };
  QList<QAction*> build_file_menu();
  QList<QAction*> build_edit_menu();
  QList<QAction*> build_tools();
  ViewActions build_view_menu();
  void add_workspace_switch(QToolBar* top, QMenu* view);
  void request_render(bool preview, const MappingDocument& doc);
  void on_rendered(const RenderResult& result);
  void update_title();
  void add_recent(const std::filesystem::path& file);
  void rebuild_recent_menu();
  bool confirm_discard();
  // Asks where to save the document (.xml added when no extension is given).
  std::optional<std::filesystem::path> ask_save_path();
  void offer_recovery();
  void autosave();
  void pick_fabric(const FabricAsset& fabric);
  void pick_color(const QColor& color);
  void snap_rect(const QRectF& rect);
  void snap_selected();
  void try_screenshot();
  // Runs `work` off the GUI thread, then `done` on it, with the busy
  // indicator shown meanwhile.
  template <typename T, typename Work, typename Done>
  void run_job(const QString& what, Work work, Done done);

  StudioOptions options_;
  StudioDocument doc_;
  RenderService render_;
  std::unique_ptr<AssetLibrary> library_;
  RecoveryStore recovery_;
  QTimer autosave_timer_;
  int jobs_ = 0;

  WorkView* view_ = nullptr;
  ControlBox* control_ = nullptr;
  FabricWindow* fabric_window_ = nullptr;
  StyleBar* style_bar_ = nullptr;
  FabricBar* fabric_bar_ = nullptr;
  ColorBar* color_bar_ = nullptr;
  QLabel *render_label_ = nullptr, *cursor_label_ = nullptr, *zoom_label_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QAction *undo_ = nullptr, *redo_ = nullptr;
  QUndoGroup* undo_group_ = nullptr;
  std::vector<QAction*> mapping_actions_;  // the toolbar's mapping-only tools
  std::map<Tool, QAction*> tool_actions_;
  QStackedWidget* stack_ = nullptr;
  FittingWorkspace* fitting_ = nullptr;
  PatternWorkspace* pattern_ = nullptr;
  Workspace workspace_ = Workspace::kMapping;
  std::map<Workspace, QAction*> workspace_actions_;
  QToolBar* tools_bar_ = nullptr;
  std::map<QDockWidget*, bool> mapping_docks_;  // which panels were open on leaving the mapping

  std::uint64_t last_requested_ = 0;
  std::optional<std::filesystem::path> screenshot_;
  std::filesystem::path suggested_file_;  // where an untitled document of a catalog photo belongs
  bool loaded_once_ = false;
};

}  // namespace toile::studio
