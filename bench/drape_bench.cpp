// Issue 4's speed goal: the sample sleeveless dress (drafted to the body),
// sewn and draped until at
// rest, on a body of about 50k triangles (the GarmentCode mean female,
// 47,500) and on the built-in avatar, at the default 2 cm particle spacing
// and at the 1 cm detail setting. Wall time of drape() alone (the body and
// its landmarks are loaded once, outside the timing); the report's numbers
// go out as counters.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "toile/avatar/avatar.hpp"
#include "toile/drape/drape.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace toile {
namespace {

const std::filesystem::path kGarmentCodeBody =
    std::filesystem::path(TOILE_SHARED_DATA) / "bodies" / "garmentcode_mean_female.obj";

const DrapeBody* body(bool real) {
  static std::unique_ptr<DrapeBody> avatar, garmentcode;
  if (!real) {
    if (!avatar) avatar = std::make_unique<DrapeBody>(avatar_body(kDefaultAvatarSize));
    return avatar.get();
  }
  if (!std::filesystem::exists(kGarmentCodeBody)) return nullptr;
  if (!garmentcode) garmentcode = std::make_unique<DrapeBody>(load_body(kGarmentCodeBody));
  return garmentcode.get();
}

void drape_dress(benchmark::State& state, bool real, double grid_cm, bool octree) {
  const DrapeBody* b = body(real);
  if (!b) {
    state.SkipWithError("../shared/data is absent");
    return;
  }
  // Drafted to the body, as `toile drape` drafts its samples.
  const Garment dress = make_sample_garment("sleeveless_dress", body_measurements(*b));
  DrapeSettings settings;
  settings.grid_cm = grid_cm;
  settings.collider.use_octree = octree;
  DrapeReport report;
  for (auto _ : state) report = drape(dress, *b, settings).report;
  state.counters["particles"] = report.particles;
  state.counters["body_triangles"] = report.body_triangles;
  state.counters["steps"] = report.sewing_steps + report.settle_steps;
  state.counters["sewing_s"] = report.seconds_sewing;
  state.counters["settle_s"] = report.seconds_settle;
  state.counters["at_rest"] = report.at_rest;
  state.counters["gap_mm"] = report.seam_gap_max_mm;
  state.counters["inside"] = report.penetrating_particles;
  state.counters["strain_p99"] = report.strain_p99;
  state.counters["tests_per_query"] =
      static_cast<double>(report.collision_tests) / static_cast<double>(report.collision_queries);
}

void BM_DressGarmentCodeBody2cm(benchmark::State& s) {
  drape_dress(s, true, 2.0, true);
}
void BM_DressGarmentCodeBody1cm(benchmark::State& s) {
  drape_dress(s, true, 1.0, true);
}
void BM_DressAvatar2cm(benchmark::State& s) {
  drape_dress(s, false, 2.0, true);
}

BENCHMARK(BM_DressGarmentCodeBody2cm)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_DressGarmentCodeBody1cm)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_DressAvatar2cm)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace toile

BENCHMARK_MAIN();
