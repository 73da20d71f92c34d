#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include <tbb/global_control.h>

#include "test_util.hpp"
#include "toile/error.hpp"
#include "toile/sim/cloth_solver.hpp"
#include "toile/sim/grid_cloth.hpp"
#include "toile/sim/spring_coloring.hpp"

namespace toile {
namespace {

// A 1 m square of 21 × 21 particles hanging in the xy plane (warp vertical),
// top corners fixed.
ClothModel hanging_square(int n = 21) {
  GridClothSpec spec;
  spec.columns = n;
  spec.rows = n;
  spec.origin = Eigen::Vector3d(-0.5, 0.0, 0.0);
  ClothModel m = make_grid_cloth(spec);
  m.fixed = {(n - 1) * n, n * n - 1};
  return m;
}

// The largest strain (l − l0)/l0 over the structural and shear springs.
// Over the structural springs, the ones Provot's correction limits.
double max_strain(const ClothModel& m, const std::vector<Eigen::Vector3d>& x) {
  double strain = 0.0;
  for (const Spring& s : m.springs) {
    if (s.kind != SpringKind::kStructural) continue;
    strain = std::max(strain, (x[s.b] - x[s.a]).norm() / s.rest_length - 1.0);
  }
  return strain;
}

SolverSettings explicit_settings(const ClothModel& m, const FabricProperties& f) {
  SolverSettings settings;
  settings.integrator = Integrator::kExplicit;
  settings.substeps = 1;
  settings.time_step = 0.5 * ClothSolver(m, f, settings).explicit_time_step_limit();
  return settings;
}

TEST(ClothSolver, FreeFallFollowsSymplecticEulerExactly) {
  // An unconstrained cloth falls without deforming, so the springs exert no
  // force and every particle follows v_k = −g h k, y_n = y0 − g h² n(n+1)/2.
  GridClothSpec spec;
  spec.columns = 4;
  spec.rows = 3;
  spec.v_axis = Eigen::Vector3d::UnitZ();
  const ClothModel m = make_grid_cloth(spec);
  const FabricProperties& f = fabric_preset("cotton_shirting");
  for (Integrator integrator : {Integrator::kExplicit, Integrator::kXpbd}) {
    SolverSettings settings;
    settings.integrator = integrator;
    settings.time_step = 0.01;
    settings.substeps = 4;
    if (integrator == Integrator::kExplicit) {  // stable substeps, or round-off grows
      const double limit = ClothSolver(m, f, settings).explicit_time_step_limit();
      settings.substeps = static_cast<int>(std::ceil(settings.time_step / (0.5 * limit)));
    }
    ClothSolver solver(m, f, settings);
    for (int i = 0; i < 25; ++i) ASSERT_TRUE(solver.step().ok());
    const double h = settings.time_step / settings.substeps, n = 25.0 * settings.substeps;
    const double g = 9.81;
    for (int p = 0; p < m.particle_count(); ++p) {
      EXPECT_NEAR(solver.state().positions[p].y(), -g * h * h * n * (n + 1) / 2, 1e-12);
      // Velocities come from positions, (x − x_prev)/h: round-off of 1e-16 m / h.
      EXPECT_NEAR(solver.state().velocities[p].y(), -g * h * n, 1e-9);
      EXPECT_NEAR(solver.state().positions[p].x(), m.positions[p].x(), 1e-15);
    }
  }
}

TEST(ClothSolver, ProvotCorrectionBoundsTheStretchOfAHangingSquare) {
  TOILE_SKIP_UNDER_SANITIZERS("a hanging square to rest");
  // Soft on purpose: the weight (0.2 kg/m² · 1 m² · 9.81 = 1.96 N) hangs from
  // the top edge of a 1 m wide sheet of stretch stiffness 5 N/m, so the top
  // rows strain by about 1.96 / 5 ≈ 0.4 on average and more near the two
  // corners that carry it — far beyond 2τc = 0.2 unless the correction holds
  // every spring at (1 + τc)·l0, the case Provot 1995 shows super-elongation with.
  const ClothModel m = hanging_square();
  FabricProperties f;
  f.name = "soft";
  f.areal_density = 200.0;
  f.stretch_warp = f.stretch_weft = 5.0;
  f.shear = 5.0;
  f.bending = 1e-6;
  f.damping = 2e-3;
  f.thickness = 1e-3;
  SolverSettings settings = explicit_settings(m, f);
  const int steps = static_cast<int>(std::ceil(1.5 / settings.time_step));  // 1.5 s

  ClothSolver corrected(m, f, settings);
  ClothSolver free(m, f, settings);
  for (int i = 0; i < steps; ++i) {
    ASSERT_TRUE(corrected.step(kLoadPhase).ok());
    ASSERT_TRUE(
        free.step({.gravity = true, .hold_constraints = true, .length_correction = false}).ok());
  }
  // The correction stops at its cap of 100 passes a hair above the limit:
  // 1e-3 of strain is 0.05 mm on these 5 cm springs.
  const double tau = settings.stretch_limit;
  EXPECT_LE(max_strain(m, corrected.state().positions), tau + 1e-3);
  EXPECT_GT(max_strain(m, free.state().positions), 2.0 * tau);
  // The fixed corners stayed.
  EXPECT_EQ(corrected.state().positions[420], m.positions[420]);
  EXPECT_EQ(free.state().positions[440], m.positions[440]);
}

ClothModel stretched_square() {
  GridClothSpec spec;
  spec.columns = 6;
  spec.rows = 6;
  spec.width = spec.height = 0.25;
  ClothModel m = make_grid_cloth(spec);
  // Stretch by 20% along x and 10% along y, and shear by 5%.
  for (Eigen::Vector3d& p : m.positions)
    p = Eigen::Vector3d(1.2 * p.x() + 0.05 * p.y(), 1.1 * p.y(), 0.0);
  return m;
}

TEST(ClothSolver, ExplicitEnergyNeverIncreasesWithDamping) {
  // Symplectic Euler's energy error oscillates by about ½ h² ω² of a mode's
  // energy per step while Rayleigh damping removes h·β ω² of it, so with
  // β > h/2 (here β = 2e-4 s, h ≈ 5e-5 s) the total energy falls every step.
  const ClothModel m = stretched_square();
  FabricProperties f = fabric_preset("cotton_shirting");
  f.damping = 2e-4;
  SolverSettings settings = explicit_settings(m, f);
  ASSERT_LT(settings.time_step, f.damping / 2);
  ClothSolver solver(m, f, settings);
  const StepMode no_gravity{
      .gravity = false, .hold_constraints = false, .length_correction = false};
  const double e0 = solver.kinetic_energy() + solver.spring_energy();
  ASSERT_GT(e0, 0.0);
  double previous = e0;
  for (int i = 0; i < 1000; ++i) {
    ASSERT_TRUE(solver.step(no_gravity).ok());
    const double e = solver.kinetic_energy() + solver.spring_energy();
    ASSERT_LE(e, previous + 1e-12 * e0) << "step " << i;
    previous = e;
  }
  EXPECT_LT(previous, 0.05 * e0);
}

TEST(ClothSolver, XpbdKineticEnergyDecays) {
  const ClothModel m = stretched_square();
  FabricProperties f = fabric_preset("cotton_shirting");
  SolverSettings settings;  // XPBD, 1/60 s in 10 substeps
  ClothSolver solver(m, f, settings);
  const StepMode no_gravity{
      .gravity = false, .hold_constraints = false, .length_correction = false};
  const double e0 = solver.spring_energy();
  double peak = 0.0;
  for (int i = 0; i < 60; ++i) {
    ASSERT_TRUE(solver.step(no_gravity).ok());
    peak = std::max(peak, solver.kinetic_energy());
  }
  // The energy of the stretch is gone within a second. What kinetic energy
  // remains (2·10⁻⁵ of it) is a slow rigid spin: one Gauss–Seidel pass does
  // not conserve angular momentum exactly.
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(solver.kinetic_energy(), 1e-2 * peak);
  EXPECT_LT(solver.kinetic_energy() + solver.spring_energy(), 1e-4 * e0);
  EXPECT_LT(max_strain(m, solver.state().positions), 0.01);
}

TEST(ClothSolver, StabilityGuardStopsAnUnstableRunAtTheLastGoodState) {
  const ClothModel m = hanging_square(11);
  FabricProperties f = fabric_preset("denim");
  f.stretch_warp = f.stretch_weft = 1e7;  // N/m, with a 1/60 s step: far past the limit
  SolverSettings settings;
  settings.integrator = Integrator::kExplicit;
  settings.substeps = 1;
  ClothSolver solver(m, f, settings);
  ASSERT_GT(settings.time_step, 100 * solver.explicit_time_step_limit());

  StepReport report;
  ClothState before;
  int steps = 0;
  while (report.ok() && steps < 200) {
    before = solver.state();
    report = solver.step(kLoadPhase);
    ++steps;
  }
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.step, steps);
  EXPECT_GE(report.particle, 0);
  EXPECT_LT(report.particle, m.particle_count());
  EXPECT_TRUE(report.status == StepStatus::kTooFast || report.status == StepStatus::kNotFinite);
  // The state is the one before the failing step: finite, and slower than the limit.
  EXPECT_EQ(solver.state().positions, before.positions);
  EXPECT_EQ(solver.state().velocities, before.velocities);
  for (std::size_t i = 0; i < before.positions.size(); ++i) {
    ASSERT_TRUE(solver.state().positions[i].allFinite());
    ASSERT_LE(solver.state().velocities[i].norm(), settings.max_speed);
  }
  // Stopped: a further step reports the same failure and moves nothing.
  const StepReport again = solver.step(kLoadPhase);
  EXPECT_EQ(again.step, report.step);
  EXPECT_EQ(again.particle, report.particle);
  EXPECT_EQ(solver.state().positions, before.positions);
}

TEST(ClothSolver, ConstraintPointsHoldOnlyInLoadPhases) {
  GridClothSpec spec;
  spec.columns = spec.rows = 5;
  spec.width = spec.height = 0.2;
  spec.v_axis = Eigen::Vector3d::UnitZ();
  ClothModel m = make_grid_cloth(spec);
  const Eigen::Vector3d target = m.positions[12];
  m.constraints = {{12, target}};
  ClothSolver solver(m, fabric_preset("cotton_shirting"), SolverSettings{});
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(solver.step(kLoadPhase).ok());
  EXPECT_EQ(solver.state().positions[12], target);
  EXPECT_LT(solver.state().positions[0].y(), target.y() - 0.01);  // the rest hangs down

  const Eigen::Vector3d moved = target + Eigen::Vector3d(0.05, 0.0, 0.0);
  solver.set_constraint_target(0, moved);
  ASSERT_TRUE(solver.step(kLoadPhase).ok());
  EXPECT_EQ(solver.state().positions[12], moved);

  // Unload: the point is free and moves with the cloth.
  for (Eigen::Vector3d& v : solver.state().velocities) v = Eigen::Vector3d(0.0, 0.5, 0.0);
  ASSERT_TRUE(solver.step(kUnloadPhase).ok());
  EXPECT_GT(solver.state().positions[12].y(), moved.y() + 0.001);
  EXPECT_THROW(solver.set_constraint_target(1, moved), InputError);
}

TEST(ClothSolver, ResultDoesNotDependOnTheThreadCount) {
  const ClothModel m = hanging_square(41);  // colours larger than one task
  const auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    ClothSolver solver(m, fabric_preset("jersey_knit"), SolverSettings{});
    for (int i = 0; i < 5; ++i) EXPECT_TRUE(solver.step().ok());
    return solver.state().positions;
  };
  EXPECT_EQ(run(1), run(4));
}

TEST(SpringColoring, NoColorSharesAParticle) {
  const ClothModel m = hanging_square(9);
  const std::vector<int> colors = color_springs(m.springs, m.particle_count());
  ASSERT_EQ(colors.size(), m.springs.size());
  std::set<std::pair<int, int>> used;  // (colour, particle)
  std::vector<int> degree(m.particle_count(), 0);
  for (std::size_t i = 0; i < m.springs.size(); ++i) {
    EXPECT_TRUE(used.insert({colors[i], m.springs[i].a}).second);
    EXPECT_TRUE(used.insert({colors[i], m.springs[i].b}).second);
    ++degree[m.springs[i].a];
    ++degree[m.springs[i].b];
  }
  const int max_degree = *std::max_element(degree.begin(), degree.end());
  EXPECT_LE(*std::max_element(colors.begin(), colors.end()) + 1, 2 * max_degree - 1);
}

}  // namespace
}  // namespace toile
