#pragma once
// Renders the mapping off the GUI thread. Two lanes, each with its own
// renderer and at most one job in flight: the preview lane (the photo at
// screen resolution, for drags) and the full lane (full resolution, after a
// drag and for every other edit). A request made while its lane is busy
// waits as the lane's only pending request, so a fast drag renders its
// latest state, never a queue of stale ones.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <QFutureWatcher>
#include <QImage>
#include <QObject>
#include <opencv2/core.hpp>

#include "studio/preview.hpp"

namespace toile::studio {

struct RenderResult {
  std::uint64_t generation = 0;  ///< of the request, increasing
  bool full = false;             ///< full resolution (else the preview)
  std::vector<QImage> levels;    ///< the result and its halvings (image_pyramid)
  double scale = 1.0;            ///< result pixels per photo pixel
  double seconds = 0.0;          ///< the mapping and the conversion to QImage
  QString error;                 ///< what went wrong, if the render failed
};

class RenderService : public QObject {
  Q_OBJECT

 public:
  explicit RenderService(QObject* parent = nullptr);
  ~RenderService() override;

  /// The photo the next requests render on (8-bit BGR, full resolution).
  void set_photo(const cv::Mat& photo);
  /// The preview's scale (preview_scale_for_view); 1 renders previews at
  /// full resolution.
  void set_preview_scale(double scale) { preview_scale_ = scale; }

  /// Renders `regions` with `fabrics`: at the preview's scale when
  /// `preview` (and that is below 1), else at full resolution. Returns the
  /// request's generation.
  std::uint64_t request(const std::vector<RegionSpec>& regions, const FabricSet& fabrics,
                        bool preview);

  /// Whether a job is running or waiting.
  bool busy() const;

  /// Blocks until every job is done (for tests and shutdown).
  void wait_idle();

 signals:
  void rendered(const toile::studio::RenderResult& result);

 private:
  struct Job {
    std::uint64_t generation;
    std::vector<RegionSpec> regions;
    FabricSet fabrics;
    std::uint64_t photo_serial;
    int photo_cols;
    double scale;
  };
  struct Lane {
    bool preview = false;
    std::unique_ptr<PreviewRenderer> renderer;  // used only inside the lane's job
    std::uint64_t renderer_serial = 0;          // the photo it was made for
    std::optional<Job> pending;
    QFutureWatcher<RenderResult> watcher;
  };
  void start(Lane& lane);
  RenderResult run(Lane& lane, const Job& job);

  cv::Mat photo_;
  std::uint64_t photo_serial_ = 0;
  double preview_scale_ = 1.0;
  std::uint64_t generation_ = 0;
  Lane preview_lane_, full_lane_;
};

}  // namespace toile::studio
