// MainWindow's menus, document toolbar and status bar (main_window.hpp):
// File, Edit, View and Tools, filled with the mapping workspace's actions
// (hidden with it: the pattern workspace has its own file commands on its
// board) and the frame's own (quit, undo and redo of the workspace shown,
// the workspace switch).

#include <QAction>
#include <QActionGroup>
#include <QLabel>
#include <QMenuBar>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoGroup>

#include "studio/main_window.hpp"
#include "studio/pattern_workspace.hpp"
#include "studio/theme.hpp"

namespace toile::studio {

void MainWindow::build_status_bar() {
  progress_ = new QProgressBar;
  progress_->setRange(0, 0);  // busy: loading and exports report no fraction
  progress_->setMaximumWidth(220);
  progress_->setTextVisible(true);
  progress_->hide();
  statusBar()->addPermanentWidget(progress_);
  for (QWidget* w : mapping_->status_widgets()) statusBar()->addPermanentWidget(w);
}

// Returns the View menu, where the workspace switch goes too.
QMenu* MainWindow::build_menus() {
  const MappingWorkspace::Actions& mapping = mapping_->actions();
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addActions(mapping.file.mid(0, 2));  // new, open
  file->addMenu(mapping.recent);
  file->addSeparator();
  file->addActions({mapping.file[2], mapping.save_as, mapping.file[3]});  // save, save as, export
  file->addSeparator();
  QAction* quit = file->addAction(tr("Quit"), this, [this] { close(); });
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  // Undo and redo act on the workspace shown: the mapping document's
  // stack or the pattern's (the 3D workspace has none).
  undo_group_ = new QUndoGroup(this);
  undo_group_->addStack(mapping_->document().undo_stack());
  undo_group_->addStack(pattern_->undo_stack());
  undo_group_->setActiveStack(mapping_->document().undo_stack());
  undo_ = undo_group_->createUndoAction(this, tr("Undo"));
  undo_->setIcon(theme::icon("undo"));
  undo_->setShortcut(QKeySequence::Undo);
  redo_ = undo_group_->createRedoAction(this, tr("Redo"));
  redo_->setIcon(theme::icon("redo"));
  // Both conventions, whatever the platform's own: designers come from either.
  redo_->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
  edit->addActions({undo_, redo_});
  mapping_separators_.push_back(edit->addSeparator());
  edit->addActions(mapping.scene);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addActions(mapping.toggles);
  mapping_separators_.push_back(view->addSeparator());
  view->addActions(mapping.zoom);
  mapping_separators_.push_back(view->addSeparator());
  QMenu* panels = view->addMenu(tr("Panels"));
  panels->addActions(mapping.panels);
  mapping_separators_.push_back(panels->menuAction());

  tools_menu_ = menuBar()->addMenu(tr("&Tools"));
  tools_menu_->addActions(mapping.tools);
  return view;
}

// The mapping document's commands, undo and redo, the mapping's scene
// commands, toggles and zoom, and the workspace switch.
void MainWindow::build_toolbar(QMenu* view) {
  const MappingWorkspace::Actions& mapping = mapping_->actions();
  QToolBar* top = addToolBar(tr("Document"));
  top->setObjectName("document-toolbar");
  top->setIconSize(QSize(20, 20));
  top->setMovable(false);
  top->addActions(mapping.file);
  mapping_separators_.push_back(top->addSeparator());
  top->addActions({undo_, redo_});
  for (const QList<QAction*>* group : {&mapping.scene, &mapping.toggles, &mapping.zoom}) {
    mapping_separators_.push_back(top->addSeparator());
    top->addActions(*group);
  }
  add_workspace_switch(top, view);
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
    auto* a = new QAction(theme::icon(icon), text, this);
    a->setShortcut(QKeySequence(key));
    a->setToolTip(QString("%1 (%2)").arg(text, a->shortcut().toString(QKeySequence::NativeText)));
    a->setCheckable(true);
    a->setChecked(w == Workspace::kMapping);
    connect(a, &QAction::triggered, this, [this, w = w] { set_workspace(w); });
    workspaces->addAction(a);
    workspace_actions_[w] = a;
    top->addAction(a);
    if (auto* b = qobject_cast<QToolButton*>(top->widgetForAction(a))) {
      b->setObjectName("workspace");
      b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    }
  }
  view->addSeparator();
  view->addActions(workspaces->actions());
}

}  // namespace toile::studio
