// Issue 4's must-hold: every sample garment, drafted to the body as
// `toile drape` drafts it, drapes on the built-in avatar and on every real
// body with no particle inside the body, every seam closed below 1 mm, at
// rest, where a garment belongs (not a heap on the head), and with the
// 99th-percentile strain below 10% (they measure 0.01–0.08: docs/benchmarks.md,
// "Draping"), with the verdict ok (issue 15). Slow (a dozen whole drapes):
// labelled `slow`, run by the dev build only. Also whole drapes of garments
// made for a failure mode: a skirt that falls to the floor, darted skirts.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "toile/avatar/avatar.hpp"
#include "toile/drape/drape.hpp"
#include "toile/mesh/triangle_mesh.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace toile {
namespace {

const std::filesystem::path kBodies = std::filesystem::path(TOILE_SHARED_DATA) / "bodies";

const DrapeBody& body(const std::string& name) {
  static std::map<std::string, std::unique_ptr<DrapeBody>> bodies;
  auto& b = bodies[name];
  if (!b) {
    b = std::make_unique<DrapeBody>(name == "avatar" ? avatar_body(kDefaultAvatarSize)
                                                     : load_body(kBodies / name));
  }
  return *b;
}

class DrapeMatrix : public testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(DrapeMatrix, ClosedOutsideAndUnstrained) {
  const auto& [body_name, garment_name] = GetParam();
  if (body_name != "avatar" && !std::filesystem::exists(kBodies / body_name)) {
    GTEST_SKIP() << (kBodies / body_name)
                 << " is absent (../shared/data is not beside the project)";
  }
  const DrapeBody& b = body(body_name);
  const DrapeResult r = drape(make_sample_garment(garment_name, body_measurements(b)), b, {});
  EXPECT_TRUE(r.report.sewn);
  EXPECT_LT(r.report.seam_gap_max_mm, 1.0);
  EXPECT_EQ(r.report.penetrating_particles, 0)
      << "deepest " << r.report.penetration_max_mm << " mm";
  EXPECT_LT(r.report.strain_p99, 0.10);
  EXPECT_TRUE(r.report.at_rest) << "max speed " << r.report.max_speed << " m/s";
  // And the verdict the report gives says so: whole, sewn after the merge
  // too, every limb's pieces round their limb.
  ASSERT_TRUE(r.report.verdict.has_value());
  EXPECT_TRUE(r.report.verdict->ok)
      << (r.report.verdict->reasons.empty() ? "" : r.report.verdict->reasons.front());
  EXPECT_EQ(r.report.quality.holes(), 0);
  EXPECT_LT(r.report.quality.seam_gap_after_merge_mm, 1.0);
  const bool skirt = garment_name.find("skirt") != std::string::npos;
  // Worn: a skirt spans the hips, a bodice hangs from the shoulders past the
  // waist; nothing rises more than 2 cm above the neck's narrowest section
  // (a crew neckline's back sits at the neck's base, just below it; a heap
  // on the head would be 20 cm above).
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const Eigen::Vector3d& p : r.cloth.positions) {
    low = std::min(low, p.y());
    high = std::max(high, p.y());
  }
  const Landmarks& l = b.landmarks;
  EXPECT_LT(low, l.at("hips").y());
  EXPECT_LT(high, l.at("neck").y() + 0.02);
  EXPECT_GT(high, skirt ? l.at("waist").y() : l.at("bust").y());
}

INSTANTIATE_TEST_SUITE_P(SamplesOnBodies, DrapeMatrix,
                         testing::Combine(testing::Values("avatar", "makehuman_body.obj",
                                                          "garmentcode_mean_female.obj"),
                                          testing::ValuesIn(sample_garment_names())),
                         [](const testing::TestParamInfo<DrapeMatrix::ParamType>& param) {
                           std::string name =
                               std::get<0>(param.param) + "_" + std::get<1>(param.param);
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

// The paper's explicit integrator drapes too: drape() gives it the substeps
// its stability limit needs.
TEST(DrapeExplicit, GetsTheSubstepsItNeeds) {
  DrapeSettings settings;
  settings.grid_cm = 4.0;
  settings.solver.integrator = Integrator::kExplicit;
  const DrapeResult r = drape(make_sample_garment("straight_skirt"), body("avatar"), settings);
  EXPECT_TRUE(r.report.sewn);
  EXPECT_TRUE(r.report.at_rest);
  EXPECT_EQ(r.report.penetrating_particles, 0);
  EXPECT_LT(r.report.strain_p99, 0.10);
}

// Whole drapes of garments made for a failure mode (issue 15), slow like the
// matrix: kept out of the sanitizer pass.
// A skirt half as wide again as the hips, held by nothing, falls past them
// and lies on the floor the body stands on, not through it.
TEST(Drape, ClothThatFallsLiesOnTheFloor) {
  Garment skirt = make_sample_garment("straight_skirt");
  for (Piece& piece : skirt.pieces)
    for (Vec2& v : piece.outline) v.x() *= 1.5;
  skirt.constraints.clear();
  DrapeSettings settings;
  settings.grid_cm = 4.0;
  const DrapeResult r = drape(skirt, body("avatar"), settings);
  const double floor = mesh_bounds(body("avatar").mesh).min().y();
  double bottom = 1e9;
  for (const Eigen::Vector3d& p : r.cloth.positions) bottom = std::min(bottom, p.y());
  EXPECT_GE(bottom, floor - 1e-6);
  EXPECT_LT(bottom, floor + 0.02);  // it reached the floor
  EXPECT_EQ(r.report.quality.particles_below_floor, 0);
}

// The sample skirt with two waist darts per piece, `width` cm across and
// 10 cm deep, its waist widened by what they take in: narrow darts the grid
// bridges (1.5 cm at 2 cm) and wide ones it cuts (4 cm) both drape whole,
// every dart closed, with the verdict ok.
Garment darted_skirt(double width) {
  Garment g = make_sample_garment("straight_skirt");
  for (Piece& piece : g.pieces) {
    std::vector<Vec2>& o = piece.outline;  // hem, sides to (43.5, 58) and (6.5, 58)
    o[3].x() += width;
    o[4].x() -= width;
    const std::vector<Vec2> darts{{35 + 0.5 * width, 58}, {35, 48}, {35 - 0.5 * width, 58},
                                  {15 + 0.5 * width, 58}, {15, 48}, {15 - 0.5 * width, 58}};
    o.insert(o.begin() + 4, darts.begin(), darts.end());
    for (NamedEdge& e : piece.edges) {  // vertices from the old 4 on moved by 6
      if (e.span.from >= 4) e.span.from += 6;
      if (e.span.to >= 4) e.span.to += 6;
    }
  }
  for (Seam& seam : g.seams) {
    for (SeamSide* side : {&seam.a, &seam.b}) {
      if (side->span.from >= 4) side->span.from += 6;
      if (side->span.to >= 4) side->span.to += 6;
    }
  }
  for (ConstraintPoint& c : g.constraints) {  // the waist's ends, held at its sides, moved out
    if (c.point_cm.x() > 40) c.point_cm.x() += width;
    if (c.point_cm.x() < 10) c.point_cm.x() -= width;
  }
  for (const char* piece : {"front", "back"}) {
    g.seams.push_back({std::string(piece) + ".dart_1", {piece, {4, 5}}, {piece, {5, 6}}, false});
    g.seams.push_back({std::string(piece) + ".dart_2", {piece, {7, 8}}, {piece, {8, 9}}, false});
  }
  return g;
}

TEST(Drape, DartsNarrowAndWideCloseWhole) {
  for (const double width : {1.5, 4.0}) {
    SCOPED_TRACE(width);
    const Garment g = darted_skirt(width);
    validate_garment(g);
    const DrapeResult r = drape(g, body("avatar"), {});
    ASSERT_TRUE(r.report.verdict.has_value());
    EXPECT_TRUE(r.report.verdict->ok)
        << (r.report.verdict->reasons.empty() ? "" : r.report.verdict->reasons.front());
    EXPECT_EQ(r.report.quality.holes(), 0);
    EXPECT_LT(r.report.quality.seam_gap_after_merge_mm, 1.0);
    EXPECT_LT(r.report.strain_p99, 0.10);
  }
}

}  // namespace
}  // namespace toile
