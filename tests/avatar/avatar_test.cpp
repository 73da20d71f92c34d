#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "avatar/body_checks.hpp"
#include "test_util.hpp"
#include "toile/avatar/avatar.hpp"
#include "toile/error.hpp"

namespace toile {
namespace {

TEST(AvatarSizes, DefaultMatchesTheSampleGarments) {
  const BodyMeasurements& m = avatar_size(kDefaultAvatarSize).measurements;
  EXPECT_EQ(m.height, 168);
  EXPECT_EQ(m.bust, 88);
  EXPECT_EQ(m.waist, 72);
  EXPECT_EQ(m.hip, 96);
  EXPECT_TRUE(m.female);
}

TEST(AvatarSizes, RangesAndUnknownNames) {
  EXPECT_EQ(avatar_sizes().size(), 13u);
  EXPECT_NO_THROW(avatar_size("women-34"));
  EXPECT_NO_THROW(avatar_size("women-46"));
  EXPECT_NO_THROW(avatar_size("men-46"));
  EXPECT_NO_THROW(avatar_size("men-56"));
  try {
    avatar_size("women-99");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("women-99"), std::string::npos);
    EXPECT_NE(message.find("women-34"), std::string::npos);
    EXPECT_NE(message.find("men-56"), std::string::npos);
  }
}

TEST(MakeAvatar, ImplausibleMeasurementsAreNamed) {
  BodyMeasurements m = avatar_size(kDefaultAvatarSize).measurements;
  m.inseam = 20;
  try {
    make_avatar(m);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inseam"), std::string::npos) << e.what();
  }
  m = avatar_size(kDefaultAvatarSize).measurements;
  m.underbust = m.bust + 1;
  EXPECT_THROW(make_avatar(m), InputError);
  m = avatar_size(kDefaultAvatarSize).measurements;
  m.height = std::nan("");
  EXPECT_THROW(make_avatar(m), InputError);
}

class EverySize : public ::testing::TestWithParam<std::string> {};

TEST_P(EverySize, ClosedOutwardMeasuredBody) {
  if (GetParam() != std::string("women-38") && GetParam() != std::string("men-50")) {
    TOILE_SKIP_UNDER_SANITIZERS("two sizes under ASan (5 s an avatar), every size in dev");
  }
  const BodyMeasurements& m = avatar_size(GetParam()).measurements;
  const TriangleMesh body = make_avatar(m);
  EXPECT_NO_THROW(validate_mesh(body, "avatar"));
  const auto topo = testing::topology(body);
  EXPECT_TRUE(topo.closed_oriented);
  EXPECT_EQ(topo.euler, 2);  // one sphere-like surface
  EXPECT_GT(testing::signed_volume(body), 0.0);
  EXPECT_GE(body.triangle_count(), 20000);
  EXPECT_LE(body.triangle_count(), 60000);
  EXPECT_EQ(body.normals.size(), body.positions.size());

  const Eigen::AlignedBox3d box = mesh_bounds(body);
  EXPECT_NEAR(box.min().y(), 0.0, 1e-9);
  EXPECT_NEAR(box.sizes().y(), m.height / 100, 0.01);
  EXPECT_NEAR(box.center().x(), 0.0, 1e-9);
  EXPECT_NEAR(box.center().z(), 0.0, 1e-9);
  EXPECT_GT(box.sizes().x(), box.sizes().z());  // arms out to the sides, facing ±z

  const Landmarks l = find_landmarks(body);
  testing::expect_anatomical_order(l);
  EXPECT_NEAR(l.girths_cm.at("bust"), m.bust, 0.03 * m.bust);
  EXPECT_NEAR(l.girths_cm.at("waist"), m.waist, 0.03 * m.waist);
  EXPECT_NEAR(l.girths_cm.at("hips"), m.hip, 0.03 * m.hip);
  EXPECT_NEAR(l.at("crotch").y(), m.inseam / 100, 0.03);
  // The shoulder points are the shoulder width apart (acromion to acromion,
  // straight across here where the tape follows the back's curve: within 3 cm).
  EXPECT_NEAR(l.at("shoulder_left").x() - l.at("shoulder_right").x(), m.shoulder_width / 100, 0.03);
  // A-pose: the arm (shoulder to wrist) 30–45° from vertical.
  for (const std::string side : {"_left", "_right"}) {
    const Eigen::Vector3d arm = l.at("wrist" + side) - l.at("shoulder" + side);
    const double degrees = std::atan2(std::abs(arm.x()), -arm.y()) * 180 / 3.14159265358979323846;
    EXPECT_GT(degrees, 30.0) << side;
    EXPECT_LT(degrees, 45.0) << side;
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, EverySize,
                         ::testing::Values("women-34", "women-36", "women-38", "women-40",
                                           "women-42", "women-44", "women-46", "men-46", "men-48",
                                           "men-50", "men-52", "men-54", "men-56"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// Bigger sizes have bigger girths, size by size (coarse grid: the girths
// come from the model's surface, not the grid).
class NextSize : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(NextSize, HasBiggerGirths) {
  if (GetParam().first != "women-38") {
    TOILE_SKIP_UNDER_SANITIZERS("one pair of sizes under ASan, every pair in dev");
  }
  AvatarSettings coarse;
  coarse.resolution_m = 0.022;
  coarse.smoothing_iterations = 3;
  const Landmarks smaller =
      find_landmarks(make_avatar(avatar_size(GetParam().first).measurements, coarse));
  const Landmarks bigger =
      find_landmarks(make_avatar(avatar_size(GetParam().second).measurements, coarse));
  for (const std::string girth : {"bust", "waist", "hips"})
    EXPECT_GT(bigger.girths_cm.at(girth), smaller.girths_cm.at(girth)) << girth;
}

std::vector<std::pair<std::string, std::string>> next_sizes() {
  std::vector<std::pair<std::string, std::string>> pairs;
  const auto sizes = avatar_sizes();
  for (size_t i = 0; i + 1 < sizes.size(); ++i)
    if (sizes[i].name.substr(0, 3) == sizes[i + 1].name.substr(0, 3))  // "wom" / "men"
      pairs.emplace_back(sizes[i].name, sizes[i + 1].name);
  return pairs;
}

INSTANTIATE_TEST_SUITE_P(Sizes, NextSize, ::testing::ValuesIn(next_sizes()),
                         [](const auto& param_info) {
                           std::string name =
                               param_info.param.first + "_to_" + param_info.param.second;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(NextSize, CoversBothRanges) {
  EXPECT_EQ(next_sizes().size(), 11u);
}

}  // namespace
}  // namespace toile
