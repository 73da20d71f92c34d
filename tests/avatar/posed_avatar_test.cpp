// The avatar in other poses (arms from 25° to a T-pose, legs spread up to
// 15°) and sizes, held against the skeleton it was built round: the
// landmarks found on the surface must lie on the limbs' axes near the
// joints, whatever the pose, and the girths must stay the measured ones.
// The joints come from the model's builders and share no code with the
// landmark finders.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include "avatar/body_checks.hpp"
#include "test_util.hpp"
#include "toile/avatar/avatar.hpp"
#include "toile/avatar/landmarks.hpp"
#include "toile/error.hpp"

namespace toile {
namespace {

using Eigen::Vector3d;

struct Case {
  std::string size;
  double arm_angle_deg, leg_spread_deg;
};

void PrintTo(const Case& c, std::ostream* out) {
  *out << c.size << ", arms " << c.arm_angle_deg << "°, legs " << c.leg_spread_deg << "°";
}

// Distance from p to the polyline through `points`.
double to_chain(const Vector3d& p, std::initializer_list<Vector3d> points) {
  double nearest = 1e300;
  for (auto a = points.begin(), b = a + 1; b != points.end(); ++a, ++b) {
    const Vector3d ab = *b - *a;
    const double t = std::clamp((p - *a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    nearest = std::min(nearest, (p - *a - t * ab).norm());
  }
  return nearest;
}

class PosedAvatar : public ::testing::TestWithParam<Case> {};

TEST_P(PosedAvatar, LandmarksFollowTheSkeleton) {
  const Case& c = GetParam();
  if (c.arm_angle_deg < 90) {
    TOILE_SKIP_UNDER_SANITIZERS("the T-poses under ASan, every pose in dev");
  }
  const BodyMeasurements& m = avatar_size(c.size).measurements;
  const Avatar avatar = make_posed_avatar(m, {c.arm_angle_deg, c.leg_spread_deg});
  const auto topo = testing::topology(avatar.mesh);
  EXPECT_TRUE(topo.closed_oriented);
  EXPECT_EQ(topo.euler, 2);
  const Eigen::AlignedBox3d box = mesh_bounds(avatar.mesh);
  EXPECT_NEAR(box.min().y(), 0.0, 1e-9);  // standing on the floor
  EXPECT_LE(box.max().y(), m.height / 100 + 1e-9);
  // Spread 15°, a leg of 0.8 m lifts its sole by 0.8 (1 − cos 15°) ≈ 2.7 cm.
  EXPECT_GT(box.max().y(), m.height / 100 - 0.035);

  const Landmarks l = find_landmarks(avatar.mesh);
  testing::expect_anatomical_order(l);
  const auto& joint = avatar.joints;
  for (const std::string side : {"_left", "_right"}) {
    const Vector3d shoulder = joint.at("shoulder_joint" + side), elbow = joint.at("elbow" + side),
                   wrist = joint.at("wrist" + side), hip = joint.at("hip_joint" + side),
                   knee = joint.at("knee" + side), ankle = joint.at("ankle" + side);
    // On the limb's axis (the finders take section centres)…
    EXPECT_LT(to_chain(l.at("elbow" + side), {shoulder, elbow, wrist}), 0.015) << side;
    EXPECT_LT(to_chain(l.at("wrist" + side), {elbow, wrist}), 0.01) << side;
    EXPECT_LT(to_chain(l.at("knee" + side), {hip, knee, ankle}), 0.015) << side;
    EXPECT_LT(to_chain(l.at("ankle" + side), {knee, ankle}), 0.01) << side;
    // …near the joint: the finders' wrist is where the forearm has thinned
    // (a few cm above the hand), their ankle the narrowest section above the
    // ankle bones, their elbow 55% of the way down the arm.
    EXPECT_LT((l.at("elbow" + side) - elbow).norm(), 0.05) << side;
    EXPECT_LT((l.at("wrist" + side) - wrist).norm(), 0.07) << side;
    EXPECT_LT((l.at("knee" + side) - knee).norm(), 0.035) << side;
    EXPECT_LT((l.at("ankle" + side) - ankle).norm(), 0.065) << side;
    EXPECT_LT((l.at("shoulder" + side) - joint.at("shoulder" + side)).norm(), 0.035) << side;
  }
  EXPECT_NEAR(l.at("crotch").y(), joint.at("crotch").y(), 0.015);
  EXPECT_NEAR(l.girths_cm.at("bust"), m.bust, 0.015 * m.bust);
  EXPECT_NEAR(l.girths_cm.at("waist"), m.waist, 0.015 * m.waist);
  EXPECT_NEAR(l.girths_cm.at("hips"), m.hip, 0.015 * m.hip);
}

INSTANTIATE_TEST_SUITE_P(
    Poses, PosedAvatar,
    ::testing::Values(Case{"women-34", 25, 0}, Case{"women-38", 30, 15}, Case{"women-42", 55, 8},
                      Case{"women-46", 40, 0}, Case{"women-46", 90, 15}, Case{"men-46", 25, 10},
                      Case{"men-50", 35, 5}, Case{"men-56", 70, 15}, Case{"men-56", 90, 0}),
    [](const auto& param_info) {
      std::string name = param_info.param.size + "_arms_" +
                         std::to_string(static_cast<int>(param_info.param.arm_angle_deg)) +
                         "_legs_" +
                         std::to_string(static_cast<int>(param_info.param.leg_spread_deg));
      std::replace(name.begin(), name.end(), '-', '_');
      return name;
    });

TEST(PosedAvatar, ArmsAgainstTheTorsoAreRefusedWithAnAngleThatWorks) {
  const BodyMeasurements& m = avatar_size("women-46").measurements;
  try {
    make_posed_avatar(m, {25, 0});
    FAIL() << "arms at 25° on women-46 touch the torso";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("arm_angle_deg = 25"), std::string::npos) << what;
    const auto at = what.find(" degrees keeps them apart");
    ASSERT_NE(at, std::string::npos) << what;
    const double suggested = std::stod(what.substr(what.rfind(' ', at - 1) + 1));
    EXPECT_GE(make_posed_avatar(m, {suggested, 0}).arm_clearance_m, 0.02);
  }
  // (The default pose keeps every size's arms apart: avatar_test's
  // EverySize builds them all.)
}

TEST(PosedAvatar, PoseAnglesOutOfRangeAreNamed) {
  const BodyMeasurements& m = avatar_size(kDefaultAvatarSize).measurements;
  for (const AvatarPose pose : {AvatarPose{10, 0}, AvatarPose{95, 0}, AvatarPose{40, -1},
                                AvatarPose{40, 20}, AvatarPose{std::nan(""), 0}}) {
    try {
      make_posed_avatar(m, pose);
      ADD_FAILURE() << pose.arm_angle_deg << " " << pose.leg_spread_deg;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("avatar pose"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace toile
