#include "studio/screenshot.hpp"

#include <cstdio>

#include <QCoreApplication>
#include <QTimer>

#include "studio/fitting_view.hpp"
#include "studio/fitting_workspace.hpp"
#include "studio/image_convert.hpp"
#include "studio/main_window.hpp"
#include "toile/error.hpp"

namespace fs = std::filesystem;

namespace toile::studio {

Screenshot::Screenshot(MainWindow* window, fs::path png)
    : QObject(window), window_(window), png_(std::move(png)) {
  connect(window_, &MainWindow::error_shown, this,
          [this](const QString& title, const QString& text) { fail(title + ": " + text); });
}

void Screenshot::when_mapped() {
  give_up_after(120, "the mapping");
  MappingWorkspace* mapping = window_->mapping();
  const auto try_now = [this, mapping] {
    if (pending_ && mapping->settled()) shoot_in(50);
  };
  connect(mapping, &MappingWorkspace::rendered, this, try_now);
  try_now();
}

void Screenshot::when_garment_shown(bool draped) {
  give_up_after(300, "the garment");
  FittingWorkspace* fitting = window_->fitting();
  connect(fitting, &FittingWorkspace::shown, this, [this, fitting, draped](bool is_draped) {
    if (!pending_ || is_draped != draped) return;
    pending_ = false;
    QTimer::singleShot(100, this, [this, fitting] {
      fitting->view()->wait_drawn();
      take();
    });
  });
}

void Screenshot::after_show() {
  shoot_in(300);
}

void Screenshot::give_up_after(int seconds, const char* waiting_for) {
  QTimer::singleShot(seconds * 1000, this, [this, seconds, waiting_for] {
    fail(QString("%1 was not shown within %2 s").arg(waiting_for).arg(seconds));
  });
}

void Screenshot::shoot_in(int delay_ms) {
  pending_ = false;
  QTimer::singleShot(delay_ms, this, &Screenshot::take);
}

void Screenshot::take() {
  try {
    save_png(window_->grab().toImage(), png_);
  } catch (const OutputError& e) {
    std::fprintf(stderr, "toile-studio: --screenshot: %s\n", e.what());
    QCoreApplication::exit(1);
    return;
  }
  QCoreApplication::exit(0);
}

void Screenshot::fail(const QString& reason) {
  if (!pending_) return;
  pending_ = false;
  std::fprintf(stderr, "toile-studio: --screenshot: %s\n", qPrintable(reason));
  // Queued: an error while opening comes before the event loop runs.
  QTimer::singleShot(0, [] { QCoreApplication::exit(1); });
}

}  // namespace toile::studio
