// The draping pipeline end to end: placement, constraint anchors, sewing on
// the body, settling, and what the report says.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "drape/default_avatar.hpp"
#include "test_util.hpp"
#include "toile/avatar/avatar.hpp"
#include "toile/collide/body_collider.hpp"
#include "toile/drape/drape.hpp"
#include "toile/drape/drape_output.hpp"
#include "toile/error.hpp"
#include "toile/pattern/sample_garments.hpp"
#include "toile/sim/garment_cloth.hpp"

namespace toile {
namespace {

using V = Eigen::Vector3d;

const BodyCollider& avatar_collider() {
  static const BodyCollider collider(test::default_avatar().mesh);
  return collider;
}

TEST(BodyAnchor, SitsOnTheNearestTriangleLiftedAlongItsNormal) {
  TriangleMesh m;
  m.positions = {V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(5, 0, 0), V(6, 0, 0), V(5, 1, 0)};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  const BodyAnchor a = anchor_near(m, V(0.25, 0.25, 0.4), 0.01);
  EXPECT_EQ(a.triangle, 0);
  EXPECT_NEAR((a.barycentric - V(0.5, 0.25, 0.25)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((anchor_position(m, a) - V(0.25, 0.25, 0.01)).norm(), 0.0, 1e-12);
  // Off the second triangle's corner: the corner itself.
  const BodyAnchor b = anchor_near(m, V(7, -1, 0), 0.0);
  EXPECT_EQ(b.triangle, 1);
  EXPECT_NEAR((anchor_position(m, b) - V(6, 0, 0)).norm(), 0.0, 1e-12);
}

// The avatar of size women-38 is made from 88/72/96 cm (avatar.cpp's size
// table): a sample drafted to it gets those girths back (bust: the chest
// under the arms where that is fuller), and lengths a standing woman has.
TEST(BodyMeasurements, ComeFromTheLandmarks) {
  const Measurements m = body_measurements(avatar_body("women-38"));
  EXPECT_GE(m.bust, 87.0);
  EXPECT_LE(m.bust, 92.0);
  EXPECT_NEAR(m.waist, 72.0, 2.0);
  EXPECT_NEAR(m.hip, 96.0, 2.0);
  EXPECT_NEAR(m.height, 168.0, 3.0);
  EXPECT_GT(m.shoulder_width, 36.0);  // over the back: longer than straight across
  EXPECT_LT(m.shoulder_width, 48.0);
  EXPECT_GE(m.shoulder_slope, 1.0);
  EXPECT_LE(m.shoulder_slope, 8.0);
  EXPECT_GT(m.waist_length, 30.0);
  EXPECT_LT(m.waist_length, 45.0);
  EXPECT_GE(m.armhole_depth, Measurements{}.armhole_depth);
  EXPECT_GT(m.upper_arm, 22.0);
  EXPECT_LT(m.upper_arm, 36.0);
  // A bigger size drafts bigger.
  const Measurements big = body_measurements(avatar_body("women-46"));
  EXPECT_GT(big.bust, m.bust + 10);
  EXPECT_GT(big.hip, m.hip + 10);
}

// Every sample starts outside the avatar: front pieces in front of it and
// back pieces behind (on average: a wide hem wraps round the sides), sleeves
// beside the arms.
TEST(BodyPlacement, SamplesStartOutsideTheAvatar) {
  const BodyCollider& collider = avatar_collider();
  for (const std::string& name : sample_garment_names()) {
    const Garment g = make_sample_garment(name);
    const BodyPlacement placement = place_on_body(g, test::default_avatar(), avatar_collider());
    EXPECT_FALSE(placement.uses_pattern_placement);
    const ClothModel cloth = garment_cloth(g, 2.0, placement.place);
    std::vector<V> sum(g.pieces.size(), V::Zero());
    std::vector<int> count(g.pieces.size(), 0);
    for (int i = 0; i < cloth.particle_count(); ++i) {
      const V& p = cloth.positions[static_cast<std::size_t>(i)];
      EXPECT_GT(collider.signed_distance(p, 0.01), 0.0) << name << " particle " << i;
      const auto k = static_cast<std::size_t>(cloth.piece[static_cast<std::size_t>(i)]);
      sum[k] += p;
      ++count[k];
    }
    for (std::size_t k = 0; k < g.pieces.size(); ++k) {
      const Piece& piece = g.pieces[k];
      const V mean = sum[k] / count[k];
      const std::string& landmark = piece.arrangement->landmark;
      if (landmark.starts_with("shoulder_")) {
        const double side = landmark.ends_with("left") ? 1.0 : -1.0;
        EXPECT_GT(side * mean.x(), 0.15) << name << " " << piece.name;
      } else {
        const double z_centre = test::default_avatar().landmarks.at(landmark).z();
        EXPECT_EQ(mean.z() > z_centre, piece.side == PieceSide::kFront)
            << name << " " << piece.name;
      }
    }
  }
}

TEST(BodyPlacement, ConstraintPointsStartAtTheirLandmarksHeight) {
  const Garment g = make_sample_garment("straight_skirt");
  const BodyPlacement placement = place_on_body(g, test::default_avatar(), avatar_collider());
  for (const ConstraintPoint& c : g.constraints) {
    const Piece& piece = *g.find_piece(c.piece);
    const V p = placement.place(piece, c.point_cm);
    EXPECT_NEAR(p.y(), test::default_avatar().landmarks.at(c.landmark).y(), 0.03) << c.landmark;
  }
}

TEST(BodyPlacement, RefusesPiecesItCannotPlace) {
  // No arrangement, and a name that says no arm.
  Garment tee = make_sample_garment("tshirt");
  tee.pieces[2].arrangement.reset();
  tee.pieces[2].name = "sleeve";
  try {
    place_on_body(tee, test::default_avatar(), avatar_collider());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("neither left nor right"), std::string::npos);
  }
  Garment g = make_sample_garment("straight_skirt");
  g.pieces[0].arrangement->landmark = "tail";
  try {
    place_on_body(g, test::default_avatar(), avatar_collider());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tail"), std::string::npos);
  }
}

TEST(BodyPlacement, KeepsThePatternsOwnPlacementOnlyWhenItLandsOnTheBody) {
  Garment g = make_sample_garment("straight_skirt");
  // Both pieces hung flat, 40 cm apart, at the hips' height in front of
  // and behind the body, as a GarmentCode pattern would place them.
  const double hips_cm = 100 * test::default_avatar().landmarks.at("hips").y();
  g.pieces[0].translation_cm = Vec3(-25, hips_cm - 40, 20);
  g.pieces[1].translation_cm = Vec3(25, hips_cm - 40, -20);
  g.pieces[1].rotation_deg = Vec3(0, 180, 0);
  const BodyPlacement kept = place_on_body(g, test::default_avatar(), avatar_collider());
  EXPECT_TRUE(kept.uses_pattern_placement);
  const V back_corner = kept.place(g.pieces[1], Vec2(10, 0));
  EXPECT_NEAR((back_corner - V(0.15, 0.01 * (hips_cm - 40), -0.2)).norm(), 0.0, 1e-12);
  PlacementSettings settings;
  settings.mode = PlacementMode::kAuto;
  EXPECT_FALSE(
      place_on_body(g, test::default_avatar(), avatar_collider(), settings).uses_pattern_placement);
  g.pieces[0].translation_cm = Vec3(500, 0, 0);  // 5 m away: another frame
  g.pieces[1].translation_cm = Vec3(500, 0, 0);
  const BodyPlacement moved = place_on_body(g, test::default_avatar(), avatar_collider());
  EXPECT_FALSE(moved.uses_pattern_placement);
  EXPECT_FALSE(moved.notes.empty());
}

// A seam whose sides differ more than any gather: the front's side (60 cm)
// against a 3 cm patch. (A hem against a side, 50 against 60 cm, is a gather
// a garment could have: it drapes, and its verdict says how badly.)
TEST(Drape, RefusesSeamsThatDoNotMatch) {
  Garment g = make_sample_garment("straight_skirt");
  Piece patch = g.pieces[1];
  patch.name = "patch";
  patch.outline = {{0, 0}, {3, 0}, {3, 3}, {0, 3}};
  patch.edges = {{"e0", {0, 1}}};
  g.pieces.push_back(patch);
  g.seams[0].b = {"patch", {0, 1}};
  try {
    drape(g, test::default_avatar(), {});
    ADD_FAILURE() << "draped";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(g.seams[0].name), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("more than any garment gathers (4:1)"), std::string::npos)
        << e.what();
  }
}

// A quick whole run (coarse grid) that the sanitizer builds also run.
TEST(Drape, StraightSkirtSewsAndRestsOnTheAvatar) {
  TOILE_SKIP_UNDER_SANITIZERS("a whole drape");
  DrapeSettings settings;
  settings.grid_cm = 3.0;
  const DrapeResult r =
      drape(make_sample_garment("straight_skirt"), test::default_avatar(), settings);
  EXPECT_TRUE(r.report.sewn);
  EXPECT_LT(r.report.seam_gap_max_mm, 1.0);
  EXPECT_EQ(r.report.penetrating_particles, 0);
  EXPECT_LT(r.report.strain_p99, 0.10);
  EXPECT_GT(r.report.collision_tests, 0);
  EXPECT_EQ(r.report.particles, r.cloth.particle_count());
  EXPECT_TRUE(r.cloth.seams.empty());
  // It hangs from the waist: its top near the waist, its hem well below.
  double top = -1e9, bottom = 1e9;
  for (const V& p : r.cloth.positions) {
    top = std::max(top, p.y());
    bottom = std::min(bottom, p.y());
  }
  EXPECT_NEAR(top, test::default_avatar().landmarks.at("waist").y(), 0.05);
  EXPECT_LT(bottom, test::default_avatar().landmarks.at("hips").y() - 0.3);
}

// A body file in centimetres with z up: simulated y up in metres, written
// back in the file's own axes (metres), and every output vertex of the body
// is an input vertex scaled to metres.
// A live view gets the cloth after every step (the pieces while sewing,
// the merged cloth while settling), and Stop ends the run at once.
TEST(Drape, ShowsTheClothAsItGoesAndStopsWhenAsked) {
  const Garment skirt =
      make_sample_garment("straight_skirt", body_measurements(test::default_avatar()));
  DrapeSettings settings;
  settings.grid_cm = 4.0;
  int calls = 0, settling_calls = 0;
  std::size_t sewing_particles = 0, settling_particles = 0;
  settings.on_progress = [&](const DrapeProgress& p) {
    ++calls;
    ASSERT_NE(p.positions, nullptr);
    ASSERT_NE(p.triangles, nullptr);
    for (const Triangle& t : *p.triangles)
      for (const int v : t.v) ASSERT_LT(static_cast<std::size_t>(v), p.positions->size());
    if (p.phase == "settling") {
      ++settling_calls;
      settling_particles = p.positions->size();
    } else {
      sewing_particles = p.positions->size();
    }
  };
  settings.cancelled = [&] { return settling_calls >= 3; };
  const DrapeResult r = drape(skirt, test::default_avatar(), settings);
  EXPECT_TRUE(r.report.cancelled);
  EXPECT_FALSE(r.report.at_rest);
  EXPECT_EQ(r.report.settle_steps, 3);
  EXPECT_EQ(calls, r.report.sewing_steps + 3);
  EXPECT_LT(settling_particles, sewing_particles);  // merged: seam pairs welded
  EXPECT_EQ(static_cast<std::size_t>(r.cloth.particle_count()), settling_particles);
}

TEST(DrapeOutput, ObjIsInTheBodyFilesOwnAxes) {
  const test::TempDir dir;
  NamedMesh z_up{"body", test::default_avatar().mesh, {0.5, 0.5, 0.5, 1.0}, false};
  for (V& p : z_up.mesh.positions) p = 100.0 * V(p.x(), -p.z(), p.y());  // y up → z up, cm
  z_up.mesh.normals.clear();
  write_obj(dir.path() / "z_up.obj", std::span<const NamedMesh>(&z_up, 1));
  const DrapeBody body = load_body(dir.path() / "z_up.obj");
  EXPECT_NEAR(mesh_bounds(body.mesh).sizes().y(),
              mesh_bounds(test::default_avatar().mesh).sizes().y(), 1e-6);

  ClothModel cloth;  // one triangle is enough to write a garment
  cloth.positions = {V(0, 1, 0.3), V(0.1, 1, 0.3), V(0, 1.1, 0.3)};
  cloth.triangles = {
      {{0, 1, 2}, {Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0), Eigen::Vector2d(0, 10)}}};
  write_drape_obj(dir.path() / "out.obj", body, {&cloth});
  std::ifstream in(dir.path() / "out.obj");
  std::string line, object;
  std::vector<V> written, expected;
  while (std::getline(in, line)) {
    if (line.starts_with("o ")) object = line.substr(2);
    if (object != "body" || !line.starts_with("v ")) continue;
    std::istringstream fields(line.substr(2));
    V p;
    fields >> p.x() >> p.y() >> p.z();
    written.push_back(p);
  }
  for (const V& p : z_up.mesh.positions) expected.push_back(0.01 * p);
  ASSERT_EQ(written.size(), expected.size());
  // The import renumbers vertices (in order of first use): every written
  // vertex must be an expected one, found through a grid of 1 mm cells.
  std::map<std::array<long, 3>, std::vector<V>> cells;
  const auto cell = [](const V& p) {
    return std::array<long, 3>{std::lround(std::floor(p.x() * 1e3)),
                               std::lround(std::floor(p.y() * 1e3)),
                               std::lround(std::floor(p.z() * 1e3))};
  };
  for (const V& p : expected) cells[cell(p)].push_back(p);
  double worst = 0.0;
  for (const V& p : written) {
    double nearest = 1e9;
    const auto c = cell(p);
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (const V& q : it->second) nearest = std::min(nearest, (p - q).norm());
        }
      }
    }
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace toile
