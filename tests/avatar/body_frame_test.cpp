// standing_frame against bodies turned every way a file can hold them: each
// of the 24 axis-aligned rotations (y or z or x up, either end, facing any
// of the four ways) must be undone exactly.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "avatar/body_checks.hpp"
#include "toile/avatar/avatar.hpp"
#include "toile/avatar/body_frame.hpp"

namespace toile {
namespace {

// The proper rotations whose entries are 0 and ±1: 6 axis permutations ×
// 8 sign choices, half of them with determinant +1.
std::vector<Eigen::Matrix3d> axis_rotations() {
  std::vector<Eigen::Matrix3d> all;
  const int permutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : permutations)
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
      for (int row = 0; row < 3; ++row) r(row, p[row]) = (signs >> row) & 1 ? -1.0 : 1.0;
      if (r.determinant() > 0) all.push_back(r);
    }
  return all;
}

TriangleMesh turned(const TriangleMesh& mesh, const Eigen::Matrix3d& r) {
  TriangleMesh out = mesh;
  for (Eigen::Vector3d& p : out.positions) p = r * p;
  out.normals.clear();
  return out;
}

// Every turn of `body` is undone to the frame `native` the upright body
// gets (the identity for a body already y up, facing +z).
void expect_every_turn_undone(const TriangleMesh& body, const Eigen::Matrix3d& native) {
  const std::vector<Eigen::Matrix3d> rotations = axis_rotations();
  ASSERT_EQ(rotations.size(), 24u);
  for (const Eigen::Matrix3d& r : rotations) {
    const BodyFrame frame = standing_frame(turned(body, r));
    EXPECT_LT((frame.rotation * r - native).norm(), 1e-9) << "turned by\n" << r;
  }
}

TEST(StandingFrame, TheAvatarInEveryOrientation) {
  const TriangleMesh a_pose = make_avatar(avatar_size(kDefaultAvatarSize).measurements);
  EXPECT_LT((standing_frame(a_pose).rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  expect_every_turn_undone(a_pose, Eigen::Matrix3d::Identity());
}

TEST(StandingFrame, ATPoseWiderThanTall) {
  // The arm span of a T-pose exceeds the height: the longest extent is not up.
  const Avatar t_pose = make_posed_avatar(avatar_size("men-50").measurements, {90, 10});
  const Eigen::AlignedBox3d box = mesh_bounds(t_pose.mesh);
  ASSERT_GT(box.sizes().x(), box.sizes().y());
  expect_every_turn_undone(t_pose.mesh, Eigen::Matrix3d::Identity());
}

TEST(StandingFrame, OnlyTheFacingWhenUpIsKnown) {
  const TriangleMesh body = make_avatar(avatar_size("men-46").measurements);
  for (int quarter = 0; quarter < 4; ++quarter) {
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(quarter * 3.14159265358979323846 / 2, Eigen::Vector3d::UnitY())
            .toRotationMatrix()
            .array()
            .round();
    const BodyFrame frame = standing_frame(turned(body, r), /*find_up=*/false);
    EXPECT_LT((frame.rotation * r - Eigen::Matrix3d::Identity()).norm(), 1e-9) << quarter;
  }
}

// The shared real bodies (metres or decimetres, y up in their files): each
// stands y up as it is, and every turn of it gives the same frame back.
class SharedBody : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedBody, EveryTurnGivesTheSameFrame) {
  const std::string obj = std::string(TOILE_SHARED_DATA) + "/bodies/" + GetParam();
  if (!std::filesystem::exists(obj)) GTEST_SKIP() << obj << " is absent";
  const TriangleMesh body = testing::read_obj(obj, 1.0);
  const Eigen::Matrix3d native = standing_frame(body).rotation;
  EXPECT_LT((native * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY()).norm(), 1e-12)
      << "stood up otherwise:\n"
      << native;
  expect_every_turn_undone(body, native);
}

INSTANTIATE_TEST_SUITE_P(Bodies, SharedBody,
                         ::testing::Values("garmentcode_mean_female.obj",
                                           "garmentcode_m_smpl_average_A40.obj",
                                           "gpg_f_smpl_template_TA_pose.obj", "makehuman_body.obj"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace toile
