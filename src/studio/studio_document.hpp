#pragma once
// The document the studio edits: a mapping document with its photo and
// fabrics loaded, the selected region, and an undo stack. Every edit is one
// undo command holding the whole document before and after (documents are
// small: points and settings), so undo and redo restore it exactly.

#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include <QObject>
#include <QUndoStack>
#include <opencv2/core.hpp>

#include "toile/mapping/document.hpp"
#include "toile/mapping/mapper.hpp"

namespace toile::studio {

/// Kinds of edit whose consecutive commands merge into one undo step (a
/// slider dragged through many values is one edit).
enum class MergeKey : int {
  kNone = -1,
  kScale = 1,
  kRotation,
  kOffset,
  kStrength,
  kGloss,
  kFeather,
};

class StudioDocument : public QObject {
  Q_OBJECT

 public:
  explicit StudioDocument(QObject* parent = nullptr);

  /// Replaces everything: `doc` with hrefs relative to `base_dir`, its
  /// photo, and the file it was read from (empty: untitled). Loads the
  /// fabrics; throws InputError (and changes nothing) when one cannot be
  /// loaded. Clears the undo stack.
  void reset(MappingDocument doc, cv::Mat photo, std::filesystem::path file,
             const std::filesystem::path& base_dir);

  /// The document, its hrefs absolute (so that Save As to another folder
  /// keeps the undo history valid; save() makes them relative).
  const MappingDocument& doc() const { return doc_; }
  const cv::Mat& photo() const { return photo_; }
  /// The file the document was read from or last saved to; empty if untitled.
  const std::filesystem::path& file() const { return file_; }
  /// The fabrics of the document, loaded, by id.
  const FabricSet& fabrics() const { return fabrics_; }
  QUndoStack* undo_stack() { return &undo_; }
  bool modified() const { return !undo_.isClean(); }
  /// How a document's fabric becomes what load_fabrics() reads (catalog
  /// references resolved); without one, fabrics load as they are.
  void set_fabric_resolver(std::function<FabricRef(const FabricRef&)> resolver) {
    resolver_ = std::move(resolver);
  }

  /// Marks the document as having unsaved changes (a recovered document).
  void mark_modified();

  /// The selected region, or -1.
  int selected() const { return selected_; }
  const RegionSpec* selected_region() const;
  void select(int region);

  /// Makes `after` the document as one undo step named `text`, selecting
  /// `select_after` (default: keep the selection). Fabrics new in `after`
  /// are loaded first; throws InputError (nothing changes) when one cannot
  /// be. An edit equal to the document is not recorded.
  void edit(const MappingDocument& after, const QString& text, MergeKey merge = MergeKey::kNone,
            int select_after = -2);

  /// Edits the selected region (nothing when none is selected).
  template <typename F>
  void edit_selected(const QString& text, F&& change, MergeKey merge = MergeKey::kNone) {
    if (selected_ < 0) return;
    MappingDocument after = doc_;
    change(after.regions[static_cast<std::size_t>(selected_)]);
    edit(after, text, merge);
  }

  /// Saves to `file` atomically, hrefs rewritten relative to its folder, and
  /// marks the document clean. Throws OutputError.
  void save(const std::filesystem::path& file);

  /// Sets the document without an undo step (used by the undo commands).
  void set_doc(const MappingDocument& doc, int selected);

 signals:
  /// The document's content changed (an edit, undo, redo, reset).
  void changed();
  /// The selected region changed.
  void selection_changed(int region);
  /// A new document was loaded (reset()).
  void reloaded();
  /// The file name or the modified state changed.
  void title_changed();

 private:
  // Loads the fabrics of `doc` that are not loaded yet, keyed by what they
  // are (so an undo needs no reload); throws InputError.
  FabricSet load_needed_fabrics(const MappingDocument& doc);

  MappingDocument doc_;
  cv::Mat photo_;
  std::filesystem::path file_;
  FabricSet fabrics_;
  std::map<std::string, FabricImage> loaded_;  // by fabric key (file or spec with scale)
  int selected_ = -1;
  QUndoStack undo_;
  std::function<FabricRef(const FabricRef&)> resolver_;
};

}  // namespace toile::studio
