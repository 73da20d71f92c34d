#include "studio/studio_document.hpp"

#include <QUndoCommand>

#include "studio/document_edits.hpp"

namespace fs = std::filesystem;

namespace toile::studio {
namespace {

class DocumentEdit : public QUndoCommand {
 public:
  DocumentEdit(StudioDocument* owner, MappingDocument before, int selected_before,
               MappingDocument after, int selected_after, const QString& text, MergeKey merge)
      : QUndoCommand(text),
        owner_(owner),
        before_(std::move(before)),
        after_(std::move(after)),
        selected_before_(selected_before),
        selected_after_(selected_after),
        merge_(merge) {}

  void undo() override { owner_->set_doc(before_, selected_before_); }
  void redo() override { owner_->set_doc(after_, selected_after_); }
  int id() const override { return static_cast<int>(merge_); }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const DocumentEdit*>(other);
    // Only edits of the same region merge: a slider moved on another region
    // is a new step.
    if (o->selected_before_ != selected_after_) return false;
    after_ = o->after_;
    selected_after_ = o->selected_after_;
    return true;
  }

 private:
  StudioDocument* owner_;
  MappingDocument before_, after_;
  int selected_before_, selected_after_;
  MergeKey merge_;
};

std::string fabric_key(const FabricRef& f) {
  std::string key = f.procedural.empty() ? "file:" + f.href : "procedural:" + f.procedural;
  if (f.ppcm) key += "|ppcm=" + std::to_string(*f.ppcm);
  if (f.repeat_cm) {
    key += "|repeat=" + std::to_string(f.repeat_cm->x) + "," + std::to_string(f.repeat_cm->y);
  }
  return key;
}

}  // namespace

StudioDocument::StudioDocument(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, &StudioDocument::title_changed);
}

void StudioDocument::reset(MappingDocument doc, cv::Mat photo, fs::path file,
                           const fs::path& base_dir) {
  rebase_hrefs(doc, base_dir, {});
  std::map<std::string, FabricImage> old = std::move(loaded_);
  loaded_.clear();
  FabricSet fabrics;
  try {
    fabrics = load_needed_fabrics(doc);
  } catch (...) {
    loaded_ = std::move(old);
    throw;
  }
  doc_ = std::move(doc);
  photo_ = std::move(photo);
  file_ = std::move(file);
  fabrics_ = std::move(fabrics);
  selected_ = doc_.regions.empty() ? -1 : 0;
  undo_.clear();
  emit reloaded();
  emit changed();
  emit selection_changed(selected_);
  emit title_changed();
}

const RegionSpec* StudioDocument::selected_region() const {
  return selected_ >= 0 && selected_ < static_cast<int>(doc_.regions.size())
             ? &doc_.regions[static_cast<std::size_t>(selected_)]
             : nullptr;
}

void StudioDocument::select(int region) {
  if (region < -1 || region >= static_cast<int>(doc_.regions.size())) region = -1;
  if (region == selected_) return;
  selected_ = region;
  emit selection_changed(selected_);
}

void StudioDocument::edit(const MappingDocument& after, const QString& text, MergeKey merge,
                          int select_after) {
  if (after == doc_) return;
  fabrics_ = load_needed_fabrics(after);
  undo_.push(new DocumentEdit(this, doc_, selected_, after,
                              select_after == -2 ? selected_ : select_after, text, merge));
}

void StudioDocument::set_doc(const MappingDocument& doc, int selected) {
  // Undo and redo only return to documents whose fabrics were loaded before.
  fabrics_ = load_needed_fabrics(doc);
  doc_ = doc;
  const int old = selected_;
  selected_ = selected < static_cast<int>(doc_.regions.size()) ? selected : -1;
  emit changed();
  if (selected_ != old) emit selection_changed(selected_);
}

FabricSet StudioDocument::load_needed_fabrics(const MappingDocument& doc) {
  FabricSet set;
  for (const FabricRef& f : doc.fabrics) {
    const std::string key = fabric_key(f);
    auto it = loaded_.find(key);
    if (it == loaded_.end()) {
      MappingDocument one;
      one.fabrics = {resolver_ ? resolver_(f) : f};
      FabricSet loaded = load_fabrics(one, {});
      it = loaded_.emplace(key, loaded.begin()->second).first;
    }
    set.emplace(f.id, it->second);
  }
  return set;
}

void StudioDocument::mark_modified() {
  undo_.resetClean();
  emit title_changed();
}

void StudioDocument::save(const fs::path& file) {
  MappingDocument out = doc_;
  rebase_hrefs(out, {}, fs::absolute(file).parent_path());
  save_mapping_document(out, file);
  file_ = file;
  undo_.setClean();
  emit title_changed();
}

}  // namespace toile::studio
