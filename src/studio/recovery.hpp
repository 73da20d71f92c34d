#pragma once
// Autosave for crash recovery (docs/formats/studio-recovery.md): while a
// document has unsaved changes the studio writes it, every few seconds after
// an edit, to a recovery file of its own process; a clean exit (or a save)
// removes it. A recovery file whose process is gone was left by a crash, and
// the next start offers it.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <QDateTime>

#include "toile/mapping/document.hpp"

namespace toile::studio {

struct RecoveredDocument {
  MappingDocument doc;              ///< hrefs absolute
  std::filesystem::path original;   ///< the file it was edited from; empty if untitled
  QDateTime saved;                  ///< when the recovery file was written
  std::filesystem::path xml, info;  ///< the recovery files, to discard
};

class RecoveryStore {
 public:
  /// `dir` holds the recovery files (created when first written).
  /// `pid` names this process's files.
  RecoveryStore(std::filesystem::path dir, long long pid);

  /// Writes `doc` (hrefs absolute) as this process's recovery file,
  /// atomically. Throws OutputError.
  void write(const MappingDocument& doc, const std::filesystem::path& original);
  /// Removes this process's recovery file.
  void clear();
  /// Recovery files left by processes that are no longer running, newest
  /// first; unreadable ones are skipped.
  std::vector<RecoveredDocument> left_by_crashes() const;
  /// Removes a recovered document's files.
  static void discard(const RecoveredDocument& recovered);

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  long long pid_;
};

/// The recovery folder when none is given: $TOILE_STUDIO_RECOVERY, else the
/// studio's data folder / "recovery".
std::filesystem::path default_recovery_dir();

}  // namespace toile::studio
