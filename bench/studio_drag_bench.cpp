// The studio's drag preview (issue 6): a mesh point dragged on a
// 12-megapixel photo must update the visible result in under 50 ms. The
// scene is the built-in sample scaled to 3000 × 4000 (12 MP): the dress
// region with its 9 × 7 mesh bent along the skirt's flare, ratio shading
// with gloss, the plaid. One iteration is one update of a replayed drag: the
// point moves a step (drag_mesh_points, with the fold-over check), the region
// is mapped again and the result converted to the QImage the work window
// draws. The preview renders on the photo brought down to the view's
// resolution: 1/4 when the photo fits a 1600 × 1000 window, at most about
// 2 megapixels when zoomed in. The same update at full resolution, and the
// render after release (full resolution plus the display pyramid), are there
// for comparison.

#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include "studio/image_convert.hpp"
#include "studio/mesh_edit.hpp"
#include "studio/preview.hpp"
#include "toile/mapping/sample_scene.hpp"

namespace toile::studio {
namespace {

constexpr int kWidth = 3000, kHeight = 4000;

struct Scene {
  cv::Mat photo;
  std::vector<RegionSpec> regions;
  FabricSet fabrics;
};

const Scene& scene() {
  static const Scene s = [] {
    const SampleScene sample = make_sample_scene("plaid");
    Scene out;
    cv::resize(sample.photo, out.photo, cv::Size(kWidth, kHeight), 0, 0, cv::INTER_CUBIC);
    // The document's regions scaled with the photo, as the preview scales them down.
    out.regions = {scale_region(sample.document.regions.front(),
                                static_cast<double>(kWidth) / sample.photo.cols)};
    out.fabrics = load_fabrics(sample.document, {});
    return out;
  }();
  return s;
}

// Replays a drag of mesh point (4, 3) in the middle of the skirt: 8 px steps
// back and forth over 160 px, as a hand moves it. range(0): the view's
// screen pixels per 100 photo pixels (25: fitted in the window; 100: zoomed
// to 100%, which the preview caps at about 2 megapixels; 0: no preview, full
// resolution); range(1): falloff radius in photo pixels (0: the point alone).
void BM_DragUpdate(benchmark::State& state) {
  const Scene& s = scene();
  const double zoom = static_cast<double>(state.range(0)) / 100.0;
  const auto falloff = static_cast<float>(state.range(1));
  PreviewRenderer renderer(s.photo, zoom > 0 ? preview_scale_for_view(s.photo.size(), zoom) : 1.0);
  std::vector<RegionSpec> regions = s.regions;
  const ControlMesh start = regions[0].dest_mesh;
  const int point = 4 * start.cols + 3;
  renderer.render(regions, s.fabrics);  // the state before the drag is on screen
  int step = 0;
  for (auto _ : state) {
    const int phase = step++ % 40;
    const float dx = 8.0f * static_cast<float>(phase < 20 ? phase : 40 - phase);
    regions[0].dest_mesh = drag_mesh_points(start, {point}, {dx, 0.5f * dx}, falloff, false).mesh;
    const QImage shown = to_qimage(renderer.render(regions, s.fabrics));
    benchmark::DoNotOptimize(shown.constBits());
  }
  state.counters["preview_px"] = renderer.photo().cols * renderer.photo().rows;
}

// After release: the full-resolution render and the display pyramid.
void BM_ReleaseFullRender(benchmark::State& state) {
  const Scene& s = scene();
  PreviewRenderer renderer(s.photo, 1.0);
  std::vector<RegionSpec> regions = s.regions;
  renderer.render(regions, s.fabrics);
  int step = 0;
  for (auto _ : state) {
    regions[0].dest_mesh.at(4, 3).x += (step++ % 2 ? -8.0f : 8.0f);
    const std::vector<QImage> levels = image_pyramid(renderer.render(regions, s.fabrics));
    benchmark::DoNotOptimize(levels.front().constBits());
  }
}

BENCHMARK(BM_DragUpdate)
    ->ArgNames({"zoom_pct", "falloff_px"})
    ->Args({25, 0})
    ->Args({25, 600})
    ->Args({100, 0})
    ->Args({0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_ReleaseFullRender)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace toile::studio

BENCHMARK_MAIN();
