#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "toile/error.hpp"
#include "toile/sim/garment_cloth.hpp"
#include "toile/sim/grid_cloth.hpp"
#include "toile/sim/sewing.hpp"

namespace toile {
namespace {

using Edge = std::pair<int, int>;

// Two 20 × 20 cm rectangles of 9 × 9 particles side by side in the xy plane,
// 10 cm apart; the right edge of the first is sewn to the left edge of the second.
ClothModel two_rectangles(int n = 9, double gap = 0.1) {
  GridClothSpec spec;
  spec.columns = spec.rows = n;
  spec.width = spec.height = 0.2;
  ClothModel model = make_grid_cloth(spec);
  spec.origin = Eigen::Vector3d(0.2 + gap, 0.0, 0.0);
  spec.piece = 1;
  const int second = append_piece(model, make_grid_cloth(spec));
  for (int row = 0; row < n; ++row) model.seams.push_back({row * n + n - 1, second + row * n});
  return model;
}

std::map<Edge, int> triangle_edges(const ClothModel& m) {
  std::map<Edge, int> edges;  // edge → how many triangles have it
  for (const Triangle& t : m.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[std::minmax(t.v[k], t.v[(k + 1) % 3])];
  }
  return edges;
}

int components(const ClothModel& m) {
  std::vector<int> parent(m.particle_count());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int i) {
    while (parent[i] != i) i = parent[i];
    return i;
  };
  for (const Triangle& t : m.triangles) {
    parent[root(t.v[1])] = root(t.v[0]);
    parent[root(t.v[2])] = root(t.v[0]);
  }
  std::set<int> roots;
  for (int i = 0; i < m.particle_count(); ++i) roots.insert(root(i));
  return static_cast<int>(roots.size());
}

// The explicit integrator (the paper's) at a stable substep, and XPBD.
SolverSettings sewing_solver(Integrator integrator, const ClothModel& model,
                             const FabricProperties& fabric) {
  SolverSettings settings;
  settings.integrator = integrator;
  if (integrator == Integrator::kExplicit) {
    const double limit =
        ClothSolver(with_seam_springs(model), fabric, settings).explicit_time_step_limit();
    settings.substeps = static_cast<int>(std::ceil(settings.time_step / (0.5 * limit)));
  }
  return settings;
}

class Sewing : public testing::TestWithParam<Integrator> {};

TEST_P(Sewing, ClosesTheSeamAndMergesIntoOneDisc) {
  ClothModel model = two_rectangles();
  const FabricProperties& fabric = fabric_preset("cotton_shirting");
  const SewingReport report =
      sew(model, fabric, sewing_solver(GetParam(), model, fabric), SewingSettings{});
  ASSERT_TRUE(report.stop.ok());
  ASSERT_TRUE(report.sewn) << "gap still " << report.max_gap.back() << " m after " << report.steps
                           << " steps";
  EXPECT_NEAR(report.max_gap.front(), 0.1, 1e-12);
  EXPECT_LT(report.max_gap.back(), 1e-3);
  EXPECT_EQ(report.max_gap.size(), static_cast<std::size_t>(report.steps) + 1);
  EXPECT_LT(max_seam_gap(model.positions, model), 1e-3);
  // The pieces moved to the seam rather than tearing toward it.
  double strain = 0.0;
  for (const Spring& s : model.springs) {
    strain = std::max(strain,
                      (model.positions[s.b] - model.positions[s.a]).norm() / s.rest_length - 1.0);
  }
  EXPECT_LT(strain, 0.2);

  const MergedCloth merged = merge_sewn_pieces(model);
  const ClothModel& m = merged.model;
  EXPECT_EQ(m.particle_count(), 2 * 81 - 9);
  EXPECT_EQ(m.triangles.size(), 2u * 2 * 64);
  EXPECT_TRUE(m.seams.empty());
  EXPECT_NO_THROW(validate_cloth_model(m));

  // A single connected manifold disc: every edge in one or two triangles,
  // one component, V − E + F = 1, and the boundary edges close one loop.
  const std::map<Edge, int> edges = triangle_edges(m);
  std::map<int, int> boundary_degree;
  for (const auto& [edge, triangles] : edges) {
    EXPECT_TRUE(triangles == 1 || triangles == 2);
    if (triangles == 1) {
      ++boundary_degree[edge.first];
      ++boundary_degree[edge.second];
    }
  }
  EXPECT_EQ(
      m.particle_count() - static_cast<int>(edges.size()) + static_cast<int>(m.triangles.size()),
      1);
  EXPECT_EQ(components(m), 1);
  for (const auto& [particle, degree] : boundary_degree) EXPECT_EQ(degree, 2);
  EXPECT_EQ(boundary_degree.size(), 2u * 8 + 2u * 16);  // perimeter of a 16 × 8 cell sheet
  std::set<std::array<int, 3>> unique;
  for (const Triangle& t : m.triangles) {
    std::array<int, 3> v = t.v;
    std::sort(v.begin(), v.end());
    EXPECT_TRUE(unique.insert(v).second);
  }
  // No seam springs, no repeated springs.
  std::set<Edge> springs;
  for (const Spring& s : m.springs) {
    EXPECT_NE(s.kind, SpringKind::kSeam);
    EXPECT_TRUE(springs.insert(std::minmax(s.a, s.b)).second);
  }
  // Each seam pair became one particle.
  for (const SeamPair& s : model.seams) EXPECT_EQ(merged.new_index[s.a], merged.new_index[s.b]);
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, Sewing,
                         testing::Values(Integrator::kExplicit, Integrator::kXpbd));

TEST(SewingSchedule, AlternatesPhasesUntilACap) {
  // A tolerance no seam reaches, so the caps end the run: phases of 3
  // (unload), 2 (load), 3 (unload) steps, then the phase cap.
  const FabricProperties& fabric = fabric_preset("cotton_shirting");
  SewingSettings sewing;
  sewing.unload_steps = 3;
  sewing.load_steps = 2;
  sewing.max_phases = 3;
  sewing.max_steps = 100;
  sewing.gap_tolerance = 1e-15;
  ClothModel model = two_rectangles();
  SewingReport report = sew(model, fabric, SolverSettings{}, sewing);
  EXPECT_FALSE(report.sewn);
  EXPECT_EQ(report.phases, 3);
  EXPECT_EQ(report.steps, 8);
  EXPECT_EQ(report.max_gap.size(), 9u);
  // The step cap cuts the second phase short.
  sewing.max_steps = 4;
  model = two_rectangles();
  report = sew(model, fabric, SolverSettings{}, sewing);
  EXPECT_EQ(report.phases, 2);
  EXPECT_EQ(report.steps, 4);
  sewing.load_steps = 0;
  EXPECT_THROW(sew(model, fabric, SolverSettings{}, sewing), InputError);
}

TEST(Merge, TwoSquaresByHand) {
  // Two one-cell squares (2 × 2 particles) sewn along an edge: 4 + 4 − 2 = 6
  // particles, 4 triangles, and 6 + 6 springs less the seam edge's duplicate
  // structural spring = 11, and two bending springs across the seam, from
  // each seam particle's step into the first square to its step into the
  // second: 0 to 5 and 2 to 7, 20 + 20 cm long, the seam flat at rest.
  ClothModel model = two_rectangles(2, 0.0);
  ASSERT_EQ(model.springs.size(), 12u);
  model.positions[4].x() += 0.01;  // the second square's seam corner 1 cm off
  const MergedCloth merged = merge_sewn_pieces(model);
  const ClothModel& m = merged.model;
  EXPECT_EQ(m.particle_count(), 6);
  EXPECT_EQ(m.triangles.size(), 4u);
  EXPECT_EQ(m.springs.size(), 13u);
  std::set<Edge> across;
  for (const Spring& s : m.springs) {
    if (s.kind != SpringKind::kBending || m.piece[s.a] == m.piece[s.b]) continue;
    across.insert(std::minmax(s.a, s.b));
    EXPECT_NEAR(s.rest_length, 0.4, 1e-12);
  }
  EXPECT_EQ(across, (std::set<Edge>{{0, 4}, {2, 5}}));
  EXPECT_EQ(merged.new_index, (std::vector<int>{0, 1, 2, 3, 1, 4, 3, 5}));
  // The weld of 1 (x = 0.2) and 4 (x = 0.21) sits at their midpoint.
  EXPECT_NEAR(m.positions[1].x(), 0.205, 1e-15);
  // The second square's triangles keep their own uv at the welded corner.
  EXPECT_EQ(m.uv_cm[1], Eigen::Vector2d(20.0, 0.0));
  EXPECT_EQ(m.triangles[2].v[0], 1);
  EXPECT_EQ(m.triangles[2].uv_cm[0], Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(m.piece[1], 0);
  EXPECT_EQ(m.piece[4], 1);
}

TEST(Merge, ChainedPairsWeldIntoOneParticle) {
  // A corner where three pieces meet: 3 sewn to 6 and 6 sewn to 8.
  ClothModel model = two_rectangles(2, 0.0);
  GridClothSpec spec;
  spec.columns = spec.rows = 2;
  spec.origin = Eigen::Vector3d(0.0, 0.3, 0.0);
  append_piece(model, make_grid_cloth(spec));
  model.seams = {{3, 6}, {6, 8}};
  const MergedCloth merged = merge_sewn_pieces(model);
  EXPECT_EQ(merged.model.particle_count(), 12 - 2);
  EXPECT_EQ(merged.new_index[6], merged.new_index[3]);
  EXPECT_EQ(merged.new_index[8], merged.new_index[3]);
  const Eigen::Vector3d mean = (model.positions[3] + model.positions[6] + model.positions[8]) / 3;
  EXPECT_TRUE(merged.model.positions[merged.new_index[3]].isApprox(mean));
}

// A seam pair within the capture distance is closed by the end of the step,
// however weak its spring; one outside it is left to its spring.
TEST(SeamCapture, HoldsNearPairsClosed) {
  for (const double capture : {0.01, 0.001}) {
    ClothModel model = two_rectangles(9, 0.005);  // 5 mm apart, as if nearly sewn
    SolverSettings settings;
    settings.seam_capture = capture;
    settings.gravity = Eigen::Vector3d::Zero();
    settings.seam_stiffness = 1e-4;  // N/m: all but no pull
    ClothSolver solver(with_seam_springs(model), fabric_preset("cotton_shirting"), settings);
    solver.step(kUnloadPhase);
    const double gap = max_seam_gap(solver.state().positions, model);
    if (capture > 0.005) {
      EXPECT_LT(gap, 1e-12);
    } else {
      EXPECT_GT(gap, 0.004);
    }
  }
}

// Four pieces meeting at one corner (an underarm: front, back and a
// sleeve's two underarm edges), their corners 8 mm from where they meet and
// paired round in a cycle. Closed pair by pair, each pair's closing opened
// the next; captured as one knot, all four meet in one substep, at their
// centre of mass.
TEST(SeamCapture, ClosesACornerOfFourPiecesAtOnce) {
  GridClothSpec spec;
  spec.columns = spec.rows = 3;
  spec.width = spec.height = 0.04;
  const double gap = 0.008;
  ClothModel model;
  std::vector<int> corner;
  int piece = 0;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      // Each piece's corner nearest the origin, (gap, gap) from it diagonally.
      spec.origin = Eigen::Vector3d(sx < 0 ? -gap - 0.04 : gap, sy < 0 ? -gap - 0.04 : gap, 0.0);
      spec.piece = piece++;
      const int first = append_piece(model, make_grid_cloth(spec));
      corner.push_back(first + (sy < 0 ? 2 * 3 : 0) + (sx < 0 ? 2 : 0));
    }
  }
  for (const int c : corner) EXPECT_NEAR(model.positions[c].norm(), std::sqrt(2.0) * gap, 1e-12);
  model.seams = {{corner[0], corner[1]},
                 {corner[1], corner[3]},
                 {corner[3], corner[2]},
                 {corner[2], corner[0]}};
  SolverSettings settings;
  settings.substeps = 1;
  settings.seam_capture = 0.03;
  settings.gravity = Eigen::Vector3d::Zero();
  settings.seam_stiffness = 1e-4;  // N/m: all but no pull
  ClothSolver solver(with_seam_springs(model), fabric_preset("cotton_shirting"), settings);
  solver.step(kUnloadPhase);
  EXPECT_LT(max_seam_gap(solver.state().positions, model), 1e-12);
  EXPECT_LT(solver.state().positions[corner[0]].norm(), 1e-9);  // the four corners' centre
}

// ---- seams whose sides differ: gathers ----------------------------------

Piece rectangle(const std::string& name, double width, double height) {
  Piece p;
  p.name = name;
  p.outline = {{0, 0}, {width, 0}, {width, height}, {0, height}};
  p.edges = {{"hem", {0, 1}}, {"right", {1, 2}}, {"top", {2, 3}}, {"left", {3, 0}}};
  return p;
}

// A 20 cm wide piece `a` of the given height whose right side is gathered
// onto the left side of a 20 × 30 cm piece `b`.
Garment gathered_pair(double a_height) {
  Garment g;
  g.name = "gather";
  g.pieces = {rectangle("a", 20, a_height), rectangle("b", 20, 30)};
  g.seams = {{"s", {"a", {1, 2}}, {"b", {3, 0}}, false}};
  return g;
}

class Gather : public ::testing::TestWithParam<double> {};

// Each particle of either side pairs or slides, at its own share of the
// seam's length: the surplus is spread evenly, not packed into one spot.
TEST_P(Gather, TheLongerSideSlidesAtItsShareOfTheSeam) {
  const double height = GetParam();
  const Garment g = gathered_pair(height);
  const ClothModel model = garment_cloth(g, 2.0, cylinder_placement);
  std::set<int> sewn;  // particles of a's side with a pair or a slider
  for (const SeamPair& s : model.seams) {
    sewn.insert(model.piece[s.a] == 0 ? s.a : s.b);
    const Eigen::Vector2d& ua = model.uv_cm[model.piece[s.a] == 0 ? s.a : s.b];
    const Eigen::Vector2d& ub = model.uv_cm[model.piece[s.a] == 0 ? s.b : s.a];
    // a's side runs up at x = 20, b's down at x = 0 (a's start meets b's end).
    EXPECT_NEAR(ua.y() / height, ub.y() / 30.0, 0.3 * 2.0 / 30.0) << ua.transpose();
  }
  for (const SeamSlider& s : model.sliders) {
    const bool of_a = model.piece[s.particle] == 0;
    const double own_share = model.uv_cm[s.particle].y() / (of_a ? height : 30.0);
    const double other_share =
        ((1.0 - s.t) * model.uv_cm[s.a].y() + s.t * model.uv_cm[s.b].y()) / (of_a ? 30.0 : height);
    // Within the pairs' own tolerance: a slide keeps its share of the way
    // between the pairs around it, which may lie up to that far apart.
    EXPECT_NEAR(own_share, other_share, 0.3 * 2.0 / 30.0);
    if (of_a) sewn.insert(s.particle);
    if (!s.pulls) continue;
    // Pulled while sewing: its target lies on the other side's line between
    // two of its particles, next to each other there.
    EXPECT_NE(model.piece[s.a], model.piece[s.particle]);
    EXPECT_EQ(model.piece[s.a], model.piece[s.b]);
  }
  // Every particle of a's side (x = 20) is sewn.
  int side = 0;
  for (int i = 0; i < model.particle_count(); ++i) {
    if (model.piece[i] == 0 && std::abs(model.uv_cm[i].x() - 20.0) < 1e-9) {
      ++side;
      EXPECT_TRUE(sewn.count(i)) << model.uv_cm[i].transpose();
    }
  }
  EXPECT_EQ(side, static_cast<int>(std::lround(height / 2.0)) + 1);
}

// Merged, every particle of both sides is a corner of both pieces'
// triangles: the seam is closed in the mesh. Its boundary is the rest of
// the two outlines (hems, tops, outer sides) at one edge per 2 cm.
TEST_P(Gather, MergingZipsTheSeamShut) {
  const double height = GetParam();
  const Garment g = gathered_pair(height);
  const MergedCloth merged = merge_sewn_pieces(garment_cloth(g, 2.0, cylinder_placement));
  const ClothModel& m = merged.model;
  EXPECT_NO_THROW(validate_cloth_model(m));
  EXPECT_TRUE(m.sliders.empty());
  int boundary = 0, over = 0;
  for (const auto& [edge, n] : triangle_edges(m)) {
    boundary += n == 1;
    over += n > 2;
  }
  EXPECT_EQ(over, 0);
  EXPECT_EQ(boundary, static_cast<int>(std::lround((20 + 20 + height + 20 + 20 + 30) / 2.0)));
  EXPECT_EQ(components(m), 1);
  // The zipped particles' triangles keep the pieces' rest areas.
  double area = 0.0;
  for (const Triangle& t : m.triangles) area += rest_area(t);
  EXPECT_NEAR(area, 1e-4 * (20 * height + 20 * 30), 1e-9);
  // One structural spring per pair: two with different rest lengths (each
  // side's) would fight and keep the seam from coming to rest. The seam
  // line is as long as its shorter side (b's 30 cm), the longer eased in.
  std::set<Edge> linked;
  double seam_line = 0.0;
  const auto on_seam = [&](int p) {
    return std::abs(m.uv_cm[p].x() - (m.piece[p] == 0 ? 20.0 : 0.0)) < 1e-9;
  };
  for (const Spring& s : m.springs) {
    if (s.kind != SpringKind::kStructural) continue;
    EXPECT_TRUE(linked.insert(std::minmax(s.a, s.b)).second) << s.a << "-" << s.b;
    if (on_seam(s.a) && on_seam(s.b)) seam_line += s.rest_length;
  }
  EXPECT_NEAR(seam_line, 0.30, 0.005);
}

INSTANTIATE_TEST_SUITE_P(Ratios, Gather, ::testing::Values(30.0, 31.0, 40.0, 60.0, 120.0),
                         [](const auto& ratio) {
                           return "a_" + std::to_string(static_cast<int>(ratio.param)) +
                                  "_cm_on_30";
                         });

}  // namespace
}  // namespace toile
