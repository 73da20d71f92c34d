#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "test_util.hpp"
#include "toile/sim/cloth_solver.hpp"
#include "toile/sim/grid_cloth.hpp"

namespace toile {
namespace {

double surface_area(const ClothModel& m, const std::vector<Eigen::Vector3d>& x) {
  double area = 0.0;
  for (const Triangle& t : m.triangles) {
    area += 0.5 * (x[t.v[1]] - x[t.v[0]]).cross(x[t.v[2]] - x[t.v[0]]).norm();
  }
  return area;
}

struct Drape {
  double area;     // m²
  double lowest;   // m
  double fastest;  // m/s
  double highest;  // m
};

// A 0.5 m square of cotton shirting, tilted 30° about x, its low edge 5 cm
// above the floor y = 0, dropped and simulated for `seconds`.
Drape drape(Integrator integrator, double seconds) {
  GridClothSpec spec;
  spec.columns = spec.rows = 11;
  spec.width = spec.height = 0.5;
  const double tilt = std::numbers::pi / 6.0;
  spec.origin = Eigen::Vector3d(-0.25, 0.05, -0.25);
  spec.v_axis = Eigen::Vector3d(0.0, std::sin(tilt), std::cos(tilt));
  const ClothModel m = make_grid_cloth(spec);
  const FabricProperties& f = fabric_preset("cotton_shirting");

  SolverSettings settings;
  settings.integrator = integrator;
  settings.drag = 1.0;  // still air
  if (integrator == Integrator::kExplicit) {
    const double limit = ClothSolver(m, f, settings).explicit_time_step_limit();
    settings.substeps = static_cast<int>(std::ceil(settings.time_step / (0.5 * limit)));
  }
  ClothSolver solver(m, f, settings);
  PlaneCollider floor(0.0);
  solver.add_collider(floor);
  for (int i = 0; i < static_cast<int>(seconds / settings.time_step); ++i) {
    EXPECT_TRUE(solver.step().ok());
  }
  Drape d{surface_area(m, solver.state().positions), 1e9, 0.0, -1e9};
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    d.lowest = std::min(d.lowest, solver.state().positions[i].y());
    d.highest = std::max(d.highest, solver.state().positions[i].y());
    d.fastest = std::max(d.fastest, solver.state().velocities[i].norm());
  }
  return d;
}

TEST(Drape, BothSolversLaySquareFlatOnTheFloor) {
  TOILE_SKIP_UNDER_SANITIZERS("two whole drapes to rest");
  const double rest_area = 0.25;
  const double thickness = fabric_preset("cotton_shirting").thickness;
  const Drape xpbd = drape(Integrator::kXpbd, 2.0);
  const Drape explicit_euler = drape(Integrator::kExplicit, 2.0);
  for (const Drape& d : {xpbd, explicit_euler}) {
    EXPECT_GE(d.lowest, -thickness);  // nothing below the floor
    EXPECT_LE(d.highest, 0.01);       // lying on it, not resting tilted
    EXPECT_LT(d.fastest, 0.01);       // at rest
    EXPECT_NEAR(d.area, rest_area, 0.03 * rest_area);
  }
  EXPECT_NEAR(xpbd.area, explicit_euler.area, 0.03 * rest_area);
}

}  // namespace
}  // namespace toile
