// MainWindow's menus and toolbars (main_window.hpp): File, Edit, View and
// Tools, the document toolbar with the mapping's scene commands and the
// workspace switch, and the tools' toolbar.

#include "studio/main_window.hpp"

#include <cstdio>

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenuBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoGroup>

#include "studio/control_box.hpp"
#include "studio/pattern_workspace.hpp"
#include "studio/theme.hpp"

namespace fs = std::filesystem;

namespace toile::studio {

template <typename Slot>
QAction* MainWindow::action(const QString& icon, const QString& text, const QKeySequence& key,
                            Slot slot) {
  auto* a = new QAction(icon.isEmpty() ? QIcon() : theme::icon(icon), text, this);
  a->setShortcut(key);
  a->setToolTip(
      key.isEmpty() ? text : QString("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText)));
  connect(a, &QAction::triggered, this, slot);
  return a;
}

// The menus, the document toolbar (with the mapping's scene commands, shown
// in that workspace only, and the workspace switch) and the tools' toolbar.
void MainWindow::build_actions() {
  const QList<QAction*> document = build_file_menu();
  const QList<QAction*> edits = build_edit_menu();
  const QList<QAction*> tools = build_tools();
  const ViewActions view = build_view_menu();
  QMenu* tools_menu = menuBar()->addMenu(tr("&Tools"));
  tools_menu->addActions(tools);
  QMenu* panels = view.menu->addMenu(tr("Panels"));
  for (QDockWidget* d : findChildren<QDockWidget*>()) panels->addAction(d->toggleViewAction());

  QToolBar* top = addToolBar(tr("Document"));
  top->setObjectName("document-toolbar");
  top->setIconSize(QSize(20, 20));
  top->setMovable(false);
  top->addActions(document);
  top->addSeparator();
  top->addActions({undo_, redo_});
  mapping_actions_ = {top->addSeparator()};
  top->addActions(edits);
  mapping_actions_.push_back(top->addSeparator());
  top->addActions(view.toggles);
  mapping_actions_.push_back(top->addSeparator());
  top->addActions(view.zoom);
  for (const QList<QAction*>* group : {&edits, &view.toggles, &view.zoom}) {
    mapping_actions_.insert(mapping_actions_.end(), group->begin(), group->end());
  }
  add_workspace_switch(top, view.menu);

  QToolBar* side = new QToolBar(tr("Tools"), this);
  tools_bar_ = side;
  side->setObjectName("tools-toolbar");
  side->setIconSize(QSize(24, 24));
  side->setMovable(false);
  side->addActions(tools);
  addToolBar(Qt::LeftToolBarArea, side);
}

// File: new, open, recent, save, save as, export, quit. Returns the
// document toolbar's actions (new, open, save, export).
QList<QAction*> MainWindow::build_file_menu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* new_doc = action("new", tr("New from photo…"), QKeySequence::New, [this] {
    if (!confirm_discard()) return;
    const QString f = QFileDialog::getOpenFileName(
        this, tr("Model photo"), {}, tr("Images (*.png *.jpg *.jpeg *.tif *.tiff *.bmp *.webp)"));
    if (!f.isEmpty()) new_document(f.toStdString());
  });
  QAction* open = action("open", tr("Open…"), QKeySequence::Open, [this] {
    if (!confirm_discard()) return;
    const QString f = QFileDialog::getOpenFileName(this, tr("Open mapping document"), {},
                                                   tr("Mapping documents (*.xml)"));
    if (!f.isEmpty()) open_document(f.toStdString());
  });
  QAction* save = action("save", tr("Save"), QKeySequence::Save, [this] {
    if (!doc_.file().empty()) {
      save_to(doc_.file());
    } else if (const std::optional<fs::path> f = ask_save_path()) {
      save_to(*f);
    }
  });
  QAction* save_as = action({}, tr("Save As…"), QKeySequence::SaveAs, [this] {
    if (const std::optional<fs::path> f = ask_save_path()) save_to(*f);
  });
  QAction* exp = action("export", tr("Export result…"), QKeySequence(tr("Ctrl+E")), [this] {
    QString f = QFileDialog::getSaveFileName(this, tr("Export the mapped photo"), {},
                                             tr("PNG (*.png);;JPEG (*.jpg *.jpeg)"));
    if (f.isEmpty()) return;
    if (QFileInfo(f).suffix().isEmpty()) f += ".png";
    export_to(f.toStdString());
  });
  file->addActions({new_doc, open});
  recent_menu_ = file->addMenu(tr("Open recent"));
  rebuild_recent_menu();
  file->addSeparator();
  file->addActions({save, save_as, exp});
  file->addSeparator();
  file->addAction(action({}, tr("Quit"), QKeySequence::Quit, [this] { close(); }));

  return {new_doc, open, save, exp};
}

// Edit: undo and redo of the workspace shown, and the mapping's region and
// mesh commands, which it returns.
QList<QAction*> MainWindow::build_edit_menu() {
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  // Undo and redo act on the workspace shown: the mapping document's
  // stack or the pattern's (the 3D workspace has none).
  undo_group_ = new QUndoGroup(this);
  undo_group_->addStack(doc_.undo_stack());
  undo_group_->addStack(pattern_->undo_stack());
  undo_group_->setActiveStack(doc_.undo_stack());
  undo_ = undo_group_->createUndoAction(this, tr("Undo"));
  undo_->setIcon(theme::icon("undo"));
  undo_->setShortcut(QKeySequence::Undo);
  redo_ = undo_group_->createRedoAction(this, tr("Redo"));
  redo_->setIcon(theme::icon("redo"));
  // Both conventions, whatever the platform's own: designers come from either.
  redo_->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
  edit->addActions({undo_, redo_});
  edit->addSeparator();
  QAction* snap_sel = action("snap", tr("Snap region to garment"), QKeySequence(tr("Ctrl+G")),
                             [this] { snap_selected(); });
  QAction* gen = action("meshes", tr("Generate mesh"), QKeySequence(tr("Ctrl+Shift+G")),
                        [this] { control_->generate_mesh(); });
  QAction* reset = action("reset-mesh", tr("Reset mesh"), QKeySequence(tr("Ctrl+Shift+R")),
                          [this] { control_->reset_mesh(); });
  edit->addActions({snap_sel, gen, reset});

  return {snap_sel, gen, reset};
}

// The work view's tools, one of them active. Returns them in toolbar order.
QList<QAction*> MainWindow::build_tools() {
  auto* tools = new QActionGroup(this);
  auto tool = [&](const QString& icon, const QString& text, const QString& key, Tool t) {
    QAction* a = action(icon, text, QKeySequence(key), [this, t] { set_tool(t); });
    a->setCheckable(true);
    a->setChecked(t == Tool::kSelect);
    tools->addAction(a);
    tool_actions_[t] = a;
    return a;
  };
  QAction* t_select = tool("select", tr("Select and edit regions"), "V", Tool::kSelect);
  QAction* t_region = tool("region", tr("Draw a region"), "R", Tool::kRegion);
  QAction* t_mesh = tool("mesh", tr("Bend the mesh"), "M", Tool::kMesh);
  QAction* t_snap = tool("snap", tr("Snap a garment (drag a rectangle)"), "G", Tool::kSnap);
  QAction* t_pan = tool("pan", tr("Pan"), "H", Tool::kPan);

  return {t_select, t_region, t_mesh, t_snap, t_pan};
}

// View: the overlays' toggles and the zoom commands.
MainWindow::ViewActions MainWindow::build_view_menu() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  auto toggle = [&](const QString& icon, const QString& text, const QString& key, bool on,
                    auto slot) {
    QAction* a = action(icon, text, QKeySequence(key), [] {});
    a->setCheckable(true);
    a->setChecked(on);
    connect(a, &QAction::toggled, view_, slot);
    return a;
  };
  QAction* show_regions =
      toggle("regions", tr("Show regions"), "Shift+R", true, &WorkView::set_show_regions);
  QAction* show_meshes =
      toggle("meshes", tr("Show meshes"), "Shift+M", false, &WorkView::set_show_meshes);
  QAction* original = toggle("original", tr("Show the original photo (or hold \\)"), "O", false,
                             &WorkView::set_show_original);
  QAction* split =
      toggle("split", tr("Before/after split"), "Shift+S", false, &WorkView::set_split);
  QAction* fit =
      action("fit", tr("Fit in window"), QKeySequence(tr("Ctrl+0")), [this] { view_->fit(); });
  QAction* actual = action("actual", tr("Actual pixels (100%)"), QKeySequence(tr("Ctrl+1")),
                           [this] { view_->actual_size(); });
  QAction* zin =
      action("zoom-in", tr("Zoom in"), QKeySequence::ZoomIn, [this] { view_->zoom_by(1.25); });
  QAction* zout =
      action("zoom-out", tr("Zoom out"), QKeySequence::ZoomOut, [this] { view_->zoom_by(0.8); });
  view->addActions({show_regions, show_meshes, original, split});
  view->addSeparator();
  view->addActions({fit, actual, zin, zout});
  view->addSeparator();
  return {view, {show_regions, show_meshes, original, split}, {fit, actual, zin, zout}};
}

// The workspace switch, at the right end of the toolbar as in CLO3D, and in
// the View menu.
void MainWindow::add_workspace_switch(QToolBar* top, QMenu* view) {
  auto* spacer = new QWidget;
  spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  top->addWidget(spacer);
  auto* workspaces = new QActionGroup(this);
  const std::tuple<Workspace, QString, QString, QString> spaces[] = {
      {Workspace::kMapping, "region", tr("Mapping"), "Ctrl+F1"},
      {Workspace::kPattern, "pattern", tr("Pattern"), "Ctrl+F2"},
      {Workspace::kFitting, "fitting", tr("3D Fitting"), "Ctrl+F3"}};
  for (const auto& [w, icon, text, key] : spaces) {
    QAction* a = action(icon, text, QKeySequence(key), [this, w = w] { set_workspace(w); });
    a->setCheckable(true);
    a->setChecked(w == Workspace::kMapping);
    workspaces->addAction(a);
    workspace_actions_[w] = a;
    top->addAction(a);
    if (auto* b = top->widgetForAction(a)) {
      b->setObjectName("workspace");
      static_cast<QToolButton*>(b)->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    }
  }
  view->addSeparator();
  view->addActions(workspaces->actions());
}

}  // namespace toile::studio
