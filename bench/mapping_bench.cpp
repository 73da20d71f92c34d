// Speed of the 2.5D mapping engine on a 12-megapixel photo (4000 × 3000)
// with one region covering 25% of it: the cached re-map (a fabric swap)
// against memcpy of the bytes it streams, the full first mapping, both warps,
// and OpenCV's cv::remap on the same map as a peer.

#include <cstring>
#include <vector>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <opencv2/imgproc.hpp>

#include "toile/image/shading.hpp"
#include "toile/mapping/mapper.hpp"
#include "toile/mapping/procedural_fabric.hpp"
#include "toile/mapping/region.hpp"
#include "toile/warp/inverse_bilinear_warp.hpp"
#include "toile/warp/two_pass_warp.hpp"

namespace toile {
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

// A 2000 × 1500 region (25% of the photo) with a 7 × 7 mesh whose interior
// points are pulled as a designer following folds would.
RegionSpec region(WarpMethod method) {
  RegionSpec r;
  r.name = "bench";
  r.fabric_id = "fabric";
  const cv::Rect2f box(1000, 750, 2000, 1500);
  r.shape.outline = {box.tl(), {box.x + box.width, box.y}, box.br(), {box.x, box.y + box.height}};
  r.placement.px_per_cm = 30;
  r.shading = {ShadingMode::kRatio, 1.0f, 0.3f, 0.9f};
  r.method = method;
  r.interpolation = Interpolation::kMonotoneCubic;
  r.source_mesh = make_control_mesh(cv::Rect2f(980, 730, 2040, 1540), 7, 7);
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

// The bytes a cached re-map streams: its cache (16 B per pixel) and the
// output pixels (3 B); BM_Memcpy copies as many.
std::size_t streamed_bytes(const RegionCache& c) {
  return c.pixels.size() * (16 + 3);
}

// memcpy of `range(0)` bytes per region pixel: 19 is what a cached re-map
// streams (16 B of cache, 3 B of output), 3 the region's image bytes alone.
void BM_Memcpy(benchmark::State& state) {
  const RegionCache cache = build_region(photo(), region(WarpMethod::kTwoPass));
  const std::size_t n = cache.pixels.size() * static_cast<std::size_t>(state.range(0));
  std::vector<char> a(n, 1), b(n);
  for (auto _ : state) {
    std::memcpy(b.data(), a.data(), n);
    benchmark::DoNotOptimize(b.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * n));
}

void BM_CachedRemap(benchmark::State& state) {
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(state.range(0)));
  set_vector_renderer_enabled(state.range(1) != 0);
  const RegionSpec r = region(WarpMethod::kTwoPass);
  const RegionCache cache = build_region(photo(), r);
  const FabricTexture tex = prepare_fabric_texture(fabrics().at("fabric"), r.shading.mode);
  cv::Mat out = photo().clone();
  for (auto _ : state) {
    render_region(cache, tex, r.placement, r.shading.gloss, out);
    benchmark::DoNotOptimize(out.data);
  }
  state.counters["pixels"] = static_cast<double>(cache.pixels.size());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * streamed_bytes(cache)));
  set_vector_renderer_enabled(true);
}

void BM_FirstMapping(benchmark::State& state) {
  const auto method = static_cast<WarpMethod>(state.range(0));
  const std::vector<RegionSpec> regions{region(method)};
  for (auto _ : state) {
    Mapper mapper(photo());  // nothing cached: warp + shade + composite
    const cv::Mat out = mapper.render(regions, fabrics());
    benchmark::DoNotOptimize(out.data);
  }
}

void BM_SamplingMap(benchmark::State& state) {
  const auto method = static_cast<WarpMethod>(state.range(0));
  const RegionSpec r = region(method);
  const cv::Rect roi = region_bounds(r.shape, 0, photo().size());
  for (auto _ : state) {
    const SamplingMap map =
        method == WarpMethod::kTwoPass
            ? two_pass_sampling_map(r.source_mesh, r.dest_mesh, roi, r.interpolation)
            : inverse_bilinear_sampling_map(r.source_mesh, r.dest_mesh, roi);
    benchmark::DoNotOptimize(map.uv.data);
  }
}

void BM_Shading(benchmark::State& state) {
  const RegionSpec r = region(WarpMethod::kTwoPass);
  const cv::Rect roi = region_bounds(r.shape, 0, photo().size());
  const cv::Mat mask = rasterize_region(r.shape, roi, 0);
  for (auto _ : state) {
    const ShadingField f = compute_shading(photo()(roi), mask, r.shading);
    benchmark::DoNotOptimize(f.beta.data);
  }
}

void BM_RegionMask(benchmark::State& state) {
  const RegionSpec r = region(WarpMethod::kTwoPass);
  const cv::Rect roi = region_bounds(r.shape, 0.8f, photo().size());
  for (auto _ : state) {
    const cv::Mat mask = rasterize_region(r.shape, roi, 0.8f);
    benchmark::DoNotOptimize(mask.data);
  }
}

void BM_BuildCache(benchmark::State& state) {
  const RegionSpec r = region(WarpMethod::kInverseBilinear);
  const cv::Rect roi = region_bounds(r.shape, 0, photo().size());
  const cv::Mat mask = rasterize_region(r.shape, roi, 0);
  const SamplingMap map = inverse_bilinear_sampling_map(r.source_mesh, r.dest_mesh, roi);
  const ShadingField shading = compute_shading(photo()(roi), mask, r.shading);
  for (auto _ : state) {
    const RegionCache cache = build_region_cache(mask, map, shading, 1.0f, {0, 0}, photo().size());
    benchmark::DoNotOptimize(cache.pixels.data());
  }
}

// OpenCV's remap with the same map (placement applied, fabric wrapped): only
// bilinear sampling, no shading or compositing.
void BM_CvRemapPeer(benchmark::State& state) {
  const RegionSpec r = region(WarpMethod::kTwoPass);
  const cv::Rect roi = region_bounds(r.shape, 0, photo().size());
  const SamplingMap map = two_pass_sampling_map(r.source_mesh, r.dest_mesh, roi, r.interpolation);
  const FabricImage& f = fabrics().at("fabric");
  const cv::Matx23d a = placement_transform(r.placement, mesh_bounds(r.source_mesh).tl(),
                                            f.texels_per_cm_x, f.texels_per_cm_y);
  cv::Mat mx(roi.size(), CV_32F), my(roi.size(), CV_32F);
  for (int y = 0; y < roi.height; ++y)
    for (int x = 0; x < roi.width; ++x) {
      const cv::Vec2f uv = map.uv.at<cv::Vec2f>(y, x);
      mx.at<float>(y, x) = static_cast<float>(a(0, 0) * uv[0] + a(0, 1) * uv[1] + a(0, 2) - 0.5);
      my.at<float>(y, x) = static_cast<float>(a(1, 0) * uv[0] + a(1, 1) * uv[1] + a(1, 2) - 0.5);
    }
  cv::Mat out(roi.size(), CV_8UC3);
  for (auto _ : state) {
    cv::remap(f.bgr, out, mx, my, cv::INTER_LINEAR, cv::BORDER_WRAP);
    benchmark::DoNotOptimize(out.data);
  }
  state.counters["pixels"] = static_cast<double>(roi.area());
}

// The paper's two-pass warp applied directly to an RGB image (the fabric
// laid on the source plane) rather than to coordinates.
void BM_TwoPassImageWarp(benchmark::State& state) {
  const RegionSpec r = region(WarpMethod::kTwoPass);
  const cv::Rect roi = region_bounds(r.shape, 0, photo().size());
  cv::Mat src;
  photo()(cv::Rect(960, 710, 2080, 1580)).convertTo(src, CV_32FC3, 1.0 / 255);
  for (auto _ : state) {
    const cv::Mat out =
        two_pass_mesh_warp(src, {960, 710}, r.source_mesh, r.dest_mesh, roi, r.interpolation);
    benchmark::DoNotOptimize(out.data);
  }
}

BENCHMARK(BM_Memcpy)
    ->ArgName("bytes_per_pixel")
    ->Arg(16 + 3)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_CachedRemap)
    ->ArgNames({"threads", "avx2"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_CvRemapPeer)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FirstMapping)
    ->Arg(static_cast<int>(WarpMethod::kTwoPass))
    ->Arg(static_cast<int>(WarpMethod::kInverseBilinear))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SamplingMap)
    ->Arg(static_cast<int>(WarpMethod::kTwoPass))
    ->Arg(static_cast<int>(WarpMethod::kInverseBilinear))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Shading)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RegionMask)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BuildCache)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TwoPassImageWarp)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace toile

BENCHMARK_MAIN();
