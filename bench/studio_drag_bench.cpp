// The studio's drag preview (issue 6): a mesh point dragged on a
// 12-megapixel photo (4000 × 3000; one region over 25% of it, a 7 × 7 mesh,
// ratio shading with gloss, the plaid) must update the visible result in
// under 50 ms. One iteration is one update of a replayed drag: the point
// moves a step (drag_mesh_points, with the fold-over check), the region is
// re-mapped and the result converted to the QImage the work window draws.
// The preview renders on the photo brought down to the view's resolution:
// 1/4 when the photo fits a 1600 × 1000 window (the work window then shows
// it about 1000 px wide), and at most about 2 megapixels when zoomed in. The
// same update at full resolution, and the render after release (full
// resolution plus the display pyramid), are there for comparison.

#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include "studio/image_convert.hpp"
#include "studio/mesh_edit.hpp"
#include "studio/preview.hpp"
#include "toile/mapping/procedural_fabric.hpp"

namespace toile::studio {
namespace {

constexpr int kWidth = 4000, kHeight = 3000;

const cv::Mat& photo() {
  static const cv::Mat img = [] {
    cv::Mat m(kHeight, kWidth, CV_8UC3);
    cv::RNG rng(1);
    cv::Mat small(kHeight / 50, kWidth / 50, CV_8UC3);
    rng.fill(small, cv::RNG::UNIFORM, cv::Scalar::all(60), cv::Scalar::all(250));
    cv::resize(small, m, m.size(), 0, 0, cv::INTER_CUBIC);  // smooth "shading"
    return m;
  }();
  return img;
}

// As bench/mapping_bench.cpp: a 2000 × 1500 region with a bent 7 × 7 mesh.
RegionSpec region() {
  RegionSpec r;
  r.name = "bench";
  r.fabric_id = "fabric";
  const cv::Rect2f box(1000, 750, 2000, 1500);
  r.shape.outline = {box.tl(), {box.x + box.width, box.y}, box.br(), {box.x, box.y + box.height}};
  r.feather_px = 0.8f;
  r.placement.px_per_cm = 30;
  r.shading = {ShadingMode::kRatio, 1.0f, 0.3f, 0.9f};
  r.source_mesh = make_grid_mesh(cv::Rect2f(980, 730, 2040, 1540), 7, 7);
  r.dest_mesh = r.source_mesh;
  cv::RNG rng(3);
  for (int i = 1; i < 6; ++i)
    for (int j = 1; j < 6; ++j)
      r.dest_mesh.at(i, j) += cv::Point2f(rng.uniform(-60.f, 60.f), rng.uniform(-60.f, 60.f));
  return r;
}

const FabricSet& fabrics() {
  static const FabricSet set{{"fabric", make_procedural_fabric("plaid")}};
  return set;
}

// Replays a drag of the centre point (3, 3): 4 px steps back and forth over
// 80 px, as a hand moves it. range(0): the view's screen pixels per 100 photo
// pixels (25: fitted in the window; 100: zoomed to 100%, which the preview
// caps at about 2 megapixels; 0: no preview, full resolution); range(1):
// falloff radius in photo pixels (0: the point alone).
void BM_DragUpdate(benchmark::State& state) {
  const double zoom = static_cast<double>(state.range(0)) / 100.0;
  const auto falloff = static_cast<float>(state.range(1));
  PreviewRenderer renderer(photo(), zoom > 0 ? preview_scale_for_view(photo().size(), zoom) : 1.0);
  std::vector<RegionSpec> regions{region()};
  const ControlMesh start = regions[0].dest_mesh;
  const int centre = 3 * start.cols + 3;
  renderer.render(regions, fabrics());  // the state before the drag is on screen
  int step = 0;
  for (auto _ : state) {
    const int phase = step++ % 40;
    const float dx = 4.0f * static_cast<float>(phase < 20 ? phase : 40 - phase);
    regions[0].dest_mesh = drag_mesh_points(start, {centre}, {dx, 0.5f * dx}, falloff, false).mesh;
    const QImage shown = to_qimage(renderer.render(regions, fabrics()));
    benchmark::DoNotOptimize(shown.constBits());
  }
  state.counters["preview_px"] = renderer.photo().cols * renderer.photo().rows;
}

// After release: the full-resolution render and the display pyramid.
void BM_ReleaseFullRender(benchmark::State& state) {
  PreviewRenderer renderer(photo(), 1.0);
  std::vector<RegionSpec> regions{region()};
  renderer.render(regions, fabrics());
  int step = 0;
  for (auto _ : state) {
    regions[0].dest_mesh.at(3, 3).x += (step++ % 2 ? -4.0f : 4.0f);
    const std::vector<QImage> levels = image_pyramid(renderer.render(regions, fabrics()));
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
