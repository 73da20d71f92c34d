#pragma once
// Simulate in the 3D workspace: drape() on a worker thread, with the cloth
// of every step handed to the GUI thread as the latest frame (the view
// takes one when it is ready to paint, so a slow paint skips frames instead
// of queueing them) through one atomic pointer, so the GUI thread never
// waits on the worker, not even for a lock a preempted worker holds; and
// Pause / Resume / Stop. Pause blocks the worker
// inside the progress callback, so the cloth keeps its state exactly.
//
// The run leaves one core to the GUI thread and runs at a lower scheduling
// priority (nice 10), its parallel loops too: on a machine with few cores,
// where the GUI thread, the renderer's threads and the solver's compete,
// the view must stay responsive (issue 7: ticks at least every 100 ms),
// and the solver loses only the time the GUI uses.

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <QFutureWatcher>
#include <QObject>
#include <QThreadPool>

#include "toile/drape/drape.hpp"
#include "toile/mesh/mesh_io.hpp"

namespace toile::studio {

/// The cloth at one step of a run.
struct DrapeFrame {
  std::string phase;  ///< "sewing" or "settling"
  int step = 0;
  double seam_gap = 0.0;  ///< m
  double max_speed = 0.0;
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;  ///< per particle, made on the worker thread
  std::vector<std::array<int, 3>> triangles;
};

/// What a run ended with: the result, or the error that stopped it. With
/// a result, also what the view shows of it, made on the worker thread so
/// the GUI only uploads it: the garment's mesh (garment_mesh), each
/// vertex's particle and each particle's strain (for the fit map).
struct DrapeOutcome {
  std::optional<DrapeResult> result;
  NamedMesh garment;
  std::vector<int> particle_of_vertex;
  std::vector<double> strain;
  QString error;
};

class DrapeRunner : public QObject {
  Q_OBJECT

 public:
  explicit DrapeRunner(QObject* parent = nullptr);
  /// Stops a run and waits for it.
  ~DrapeRunner() override;
  DrapeRunner(const DrapeRunner&) = delete;
  DrapeRunner& operator=(const DrapeRunner&) = delete;

  /// Starts drape(garment, body, settings) off the GUI thread; `finished`
  /// follows. The settings' on_progress and cancelled are the runner's.
  /// Ignored while a run is going.
  void start(Garment garment, DrapeBody body, DrapeSettings settings);
  bool running() const { return watcher_.isRunning(); }
  void set_paused(bool paused);
  /// Whether a paused run holds: the step that was in flight has ended and
  /// handed over its frame, and no step runs until it resumes.
  bool holding() const { return holding_; }
  /// Asks the run to stop after its current step (a paused run too).
  void stop();
  /// Waits until the run has ended (its `finished` is still delivered).
  void wait();

  /// The latest frame since the last call, if there is one. Lock-free.
  std::optional<DrapeFrame> take_frame();

 signals:
  void finished(const toile::studio::DrapeOutcome& outcome);

 private:
  void on_progress(const DrapeProgress& p);

  QThreadPool pool_;  // the run's own thread, so lowering its priority touches no other work
  QFutureWatcher<DrapeOutcome> watcher_;
  std::atomic<bool> cancelled_{false};
  std::mutex mutex_;  // guards the waits of a pause
  std::condition_variable resume_;
  std::atomic<bool> paused_{false};
  std::atomic<bool> holding_{false};
  // The newest frame not taken yet (owned; null: none). The worker swaps
  // a new one in and frees the one it replaces; the GUI swaps in null.
  std::atomic<DrapeFrame*> frame_{nullptr};
};

}  // namespace toile::studio
