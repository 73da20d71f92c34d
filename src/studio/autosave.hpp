#pragma once
// Autosave for crash recovery (recovery.hpp): while the mapping document has
// unsaved changes, it is written to this process's recovery file a few
// seconds after its last edit; a save or a clean close removes the file. At
// start, the documents a crashed studio left are offered back.

#include <functional>

#include <QObject>
#include <QTimer>

#include "studio/recovery.hpp"
#include "studio/studio_document.hpp"

class QWidget;

namespace toile::studio {

class Autosave : public QObject {
  Q_OBJECT

 public:
  /// Watches `doc`: `delay_ms` after an edit that leaves it modified, writes it to `store`.
  Autosave(StudioDocument* doc, RecoveryStore store, int delay_ms, QObject* parent = nullptr);

  /// Writes the document now if it has unsaved changes.
  void write_now();
  /// The document was saved, or the studio closes cleanly: no recovery needed.
  void clear();
  /// Asks (a message box on `parent`) whether to recover the newest document
  /// a crash left. On yes, `restore` takes it (false: it could not, and the
  /// files stay); on yes or discard, every file the crashes left goes.
  void offer(QWidget* parent, const std::function<bool(const RecoveredDocument&)>& restore);

 signals:
  /// Writing the recovery file failed (the reason).
  void failed(const QString& reason);

 private:
  StudioDocument* doc_;
  RecoveryStore store_;
  QTimer timer_;
};

}  // namespace toile::studio
