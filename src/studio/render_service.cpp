#include "studio/render_service.hpp"

#include <chrono>
#include <exception>

#include <QtConcurrent/QtConcurrentRun>

#include "studio/image_convert.hpp"

namespace toile::studio {

RenderService::RenderService(QObject* parent) : QObject(parent) {
  preview_lane_.preview = true;
  for (Lane* lane : {&preview_lane_, &full_lane_}) {
    connect(&lane->watcher, &QFutureWatcher<RenderResult>::finished, this, [this, lane] {
      const RenderResult result = lane->watcher.result();
      if (lane->pending) start(*lane);
      emit rendered(result);
    });
  }
}

RenderService::~RenderService() {
  wait_idle();
}

void RenderService::set_photo(const cv::Mat& photo) {
  photo_ = photo;
  ++photo_serial_;
}

std::uint64_t RenderService::request(const std::vector<RegionSpec>& regions,
                                     const FabricSet& fabrics, bool preview) {
  const bool use_preview = preview && preview_scale_ < 1.0;
  Lane& lane = use_preview ? preview_lane_ : full_lane_;
  lane.pending = Job{++generation_, regions,     fabrics,
                     photo_serial_, photo_.cols, use_preview ? preview_scale_ : 1.0};
  if (!lane.watcher.isRunning()) start(lane);
  return generation_;
}

bool RenderService::busy() const {
  for (const Lane* lane : {&preview_lane_, &full_lane_}) {
    if (lane->watcher.isRunning() || lane->pending) return true;
  }
  return false;
}

void RenderService::wait_idle() {
  for (Lane* lane : {&preview_lane_, &full_lane_}) {
    while (lane->watcher.isRunning() || lane->pending) {
      lane->watcher.waitForFinished();
      if (lane->pending) start(*lane);
    }
  }
}

void RenderService::start(Lane& lane) {
  Job job = std::move(*lane.pending);
  lane.pending.reset();
  if (!lane.renderer || lane.renderer_serial != job.photo_serial ||
      lane.renderer->scale() != job.scale) {
    // Made here, on the GUI thread, while the lane is idle, so that the
    // job never shares the renderer.
    lane.renderer = std::make_unique<PreviewRenderer>(photo_, job.scale);
    lane.renderer_serial = job.photo_serial;
  }
  lane.watcher.setFuture(
      QtConcurrent::run([this, &lane, job = std::move(job)] { return run(lane, job); }));
}

RenderResult RenderService::run(Lane& lane, const Job& job) {
  RenderResult result;
  result.generation = job.generation;
  result.full = !lane.preview;
  result.scale = lane.renderer->scale();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const cv::Mat image = lane.renderer->render(job.regions, job.fabrics);
    result.scale = static_cast<double>(image.cols) / job.photo_cols;
    // The preview is shown as it is; the full result gets halvings so that
    // the view draws it at any zoom without rescaling 12 megapixels.
    result.levels = lane.preview ? std::vector<QImage>{to_qimage(image)} : image_pyramid(image);
  } catch (const std::exception& e) {
    result.error = QString::fromUtf8(e.what());
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace toile::studio
