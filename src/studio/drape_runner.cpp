#include "studio/drape_runner.hpp"

#include <memory>

#include <QtConcurrent/QtConcurrentRun>

#include "studio/low_priority.hpp"
#include "toile/drape/drape_output.hpp"
#include "toile/drape/fit_map.hpp"
#include "toile/mesh/triangle_mesh.hpp"

#include "toile/error.hpp"

namespace toile::studio {
DrapeRunner::DrapeRunner(QObject* parent) : QObject(parent) {
  pool_.setMaxThreadCount(1);
  connect(&watcher_, &QFutureWatcher<DrapeOutcome>::finished, this,
          [this] { emit finished(watcher_.result()); });
}

DrapeRunner::~DrapeRunner() {
  stop();
  wait();
  delete frame_.exchange(nullptr);
}

void DrapeRunner::start(Garment garment, DrapeBody body, DrapeSettings settings) {
  if (running()) return;
  cancelled_ = false;
  {
    std::lock_guard lock(mutex_);
    paused_ = false;
  }
  delete frame_.exchange(nullptr);
  settings.on_progress = [this](const DrapeProgress& p) { on_progress(p); };
  settings.cancelled = [this] { return cancelled_.load(); };
  watcher_.setFuture(QtConcurrent::run(
      &pool_,
      [garment = std::move(garment), body = std::move(body), settings = std::move(settings)] {
        DrapeOutcome out;
        try {
          run_at_low_priority([&] {
            out.result = drape(garment, body, settings);
            out.garment = garment_mesh(out.result->cloth, &out.particle_of_vertex);
            out.strain = particle_strain(out.result->cloth);
          });
        } catch (const std::exception& e) {
          // InputError for a garment that cannot be sewn; anything else is
          // shown the same way rather than taking the app down.
          out.error = QString::fromUtf8(e.what());
        }
        return out;
      }));
}

void DrapeRunner::set_paused(bool paused) {
  {
    std::lock_guard lock(mutex_);
    paused_ = paused;
  }
  resume_.notify_all();
}

void DrapeRunner::stop() {
  {
    std::lock_guard lock(mutex_);  // so a worker about to wait sees it
    cancelled_ = true;
  }
  resume_.notify_all();
}

void DrapeRunner::wait() {
  watcher_.waitForFinished();
}

std::optional<DrapeFrame> DrapeRunner::take_frame() {
  const std::unique_ptr<DrapeFrame> f(frame_.exchange(nullptr));
  if (!f) return std::nullopt;
  return std::move(*f);
}

void DrapeRunner::on_progress(const DrapeProgress& p) {
  DrapeFrame f;
  f.phase = std::string(p.phase);
  f.step = p.step;
  f.seam_gap = p.seam_gap;
  f.max_speed = p.max_speed;
  if (p.positions) f.positions = *p.positions;
  if (p.triangles) {
    f.triangles.reserve(p.triangles->size());
    for (const Triangle& t : *p.triangles) f.triangles.push_back(t.v);
  }
  if (p.positions && p.triangles) {
    // Here rather than on the GUI thread, which only uploads them.
    TriangleMesh mesh;
    mesh.positions = f.positions;
    mesh.triangles = f.triangles;
    f.normals = vertex_normals(mesh);
  }
  delete frame_.exchange(new DrapeFrame(std::move(f)));
  if (!paused_) return;
  std::unique_lock lock(mutex_);
  holding_ = true;
  resume_.wait(lock, [this] { return !paused_ || cancelled_; });
  holding_ = false;
}

}  // namespace toile::studio
