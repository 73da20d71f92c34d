#pragma once
// The studio's screenshot mode (toile-studio --screenshot OUT.png): writes a
// PNG of the whole window once it shows what was asked, then quits the
// application with exit code 0, or 1 with the reason on stderr. Nobody sees
// a dialog in this mode: an error the window shows ends the run (exit 1),
// and so does a wait that runs out.

#include <filesystem>

#include <QObject>

namespace toile::studio {

class MainWindow;

class Screenshot : public QObject {
  Q_OBJECT

 public:
  Screenshot(MainWindow* window, std::filesystem::path png);

  /// Once the mapping document is loaded and its full-resolution mapping
  /// shown (within 120 s).
  void when_mapped();
  /// Once the 3D workspace shows its garment, draped when `draped` (within 300 s).
  void when_garment_shown(bool draped);
  /// Once the window is shown and laid out.
  void after_show();

 private:
  // Fails the run after `seconds` unless the shot was taken.
  void give_up_after(int seconds, const char* waiting_for);
  // Takes the shot `delay_ms` from now (an event-loop turn to paint the last change).
  void shoot_in(int delay_ms);
  // Writes the window's PNG and quits.
  void take();
  void fail(const QString& reason);

  MainWindow* window_;
  std::filesystem::path png_;
  bool pending_ = true;  // neither taken nor failed
};

}  // namespace toile::studio
