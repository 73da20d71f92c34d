#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "toile/error.hpp"
#include "toile/sim/cloth_model.hpp"
#include "toile/sim/cloth_state.hpp"
#include "toile/sim/grid_cloth.hpp"

namespace toile {
namespace {

int count(const ClothModel& m, SpringKind kind) {
  int n = 0;
  for (const Spring& s : m.springs) n += s.kind == kind;
  return n;
}

TEST(GridCloth, CountsFollowTheGrid) {
  GridClothSpec spec;
  spec.columns = 5;
  spec.rows = 4;
  const ClothModel m = make_grid_cloth(spec);
  EXPECT_EQ(m.particle_count(), 20);
  EXPECT_EQ(count(m, SpringKind::kStructural), 4 * 4 + 5 * 3);  // (c−1)r + c(r−1)
  EXPECT_EQ(count(m, SpringKind::kShear), 2 * 4 * 3);           // two per cell
  EXPECT_EQ(count(m, SpringKind::kBending), 3 * 4 + 5 * 2);     // (c−2)r + c(r−2)
  EXPECT_EQ(m.triangles.size(), 24u);
  EXPECT_NO_THROW(validate_cloth_model(m));
}

TEST(GridCloth, RestLengthsAndGrainFromUv) {
  GridClothSpec spec;
  spec.columns = 3;
  spec.rows = 3;
  spec.width = 0.4;   // 20 cm columns
  spec.height = 0.2;  // 10 cm rows
  const ClothModel m = make_grid_cloth(spec);
  for (const Spring& s : m.springs) {
    const Eigen::Vector2d d = m.uv_cm[s.b] - m.uv_cm[s.a];
    if (s.kind == SpringKind::kStructural && d.y() == 0.0) {  // along u: the weft
      EXPECT_DOUBLE_EQ(s.rest_length, 0.2);
      EXPECT_DOUBLE_EQ(s.warp_share, 0.0);
    } else if (s.kind == SpringKind::kStructural) {  // along v: the warp
      EXPECT_DOUBLE_EQ(s.rest_length, 0.1);
      EXPECT_DOUBLE_EQ(s.warp_share, 1.0);
    } else if (s.kind == SpringKind::kShear) {  // 20 × 10 cm cell: cos² = 1/5
      EXPECT_NEAR(s.rest_length, std::sqrt(0.05), 1e-15);
      EXPECT_NEAR(s.warp_share, 0.2, 1e-15);
    }
  }
  // The sheet starts where its uv put it, in the plane of u_axis and v_axis.
  EXPECT_TRUE(m.positions[8].isApprox(Eigen::Vector3d(0.4, 0.2, 0.0)));
}

// Two pieces side by side sharing no particle: each particle's mass comes
// from its own piece's fabric.
TEST(ClothState, MassIsEachPiecesDensity) {
  GridClothSpec spec;
  spec.columns = spec.rows = 5;
  ClothModel m = make_grid_cloth(spec);
  spec.origin = Eigen::Vector3d(2.0, 0.0, 0.0);
  spec.piece = 1;
  const int second = append_piece(m, make_grid_cloth(spec));
  FabricProperties light = fabric_preset("cotton_shirting"), heavy = fabric_preset("denim");
  light.areal_density = 100.0;
  heavy.areal_density = 300.0;
  const std::vector<double> masses = particle_masses(m, FabricsByPiece({light, heavy}));
  for (int i = 0; i < second; ++i) EXPECT_NEAR(masses[second + i], 3.0 * masses[i], 1e-15) << i;
  EXPECT_NEAR(std::accumulate(masses.begin(), masses.end(), 0.0), 0.1 + 0.3, 1e-12);
  // Fabrics for two pieces do not cover a cloth of three; one fabric covers any.
  EXPECT_THROW(FabricsByPiece({light, heavy}).validate(3), InputError);
  EXPECT_THROW(FabricsByPiece(std::vector<FabricProperties>{}), InputError);
  EXPECT_NO_THROW(FabricsByPiece(light).validate(3));
}

TEST(ClothState, MassIsDensityOverAreaShare) {
  GridClothSpec spec;  // 1 m square, 11 × 11 particles: 10 cm cells of 0.005 m² triangles
  spec.columns = 11;
  spec.rows = 11;
  const ClothModel m = make_grid_cloth(spec);
  FabricProperties f = fabric_preset("cotton_shirting");
  f.areal_density = 200.0;  // 0.2 kg/m²
  const std::vector<double> masses = particle_masses(m, f);
  EXPECT_NEAR(std::accumulate(masses.begin(), masses.end(), 0.0), 0.2, 1e-12);
  // An interior particle is a corner of six triangles: 6 · 0.005 / 3 = 0.01 m².
  EXPECT_NEAR(masses[5 * 11 + 5], 0.2 * 0.01, 1e-15);
  // Corner (0, 0) lies on both triangles of its cell, corner (10, 0) on one.
  EXPECT_NEAR(masses[0], 0.2 * 2 * 0.005 / 3, 1e-15);
  EXPECT_NEAR(masses[10], 0.2 * 0.005 / 3, 1e-15);
}

TEST(ClothState, FixedParticlesHaveNoInverseMass) {
  ClothModel m = make_grid_cloth({});
  m.fixed = {0, 20};
  FabricProperties fabric;
  fabric.areal_density = 100.0;
  const ClothState s = make_cloth_state(m, fabric);
  EXPECT_EQ(s.inverse_masses[0], 0.0);
  EXPECT_EQ(s.inverse_masses[20], 0.0);
  EXPECT_GT(s.inverse_masses[1], 0.0);
  EXPECT_EQ(s.positions, m.positions);
  EXPECT_EQ(s.velocities[3], Eigen::Vector3d::Zero());
}

TEST(GridCloth, AppendPieceShiftsIndices) {
  GridClothSpec spec;
  spec.columns = 2;
  spec.rows = 2;
  ClothModel model = make_grid_cloth(spec);
  ClothModel piece = make_grid_cloth(spec);
  piece.fixed = {1};
  piece.seams = {{0, 3}};
  EXPECT_EQ(append_piece(model, piece), 4);
  EXPECT_EQ(model.particle_count(), 8);
  EXPECT_EQ(model.fixed, std::vector<int>{5});
  EXPECT_EQ(model.seams[0].a, 4);
  EXPECT_EQ(model.seams[0].b, 7);
  EXPECT_EQ(model.triangles.back().v, (std::array<int, 3>{4, 7, 6}));
  EXPECT_NO_THROW(validate_cloth_model(model));
}

void expect_invalid(const ClothModel& m, const std::string& fragment) {
  try {
    validate_cloth_model(m);
    ADD_FAILURE() << "accepted a model with: " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(ClothModelValidation, NamesTheProblem) {
  GridClothSpec spec;
  spec.columns = 3;
  spec.rows = 3;
  const ClothModel good = make_grid_cloth(spec);
  ClothModel m = good;
  m.springs[2].b = 9;
  expect_invalid(m, "spring 2 names particle 9");
  m = good;
  m.springs[0].rest_length = 0.0;
  expect_invalid(m, "rest length");
  m = good;
  std::swap(m.triangles[1].v[1], m.triangles[1].v[2]);
  std::swap(m.triangles[1].uv_cm[1], m.triangles[1].uv_cm[2]);
  expect_invalid(m, "triangle 1 has rest area");
  m = good;
  m.positions.push_back(Eigen::Vector3d::Zero());
  m.uv_cm.emplace_back(0.0, 0.0);
  m.piece.push_back(0);
  expect_invalid(m, "particle 9 is in no triangle");
  m.fixed = {9};  // a fixed particle needs no mass
  EXPECT_NO_THROW(validate_cloth_model(m));
  m = good;
  m.positions[4].x() = std::nan("");
  expect_invalid(m, "particle 4 has a non-finite");
  m = good;
  m.seams = {{3, 3}};
  expect_invalid(m, "seam pair 0 sews a particle to itself");
}

}  // namespace
}  // namespace toile
