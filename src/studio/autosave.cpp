#include "studio/autosave.hpp"

#include <QMessageBox>
#include <QUndoStack>

#include "studio/qt_types.hpp"

namespace toile::studio {

Autosave::Autosave(StudioDocument* doc, RecoveryStore store, int delay_ms, QObject* parent)
    : QObject(parent), doc_(doc), store_(std::move(store)) {
  timer_.setSingleShot(true);
  connect(&timer_, &QTimer::timeout, this, &Autosave::write_now);
  // The undo stack's index moves after the edit's changed(): only then does
  // modified() tell.
  connect(doc_->undo_stack(), &QUndoStack::indexChanged, this, [this, delay_ms] {
    if (doc_->modified()) timer_.start(delay_ms);
  });
}

void Autosave::write_now() {
  if (!doc_->modified()) return;
  try {
    store_.write(doc_->doc(), doc_->file());
  } catch (const std::exception& e) {
    emit failed(QString::fromUtf8(e.what()));
  }
}

void Autosave::clear() {
  timer_.stop();
  store_.clear();
}

void Autosave::offer(QWidget* parent,
                     const std::function<bool(const RecoveredDocument&)>& restore) {
  const std::vector<RecoveredDocument> found = store_.left_by_crashes();
  if (found.empty()) return;
  const RecoveredDocument& r = found.front();
  const QString name =
      r.original.empty() ? tr("an untitled document") : to_qstring(r.original.filename());
  const auto answer = QMessageBox::question(
      parent, tr("Recover unsaved changes"),
      tr("Toile Studio did not close normally. Changes to %1 from %2 were saved for recovery.\n\n"
         "Recover them?")
          .arg(name, r.saved.toLocalTime().toString(Qt::TextDate)),
      QMessageBox::Yes | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Yes);
  if (answer == QMessageBox::Cancel) return;
  if (answer == QMessageBox::Yes && !restore(r)) return;
  for (const RecoveredDocument& old : found) RecoveryStore::discard(old);
  if (answer == QMessageBox::Yes) write_now();  // keep it recoverable under this process
}

}  // namespace toile::studio
