// Issue 4's must-hold: every sample garment, drafted to the body as
// `toile drape` drafts it, drapes on the built-in avatar and on every real
// body with no particle inside the body, every seam closed below 1 mm, at
// rest, where a garment belongs (not a heap on the head), and with the
// 99th-percentile strain below 10% (they measure 0.01–0.08: docs/benchmarks.md,
// "Draping"), with the verdict ok (issue 15). Slow (a dozen whole drapes):
// labelled `slow`, run by the dev build only.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include "toile/avatar/avatar.hpp"
#include "toile/drape/drape.hpp"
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

}  // namespace
}  // namespace toile
