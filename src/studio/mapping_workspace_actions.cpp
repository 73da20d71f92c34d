// The mapping workspace's actions (mapping_workspace.hpp): the document's
// commands with their dialogs, the scene commands, the view's toggles and
// zoom, the work window's tools and their toolbar.

#include <QAction>
#include <QActionGroup>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenu>
#include <QToolBar>

#include "studio/control_box.hpp"
#include "studio/mapping_workspace.hpp"
#include "studio/theme.hpp"

namespace fs = std::filesystem;

namespace toile::studio {

template <typename Slot>
QAction* MappingWorkspace::action(const QString& icon, const QString& text, const QKeySequence& key,
                                  Slot slot) {
  auto* a = new QAction(icon.isEmpty() ? QIcon() : theme::icon(icon), text, this);
  a->setShortcut(key);
  a->setToolTip(
      key.isEmpty() ? text : QString("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText)));
  connect(a, &QAction::triggered, this, slot);
  return a;
}

void MappingWorkspace::build_actions() {
  actions_.file = build_file_actions();
  actions_.scene = build_scene_actions();
  actions_.tools = build_tools();
  build_view_actions();
}

// New from a photo, open, save, save as and export, each asking for its
// file; the recent documents.
QList<QAction*> MappingWorkspace::build_file_actions() {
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
  QAction* save_doc = action("save", tr("Save"), QKeySequence::Save, [this] { save(); });
  actions_.save_as = action({}, tr("Save As…"), QKeySequence::SaveAs, [this] {
    if (const std::optional<fs::path> f = ask_save_path()) save_to(*f);
  });
  QAction* exp = action("export", tr("Export result…"), QKeySequence(tr("Ctrl+E")), [this] {
    QString f = QFileDialog::getSaveFileName(this, tr("Export the mapped photo"), {},
                                             tr("PNG (*.png);;JPEG (*.jpg *.jpeg)"));
    if (f.isEmpty()) return;
    if (QFileInfo(f).suffix().isEmpty()) f += ".png";
    export_to(f.toStdString());
  });
  actions_.recent = new QMenu(tr("Open recent"), this);
  rebuild_recent_menu();
  return {new_doc, open, save_doc, exp};
}

// The region and mesh commands of the Edit menu.
QList<QAction*> MappingWorkspace::build_scene_actions() {
  QAction* snap_sel = action("snap", tr("Snap region to garment"), QKeySequence(tr("Ctrl+G")),
                             [this] { snap_selected(); });
  QAction* gen = action("meshes", tr("Generate mesh"), QKeySequence(tr("Ctrl+Shift+G")),
                        [this] { control_->generate_mesh(); });
  QAction* reset = action("reset-mesh", tr("Reset mesh"), QKeySequence(tr("Ctrl+Shift+R")),
                          [this] { control_->reset_mesh(); });
  return {snap_sel, gen, reset};
}

// The work window's tools, one of them active, in toolbar order.
QList<QAction*> MappingWorkspace::build_tools() {
  auto* group = new QActionGroup(this);
  const std::tuple<Tool, QString, QString, QString> tools[] = {
      {Tool::kSelect, "select", tr("Select and edit regions"), "V"},
      {Tool::kRegion, "region", tr("Draw a region"), "R"},
      {Tool::kMesh, "mesh", tr("Bend the mesh"), "M"},
      {Tool::kSnap, "snap", tr("Snap a garment (drag a rectangle)"), "G"},
      {Tool::kPan, "pan", tr("Pan"), "H"}};
  QList<QAction*> made;
  for (const auto& [t, icon, text, key] : tools) {
    QAction* a = action(icon, text, QKeySequence(key), [this, t = t] { set_tool(t); });
    a->setCheckable(true);
    a->setChecked(t == Tool::kSelect);
    group->addAction(a);
    tool_actions_[t] = a;
    made.push_back(a);
  }
  return made;
}

// The overlays' toggles and the zoom commands of the View menu.
void MappingWorkspace::build_view_actions() {
  auto toggle = [&](const QString& icon, const QString& text, const QString& key, bool on,
                    auto slot) {
    QAction* a = action(icon, text, QKeySequence(key), [] {});
    a->setCheckable(true);
    a->setChecked(on);
    connect(a, &QAction::toggled, view_, slot);
    return a;
  };
  actions_.toggles = {
      toggle("regions", tr("Show regions"), "Shift+R", true, &WorkView::set_show_regions),
      toggle("meshes", tr("Show meshes"), "Shift+M", false, &WorkView::set_show_meshes),
      toggle("original", tr("Show the original photo (or hold \\)"), "O", false,
             &WorkView::set_show_original),
      toggle("split", tr("Before/after split"), "Shift+S", false, &WorkView::set_split)};
  actions_.zoom = {
      action("fit", tr("Fit in window"), QKeySequence(tr("Ctrl+0")), [this] { view_->fit(); }),
      action("actual", tr("Actual pixels (100%)"), QKeySequence(tr("Ctrl+1")),
             [this] { view_->actual_size(); }),
      action("zoom-in", tr("Zoom in"), QKeySequence::ZoomIn, [this] { view_->zoom_by(1.25); }),
      action("zoom-out", tr("Zoom out"), QKeySequence::ZoomOut, [this] { view_->zoom_by(0.8); })};
}

// The tools' toolbar, on the left of the work window.
void MappingWorkspace::build_toolbars() {
  auto* side = new QToolBar(tr("Tools"), this);
  side->setObjectName("tools-toolbar");
  side->setIconSize(QSize(24, 24));
  side->setMovable(false);
  side->addActions(actions_.tools);
  addToolBar(Qt::LeftToolBarArea, side);
}

}  // namespace toile::studio
