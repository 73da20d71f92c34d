// The mapping workspace's document commands (mapping_workspace.hpp): open,
// new from a photo, save, export, recent files, the question about unsaved
// changes and crash recovery; and what the bars and the snap tool do to the
// document. Long work (reading a photo, a full render, GrabCut) runs off the
// GUI thread through run_job.

#include "studio/mapping_workspace.hpp"

#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QtConcurrent/QtConcurrentRun>

#include "studio/document_edits.hpp"
#include "studio/qt_types.hpp"
#include "studio/snap_region.hpp"
#include "toile/error.hpp"
#include "toile/image/image_io.hpp"

namespace fs = std::filesystem;

namespace toile::studio {
namespace {

constexpr int kMaxRecent = 8;

// A document to open: parsed on the GUI thread (the XML is small), its
// photo read off it (a large photo takes a while).
struct Loaded {
  MappingDocument doc;
  fs::path file, base_dir, photo_file;
  cv::Mat photo;
  QString error;
};

Loaded with_photo(Loaded l) {
  try {
    l.photo = load_image(l.photo_file);
  } catch (const std::exception& e) {
    l.error = QString::fromUtf8(
        ((l.file.empty() ? std::string() : l.file.string() + ": photo: ") + e.what()).c_str());
  }
  return l;
}

}  // namespace

template <typename T, typename Work, typename Done>
void MappingWorkspace::run_job(const QString& what, Work work, Done done) {
  ++jobs_;
  emit progress(what);
  emit status(what, 0);
  auto* watcher = new QFutureWatcher<T>(this);
  connect(watcher, &QFutureWatcher<T>::finished, this, [this, watcher, done] {
    --jobs_;
    if (jobs_ == 0) emit progress({});
    done(watcher->result());
    watcher->deleteLater();
  });
  watcher->setFuture(QtConcurrent::run(std::move(work)));
}

// ---- documents ----------------------------------------------------------

fs::path MappingWorkspace::photo_file(const MappingDocument& doc, const fs::path& base_dir) const {
  if (std::optional<fs::path> f = library_->resolve_photo(doc.photo_href)) return *f;
  return base_dir / doc.photo_href;
}

void MappingWorkspace::open_document(const fs::path& file) {
  Loaded l;
  try {
    l.doc = load_mapping_document(file);
    validate_mapping_document(l.doc, file.string());
    l.file = file;
    l.base_dir = fs::absolute(file).parent_path();
    l.photo_file = photo_file(l.doc, l.base_dir);
  } catch (const std::exception& e) {
    emit error(tr("Open"), QString::fromUtf8(e.what()));
    return;
  }
  run_job<Loaded>(
      tr("Opening %1…").arg(to_qstring(file.filename())), [l] { return with_photo(l); },
      [this](const Loaded& r) {
        if (!r.error.isEmpty()) {
          emit error(tr("Open"), r.error);
          return;
        }
        try {
          doc_.reset(r.doc, r.photo, r.file, r.base_dir);
        } catch (const std::exception& e) {
          emit error(tr("Open"), QString::fromUtf8(e.what()));
          return;
        }
        add_recent(r.file);
        loaded_once_ = true;
        emit status(tr("Opened %1").arg(to_qstring(r.file)), 4000);
        emit loaded();
      });
}

void MappingWorkspace::new_document(const fs::path& photo, const std::string& href) {
  suggested_file_.clear();
  Loaded l;
  l.photo_file = fs::absolute(photo);
  l.doc.photo_href = href.empty() ? l.photo_file.generic_string() : href;
  run_job<Loaded>(
      tr("Loading %1…").arg(to_qstring(photo.filename())), [l] { return with_photo(l); },
      [this](const Loaded& r) {
        if (!r.error.isEmpty()) {
          emit error(tr("New document"), r.error);
          return;
        }
        doc_.reset(r.doc, r.photo, {}, {});
        loaded_once_ = true;
        view_->set_tool(Tool::kRegion);
        emit status(tr("Outline a garment: click its outline point by point, "
                       "or drag a rectangle around it with the snap tool (G)"),
                    0);
        emit loaded();
      });
}

void MappingWorkspace::open_photo(const PhotoAsset& photo) {
  if (!confirm_discard()) return;
  const fs::path doc = library_->document_for(photo);
  if (fs::exists(doc)) {
    open_document(doc);
  } else {
    new_document(photo.file, photo.href);
    // Saved there, the photo's document reopens from the Style bar.
    suggested_file_ = doc;
  }
}

void MappingWorkspace::save() {
  if (!doc_.file().empty()) {
    save_to(doc_.file());
  } else if (const std::optional<fs::path> f = ask_save_path()) {
    save_to(*f);
  }
}

bool MappingWorkspace::save_to(const fs::path& file) {
  try {
    doc_.save(file);
  } catch (const std::exception& e) {
    emit error(tr("Save"), QString::fromUtf8(e.what()));
    return false;
  }
  autosave_.clear();
  add_recent(file);
  emit status(tr("Saved %1").arg(to_qstring(file)), 4000);
  return true;
}

void MappingWorkspace::export_to(const fs::path& file) {
  const MappingDocument doc = doc_.doc();
  const FabricSet fabrics = doc_.fabrics();
  const cv::Mat photo = doc_.photo();
  run_job<QString>(
      tr("Exporting %1 at full resolution…").arg(to_qstring(file.filename())),
      [=] {
        try {
          validate_mapping_document(doc, file.string());
          Mapper mapper(photo);
          save_image(file, mapper.render(doc.regions, fabrics));
        } catch (const std::exception& e) {
          return QString::fromUtf8(e.what());
        }
        return QString();
      },
      [this, file](const QString& failure) {
        if (!failure.isEmpty()) {
          emit error(tr("Export"), failure);
        } else {
          emit status(tr("Exported %1").arg(to_qstring(file)), 5000);
        }
        emit exported(failure.isEmpty());
      });
}

void MappingWorkspace::add_recent(const fs::path& file) {
  QSettings settings;
  QStringList recent = settings.value("recent").toStringList();
  const QString f = to_qstring(fs::absolute(file));
  recent.removeAll(f);
  recent.prepend(f);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue("recent", recent);
  rebuild_recent_menu();
}

void MappingWorkspace::rebuild_recent_menu() {
  actions_.recent->clear();
  const QStringList recent = QSettings().value("recent").toStringList();
  for (const QString& f : recent) {
    actions_.recent
        ->addAction(QFileInfo(f).fileName(), this,
                    [this, f] {
                      if (confirm_discard()) open_document(f.toStdString());
                    })
        ->setToolTip(f);
  }
  actions_.recent->setEnabled(!recent.isEmpty());
}

std::optional<fs::path> MappingWorkspace::ask_save_path() {
  const fs::path start = doc_.file().empty() ? suggested_file_ : doc_.file();
  QString f = QFileDialog::getSaveFileName(this, tr("Save mapping document"), to_qstring(start),
                                           tr("Mapping documents (*.xml)"));
  if (f.isEmpty()) return std::nullopt;
  if (QFileInfo(f).suffix().isEmpty()) f += ".xml";
  return f.toStdString();
}

bool MappingWorkspace::confirm_discard() {
  if (!doc_.modified()) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"),
      tr("%1 has changes that are not saved. Save them first?")
          .arg(doc_.file().empty() ? tr("This document") : to_qstring(doc_.file().filename())),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) {
    if (!doc_.file().empty()) return save_to(doc_.file());
    const std::optional<fs::path> f = ask_save_path();
    return f && save_to(*f);
  }
  return true;
}

void MappingWorkspace::close_cleanly() {
  render_.wait_idle();
  autosave_.clear();
}

void MappingWorkspace::offer_recovery() {
  autosave_.offer(this, [this](const RecoveredDocument& r) {
    try {
      const cv::Mat photo = load_image(photo_file(r.doc, {}));
      doc_.reset(r.doc, photo, r.original, {});
    } catch (const std::exception& e) {
      emit error(tr("Recover"), QString::fromUtf8(e.what()));
      return false;
    }
    doc_.mark_modified();
    loaded_once_ = true;
    emit loaded();
    return true;
  });
}

// ---- bars and snapping -----------------------------------------------------

void MappingWorkspace::pick_fabric(const FabricAsset& fabric) {
  if (!doc_.selected_region()) {
    emit status(tr("Select a region to map %1 into").arg(QString::fromStdString(fabric.name)),
                5000);
    return;
  }
  MappingDocument after = doc_.doc();
  const std::string id = add_fabric(after, fabric.ref);
  RegionSpec& r = after.regions[static_cast<std::size_t>(doc_.selected())];
  r.fabric_id = id;
  r.color.reset();
  try {
    doc_.edit(after, tr("Fabric %1").arg(QString::fromStdString(fabric.name)));
  } catch (const std::exception& e) {
    emit error(tr("Fabric"), QString::fromUtf8(e.what()));
  }
}

void MappingWorkspace::pick_color(const QColor& color) {
  doc_.edit_selected(tr("Colour %1").arg(color.name()), [&](RegionSpec& r) {
    r.color = cv::Vec3b(static_cast<uchar>(color.blue()), static_cast<uchar>(color.green()),
                        static_cast<uchar>(color.red()));
    r.fabric_id.clear();
  });
  if (!doc_.selected_region()) emit status(tr("Select a region to colour"), 5000);
}

void MappingWorkspace::snap_rect(const QRectF& rect) {
  const cv::Mat photo = doc_.photo();
  const cv::Rect2f r(static_cast<float>(rect.x()), static_cast<float>(rect.y()),
                     static_cast<float>(rect.width()), static_cast<float>(rect.height()));
  run_job<Polygon>(
      tr("Snapping to the garment…"), [photo, r] { return snap_rect_to_garment(photo, r); },
      [this](const Polygon& outline) {
        if (outline.size() < 3) {
          emit status(tr("No garment found in the rectangle"), 6000);
          emit snapped(false);
          return;
        }
        MappingDocument after = doc_.doc();
        const std::string fabric = after.fabrics.empty() ? std::string() : after.fabrics.back().id;
        after.regions.push_back(make_region(outline, unused_region_name(after), doc_.photo().size(),
                                            fabric, cv::Vec3b(200, 200, 200)));
        doc_.edit(after, tr("Snap region"), MergeKey::kNone,
                  static_cast<int>(after.regions.size()) - 1);
        emit snapped(true);
      });
}

void MappingWorkspace::snap_selected() {
  const RegionSpec* r = doc_.selected_region();
  if (!r) {
    emit status(tr("Select a region to snap, or drag a rectangle with the snap tool (G)"), 6000);
    return;
  }
  const cv::Mat photo = doc_.photo();
  const Polygon rough = r->shape.outline;
  const int index = doc_.selected();
  run_job<Polygon>(
      tr("Snapping the region to the garment…"),
      [photo, rough] { return snap_outline_to_garment(photo, rough); },
      [this, index](const Polygon& outline) {
        if (outline.size() < 3 || index >= static_cast<int>(doc_.doc().regions.size())) {
          emit status(tr("No garment found in the region"), 6000);
          emit snapped(false);
          return;
        }
        MappingDocument after = doc_.doc();
        set_outline(after.regions[static_cast<std::size_t>(index)], outline);
        doc_.edit(after, tr("Snap region to garment"));
        emit snapped(true);
      });
}

}  // namespace toile::studio
