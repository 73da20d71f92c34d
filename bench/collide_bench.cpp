// BodyCollider::resolve() on the real body (GarmentCode mean female, 47.5k
// triangles): particles in a shell 0–3 cm outside the surface move a few mm
// inward per call, as a dress settling in a drape's substeps, and the
// corrected positions feed the next call. After a warm-up of 20 calls, so
// the figures are the steady state (most particles resting on the body).
// Octree (with its candidate cache) against brute force (every triangle
// tested); particles numbered in spatial order (as a cloth's grid rows are)
// or at random. Counters per call; the CPU column is the whole process's
// (all threads).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "collide/collide_test_util.hpp"
#include "toile/collide/body_collider.hpp"

namespace toile {
namespace {

const TriangleMesh* body() {
  static const std::optional<TriangleMesh> mesh =
      test::read_obj(std::string(TOILE_SHARED_DATA) + "/bodies/garmentcode_mean_female.obj");
  return mesh ? &*mesh : nullptr;
}

void BM_Resolve(benchmark::State& state) {
  const TriangleMesh* mesh = body();
  if (!mesh) {
    state.SkipWithError("garmentcode_mean_female.obj is absent");
    return;
  }
  const auto particles = static_cast<std::size_t>(state.range(0));
  BodyColliderSettings settings;
  settings.use_octree = state.range(1) != 0;
  BodyCollider collider(*mesh, settings);
  const std::vector<Eigen::Vector3d> normals = vertex_normals(*mesh);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::size_t> picks(particles);
  for (std::size_t& pick : picks) {
    pick = static_cast<std::size_t>(u(rng) * mesh->triangle_count()) % mesh->triangles.size();
  }
  if (state.range(2) != 0) {
    // "ordered": particles numbered so that neighbours in memory are near
    // on the body, as a cloth's rows are: by the Morton code of their
    // triangle's first vertex on a 1 mm grid.
    const auto morton = [&](std::size_t triangle) {
      const Eigen::Vector3d q =
          (mesh->positions[static_cast<std::size_t>(mesh->triangles[triangle][0])].array() + 2.0) *
          1000.0;
      std::uint64_t code = 0;
      for (int bit = 0; bit < 21; ++bit) {
        for (int k = 0; k < 3; ++k) {
          code |= ((static_cast<std::uint64_t>(q[k]) >> bit) & 1U) << (3 * bit + k);
        }
      }
      return code;
    };
    std::sort(picks.begin(), picks.end(),
              [&](std::size_t a, std::size_t b) { return morton(a) < morton(b); });
  }
  std::vector<Eigen::Vector3d> x, step;
  for (std::size_t i = 0; i < particles; ++i) {
    const auto& t = mesh->triangles[picks[i]];
    double b1 = u(rng), b2 = u(rng);
    if (b1 + b2 > 1.0) b1 = 1.0 - b1, b2 = 1.0 - b2;
    const double b0 = 1.0 - b1 - b2;
    const auto at = [&](const std::vector<Eigen::Vector3d>& v, int k) {
      return v[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
    };
    const Eigen::Vector3d n =
        (b0 * at(normals, 0) + b1 * at(normals, 1) + b2 * at(normals, 2)).normalized();
    x.push_back(b0 * at(mesh->positions, 0) + b1 * at(mesh->positions, 1) +
                b2 * at(mesh->positions, 2) + 0.03 * u(rng) * n);
    step.push_back(-(0.002 + 0.003 * u(rng)) * n);  // 2–5 mm inward per substep
  }
  const std::vector<double> w(particles, 1.0);
  std::vector<Eigen::Vector3d> previous = x;
  const ContactParams contact{0.001, 0.4};  // 2 mm fabric, cotton-like friction
  const auto substep = [&] {
    previous = x;
    for (std::size_t i = 0; i < particles; ++i) x[i] += step[i];
    collider.resolve(previous, x, w, contact);
  };
  // Two frames (20 substeps) first: the shell reaches the body and the
  // caches fill (the first call searches every particle's inside box), so
  // the timed calls are the drape's steady state.
  for (int warm = 0; warm < 20; ++warm) substep();
  collider.reset_counters();
  for (auto _ : state) {
    substep();
    benchmark::ClobberMemory();
  }
  const CollisionCounters c = collider.counters();
  const auto calls = static_cast<double>(c.calls);
  state.counters["triangle_tests/call"] = static_cast<double>(c.triangle_tests) / calls;
  state.counters["tests/particle"] =
      static_cast<double>(c.triangle_tests) / static_cast<double>(c.particle_queries);
  state.counters["contacts/call"] = static_cast<double>(c.contacts) / calls;
  state.counters["cache_hit_rate"] =
      static_cast<double>(c.cache_hits) / static_cast<double>(c.particle_queries);
  state.counters["octree_depth"] = collider.octree().depth();
}
BENCHMARK(BM_Resolve)
    ->ArgNames({"particles", "octree", "ordered"})
    ->Args({2500, 1, 1})
    ->Args({10000, 1, 1})
    ->Args({2500, 1, 0})
    ->Args({10000, 1, 0})
    ->Args({2500, 0, 1})
    ->Args({10000, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace toile

BENCHMARK_MAIN();
