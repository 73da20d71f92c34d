#include <gtest/gtest.h>

#include <cmath>

#include "default_avatar.hpp"
#include "toile/collide/collider.hpp"
#include "toile/drape/drape.hpp"
#include "toile/mesh/self_intersection.hpp"
#include "toile/pattern/sample_garments.hpp"
#include "toile/sim/cloth_solver.hpp"
#include "toile/sim/grid_cloth.hpp"

namespace toile {
namespace {

// A square of cloth hanging in a vertical plane, its lower edge just over a
// floor, let go: it crumples onto the floor, folding over itself.
struct FoldRun {
  int crossings = 0;
  double lowest = 0.0;   // m
  double highest = 0.0;  // m
  bool stable = true;
};

FoldRun drop_a_square_onto_the_floor(double self_collision_thickness, int steps) {
  GridClothSpec spec;
  spec.columns = spec.rows = 33;
  spec.width = spec.height = 0.8;
  spec.origin = Eigen::Vector3d(-0.4, 0.01, 0.0);
  ClothModel model = make_grid_cloth(spec);
  // A slight wave across the sheet, so that it folds rather than piling up
  // in place.
  for (int i = 0; i < model.particle_count(); ++i) {
    Eigen::Vector3d& p = model.positions[static_cast<std::size_t>(i)];
    p.z() += 0.02 * std::sin(9.0 * p.y()) + 0.01 * std::sin(7.0 * p.x());
  }
  SolverSettings settings;
  settings.substeps = 20;
  settings.drag = 1.0;
  settings.self_collision_thickness = self_collision_thickness;
  FabricProperties fabric = fabric_preset("cotton_shirting");
  fabric.friction = 0.3;
  ClothSolver solver(model, FabricsByPiece(fabric), settings);
  PlaneCollider floor(0.0);
  solver.add_collider(floor);
  FoldRun run;
  for (int s = 0; s < steps && run.stable; ++s) run.stable = solver.step().ok();
  model.positions = solver.state().positions;
  run.crossings = static_cast<int>(self_intersecting_pairs(cloth_surface(model)).size());
  run.lowest = run.highest = model.positions[0].y();
  for (const Eigen::Vector3d& p : model.positions) {
    run.lowest = std::min(run.lowest, p.y());
    run.highest = std::max(run.highest, p.y());
  }
  return run;
}

// The goal is 0 crossings; the point–triangle contact alone leaves
// a few where edges cross edges in the tightest folds (no edge–edge test
// yet, docs/algorithms.md), so this holds it to under 1% of the crossings
// the same drop makes without it.
TEST(SelfCollision, ADroppedSquareFoldsOntoTheFloorAlmostWithoutCrossingItself) {
  const FoldRun without = drop_a_square_onto_the_floor(0.0, 120);
  const FoldRun with = drop_a_square_onto_the_floor(0.004, 120);
  EXPECT_GT(without.crossings, 500);
  EXPECT_TRUE(with.stable);
  EXPECT_LT(with.crossings, without.crossings / 100);
  EXPECT_GT(with.lowest, -1e-9);
  EXPECT_GT(with.highest, 0.006);  // folded: at least three layers
  EXPECT_LT(with.highest, 0.1);    // and fallen
}

// The samples on the built-in avatar: the dress, sewn through itself at its
// side seams, and the A-line skirt, arranged with its sides overlapping,
// each come free of themselves while settling, and then stay so, at rest
// and with the verdict ok.
TEST(SelfCollision, SampleGarmentsComeFreeOfThemselvesAndStaySo) {
  for (const char* name : {"sleeveless_dress", "aline_skirt"}) {
    SCOPED_TRACE(name);
    DrapeSettings settings;
    settings.solver.self_collision_thickness = 0.001;
    const DrapeBody& body = test::default_avatar();
    const DrapeResult r = drape(make_sample_garment(name, body_measurements(body)), body, settings);
    EXPECT_GE(r.report.self_collision_from_step, 0);
    EXPECT_EQ(r.report.quality.self_intersections, 0);
    EXPECT_TRUE(r.report.at_rest);
    ASSERT_TRUE(r.report.verdict);
    EXPECT_TRUE(r.report.verdict->ok);
  }
}

}  // namespace
}  // namespace toile
