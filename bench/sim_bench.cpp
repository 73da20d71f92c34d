// Speed of the cloth solvers: one step of a square of cotton shirting (1 m,
// n × n particles, structural + shear + bending springs) falling onto the
// floor, at about 1k, 10k and 50k particles. XPBD steps 1/60 s in 10
// substeps; the explicit integrator steps half its stable limit (one
// substep), so it needs many steps per XPBD step — the docs compare both per
// simulated second. Load phase: gravity and Provot's length correction on.

#include <cmath>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "toile/pattern/sample_garments.hpp"
#include "toile/sim/cloth_solver.hpp"
#include "toile/sim/fabric_properties.hpp"
#include "toile/sim/garment_cloth.hpp"
#include "toile/sim/grid_cloth.hpp"
#include "toile/sim/sewing.hpp"

namespace toile {
namespace {

ClothModel falling_square(int n) {
  GridClothSpec spec;
  spec.columns = spec.rows = n;
  spec.origin = Eigen::Vector3d(-0.5, 0.05, -0.5);
  spec.v_axis = Eigen::Vector3d::UnitZ();
  return make_grid_cloth(spec);
}

void BM_Step(benchmark::State& state, Integrator integrator) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const ClothModel model = falling_square(n);
  const FabricProperties& fabric = fabric_preset("cotton_shirting");
  SolverSettings settings;
  settings.integrator = integrator;
  if (integrator == Integrator::kExplicit) {
    settings.substeps = 1;
    settings.time_step = 0.5 * ClothSolver(model, fabric, settings).explicit_time_step_limit();
  }
  ClothSolver solver(model, fabric, settings);
  PlaneCollider floor(0.0);
  solver.add_collider(floor);
  for (auto _ : state) {
    if (!solver.step().ok()) state.SkipWithError("the stability guard stopped the run");
  }
  const double particles = n * n;
  state.counters["particles"] = particles;
  state.counters["step_s"] = settings.time_step;  // simulated time per step
  // Seconds per particle-step, shown with an SI prefix ("n": ns).
  state.counters["per_particle_step"] = benchmark::Counter(
      particles, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {32, 100, 224}) {  // 1024, 10 000, 50 176 particles
    for (int threads : {1, 2}) b->Args({n, threads});
  }
  b->ArgNames({"n", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK_CAPTURE(BM_Step, xpbd, Integrator::kXpbd)->Apply(sizes);
BENCHMARK_CAPTURE(BM_Step, explicit, Integrator::kExplicit)->Apply(sizes);

// Sewing each sample garment from its pieces on a cylinder (no body): the
// paper's unload/load schedule with XPBD at the 2 cm draping default, until
// every seam gap is below 1 mm.
void BM_SewSampleGarment(benchmark::State& state, const char* name) {
  const ClothModel start = garment_cloth(make_sample_garment(name), 2.0, cylinder_placement);
  SewingReport report;
  for (auto _ : state) {
    ClothModel model = start;
    report = sew(model, fabric_preset("cotton_shirting"), SolverSettings{}, SewingSettings{});
    benchmark::DoNotOptimize(model.positions.data());
  }
  state.counters["particles"] = start.particle_count();
  state.counters["seam_pairs"] = static_cast<double>(start.seams.size());
  state.counters["steps"] = report.steps;
  state.counters["sewn"] = report.sewn ? 1 : 0;
  state.counters["gap_mm"] = 1e3 * report.max_gap.back();
}
BENCHMARK_CAPTURE(BM_SewSampleGarment, straight_skirt, "straight_skirt")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_SewSampleGarment, aline_skirt, "aline_skirt")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_SewSampleGarment, tshirt, "tshirt")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_SewSampleGarment, sleeveless_dress, "sleeveless_dress")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace toile

BENCHMARK_MAIN();
