#pragma once
// The studio's window, the frame of its three workspaces: the menus, the
// document toolbar (the mapping document's commands, undo and redo of the
// workspace shown, the mapping's scene commands, the workspace switch), the
// status bar, and the stack that shows one workspace (mapping, pattern, 3D
// fitting). It routes what goes from one workspace to another: a photo
// region to a pattern piece, a pattern to the 3D workspace.

#include <filesystem>
#include <map>

#include <QMainWindow>

#include "studio/mapping_workspace.hpp"

class QAction;
class QMenu;
class QToolBar;
class QProgressBar;
class QStackedWidget;
class QUndoGroup;

namespace toile::studio {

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

  MappingWorkspace* mapping() { return mapping_; }
  PatternWorkspace* pattern() { return pattern_; }
  /// The 3D workspace, made when first asked for: its view starts a render
  /// thread with an OpenGL context, which the mapping alone does not need.
  FittingWorkspace* fitting();

  /// Shows a workspace; the mapping's panels, tools and actions show with it only.
  void set_workspace(Workspace w);
  Workspace workspace() const { return workspace_; }

  /// Adds a piece to the pattern workspace from the selected region of the
  /// mapping document, at `px_per_cm` photo pixels per cm, wearing the
  /// region's fabric (or colour). Returns false (and says why) when no
  /// region is selected or it cannot be made.
  bool piece_from_selected_region(double px_per_cm);
  /// The same at the scale of two photo points `distance_cm` apart in
  /// reality (scale_from_two_points).
  bool piece_from_measured_region(QPointF a, QPointF b, double distance_cm);

  /// Shows an error: in the status bar, and in a message box unless the
  /// options say otherwise; `error_shown` follows.
  void show_error(const QString& title, const QString& text);

 signals:
  void error_shown(const QString& title, const QString& text);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void build_status_bar();
  QMenu* build_menus();
  void build_toolbar(QMenu* view);
  void add_workspace_switch(QToolBar* top, QMenu* view);
  void connect_mapping();
  void connect_pattern();
  const RegionSpec* selected_photo_region();
  void ask_photo_piece_scale();
  void show_status(const QString& text, int timeout_ms);
  void show_progress(const QString& what);
  void update_title();

  StudioOptions options_;
  std::unique_ptr<AssetLibrary> library_;
  QStackedWidget* stack_ = nullptr;
  MappingWorkspace* mapping_ = nullptr;
  PatternWorkspace* pattern_ = nullptr;
  FittingWorkspace* fitting_ = nullptr;
  Workspace workspace_ = Workspace::kMapping;
  std::map<Workspace, QAction*> workspace_actions_;
  QUndoGroup* undo_group_ = nullptr;
  QAction *undo_ = nullptr, *redo_ = nullptr;
  QMenu* tools_menu_ = nullptr;
  QList<QAction*> mapping_separators_;  // the document toolbar's, around the mapping's actions
  QProgressBar* progress_ = nullptr;
};

}  // namespace toile::studio
