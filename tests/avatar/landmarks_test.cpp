#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "avatar/body_checks.hpp"
#include "toile/avatar/avatar.hpp"
#include "toile/avatar/landmarks.hpp"
#include "toile/error.hpp"

namespace toile {
namespace {

const std::string kBodies = std::string(TOILE_SHARED_DATA) + "/bodies/";

// The `key: value` lines of GarmentCode's body yaml (cm).
std::map<std::string, double> read_yaml_numbers(const std::string& path) {
  std::map<std::string, double> numbers;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos || colon + 1 >= line.size()) continue;
    const std::string key =
        line.substr(line.find_first_not_of(' '), colon - line.find_first_not_of(' '));
    try {
      numbers[key] = std::stod(line.substr(colon + 1));
    } catch (const std::exception&) {
    }
  }
  return numbers;
}

// Whether q is inside the closed mesh: the parity of a ray's crossings
// (Möller & Trumbore 1997), the ray skewed off the axes so that it meets no
// edge of these meshes exactly.
bool inside(const TriangleMesh& m, const Eigen::Vector3d& q) {
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0.0131, 0.0071).normalized();
  int crossings = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.positions[static_cast<size_t>(t[0])];
    const Eigen::Vector3d e1 = m.positions[static_cast<size_t>(t[1])] - a;
    const Eigen::Vector3d e2 = m.positions[static_cast<size_t>(t[2])] - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = q - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d r = s.cross(e1);
    const double v = d.dot(r) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(r) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

// Elbows and wrists of an A-pose body lie in its arms, on the arm's axis:
// inside the mesh, well outside the armpit (not on the torso or a thigh), the
// forearm's axis elbow → wrist inside the arm (the sleeve's tube is built
// round it), the elbow about halfway from shoulder to wrist, the wrist above
// the crotch (a hanging hand's wrist by a thigh would be below), and the two
// sides mirrored.
void expect_elbows_and_wrists_on_the_arms(const TriangleMesh& body, const Landmarks& l) {
  const double centre = l.at("waist").x();
  for (const std::string side : {"_left", "_right"}) {
    const Eigen::Vector3d shoulder = l.at("shoulder" + side), elbow = l.at("elbow" + side),
                          wrist = l.at("wrist" + side);
    const double armpit_out = std::abs(l.at("armpit" + side).x() - centre);
    EXPECT_GT(std::abs(elbow.x() - centre), armpit_out + 0.08) << side;
    EXPECT_GT(std::abs(wrist.x() - centre), std::abs(elbow.x() - centre) + 0.05) << side;
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0})
      EXPECT_TRUE(inside(body, elbow + t * (wrist - elbow))) << side << " elbow→wrist at " << t;
    const double along =
        (elbow - shoulder).dot(wrist - shoulder) / (wrist - shoulder).squaredNorm();
    EXPECT_GT(along, 0.40) << side;
    EXPECT_LT(along, 0.60) << side;
    EXPECT_GT(wrist.y(), l.at("crotch").y() + 0.05) << side;
  }
  for (const std::string part : {"elbow", "wrist"}) {
    const Eigen::Vector3d left = l.at(part + "_left"), right = l.at(part + "_right");
    EXPECT_NEAR(left.x() - centre, centre - right.x(), 0.03) << part;
    EXPECT_NEAR(left.y(), right.y(), 0.03) << part;
    EXPECT_NEAR(left.z(), right.z(), 0.03) << part;
  }
}

TEST(FindLandmarks, TheAvatarsElbowsAndWristsAreOnItsArms) {
  const TriangleMesh body = make_avatar(avatar_size(kDefaultAvatarSize).measurements);
  const Landmarks l = find_landmarks(body);
  testing::expect_anatomical_order(l);
  expect_elbows_and_wrists_on_the_arms(body, l);
}

TEST(FindLandmarks, GarmentCodeMeanFemaleMatchesItsMeasurements) {
  const std::string obj = kBodies + "garmentcode_mean_female.obj";
  if (!std::filesystem::exists(obj)) GTEST_SKIP() << obj << " is absent";
  const TriangleMesh body = testing::read_obj(obj, 1.0);
  const Landmarks l = find_landmarks(body);
  testing::expect_anatomical_order(l);
  expect_elbows_and_wrists_on_the_arms(body, l);
  // GarmentCode measures the same mesh with tape-like (convex) horizontal
  // paths; the levels are chosen a little differently (its hip line is a
  // fixed distance below the waist, ours the seat's fullest level), so 2%.
  const auto yaml = read_yaml_numbers(kBodies + "garmentcode_mean_female.yaml");
  EXPECT_NEAR(l.girths_cm.at("bust"), yaml.at("bust"), 0.02 * yaml.at("bust"));
  EXPECT_NEAR(l.girths_cm.at("waist"), yaml.at("waist"), 0.02 * yaml.at("waist"));
  EXPECT_NEAR(l.girths_cm.at("hips"), yaml.at("hips"), 0.02 * yaml.at("hips"));
  // Its hip line lies hips_line below the waist line.
  EXPECT_NEAR(l.at("waist").y() - l.at("hips").y(), yaml.at("hips_line") / 100, 0.03);
  // Shoulders: its shoulder_w is the straight shoulder-point distance.
  EXPECT_NEAR(l.at("shoulder_left").x() - l.at("shoulder_right").x(), yaml.at("shoulder_w") / 100,
              0.03);
}

TEST(FindLandmarks, MakeHumanInDecimetresWithTheOriginAtTheHips) {
  const std::string obj = kBodies + "makehuman_body.obj";
  if (!std::filesystem::exists(obj)) GTEST_SKIP() << obj << " is absent";
  const TriangleMesh body = testing::read_obj(obj, 0.1);
  const Landmarks l = find_landmarks(body);
  testing::expect_anatomical_order(l);
  // Its forearms bend forward from the elbow (hands before the thighs); the
  // elbows and wrists must follow the arm, not a straight line to the hand.
  expect_elbows_and_wrists_on_the_arms(body, l);
  // No measurement file: plausible adult girths (cm), bust and hips over waist.
  EXPECT_GT(l.girths_cm.at("bust"), 70);
  EXPECT_LT(l.girths_cm.at("bust"), 110);
  EXPECT_GT(l.girths_cm.at("hips"), 85);
  EXPECT_LT(l.girths_cm.at("hips"), 115);
  EXPECT_LT(l.girths_cm.at("waist"), l.girths_cm.at("bust"));
  EXPECT_LT(l.girths_cm.at("waist"), l.girths_cm.at("hips"));
  EXPECT_GT(l.girths_cm.at("neck"), 25);
  EXPECT_LT(l.girths_cm.at("neck"), 45);
}

TEST(FindLandmarks, AnyOriginGivesTheSamePointsMoved) {
  const TriangleMesh body = make_avatar(avatar_size(kDefaultAvatarSize).measurements);
  TriangleMesh moved = body;
  const Eigen::Vector3d offset(0.3, -0.8, 0.5);
  for (auto& p : moved.positions) p += offset;
  const Landmarks a = find_landmarks(body), b = find_landmarks(moved);
  for (const auto& [name, p] : a.points)
    EXPECT_NEAR((b.at(name) - p - offset).norm(), 0.0, 1e-6) << name;
  for (const auto& [name, g] : a.girths_cm) EXPECT_NEAR(b.girths_cm.at(name), g, 1e-6) << name;
}

TEST(FindLandmarks, ABallIsNoBody) {
  TriangleMesh cube;
  cube.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                    {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  cube.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                    {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
  EXPECT_THROW(find_landmarks(cube), InputError);
  EXPECT_THROW(find_landmarks(TriangleMesh{}), InputError);
}

TEST(Landmarks, AtNamesTheMissingAndTheKnown) {
  Landmarks l;
  l.points["waist"] = Eigen::Vector3d(0, 1, 0);
  EXPECT_EQ(l.at("waist").y(), 1.0);
  try {
    l.at("elbow_left");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("elbow_left"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("waist"), std::string::npos);
  }
}

class OverrideFile : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::path(::testing::TempDir()) / name;
    std::ofstream(path) << text;
    return path;
  }
};

// A given landmark replaces the found one, and what is measured there is
// measured at its height: a waist given 4 cm lower has the girth of the
// section there, not of the found waist.
TEST_F(OverrideFile, GivenLandmarksReplaceTheFoundOnes) {
  const TriangleMesh body = make_avatar(avatar_size("women-40").measurements);
  const Landmarks found = find_landmarks(body);
  Landmarks given;
  const Eigen::Vector3d lower = found.at("waist") - Eigen::Vector3d(0, 0.04, 0);
  given.points["waist"] = lower;
  const Landmarks l = find_landmarks(body, given);
  EXPECT_EQ(l.at("waist"), lower);
  EXPECT_NE(l.girths_cm.at("waist"), found.girths_cm.at("waist"));
  EXPECT_NEAR(l.at("waist_front").y(), lower.y(), 1e-12);
  EXPECT_EQ(l.at("bust"), found.at("bust"));
  EXPECT_EQ(l.at("elbow_left"), found.at("elbow_left"));
}

TEST_F(OverrideFile, RoundTripsFoundLandmarks) {
  const Landmarks found = find_landmarks(make_avatar(avatar_size("women-40").measurements));
  std::string json = R"({"landmarks": {)";
  char buffer[200];
  bool first = true;
  for (const auto& [name, p] : found.points) {
    std::snprintf(buffer, sizeof buffer, "%s\"%s\": [%.17g, %.17g, %.17g]", first ? "" : ", ",
                  name.c_str(), p.x(), p.y(), p.z());
    json += buffer;
    first = false;
  }
  json += "}}";
  const Landmarks read = read_landmark_file(write("all.json", json));
  ASSERT_EQ(read.points.size(), found.points.size());
  for (const auto& [name, p] : found.points) EXPECT_EQ(read.at(name), p) << name;
  // Every name found is a name a file may give.
  for (const auto& [name, p] : found.points) {
    EXPECT_NE(std::find(landmark_names().begin(), landmark_names().end(), name),
              landmark_names().end())
        << name;
  }
}

TEST_F(OverrideFile, BadContentNamesTheFileAndTheKey) {
  const auto bad_json = write("bad.json", R"({"landmarks": {"waist": [0, 1, )");
  try {
    read_landmark_file(bad_json);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad_json.string()), std::string::npos) << e.what();
  }
  const auto bad_entry =
      write("entry.json", R"({"landmarks": {"waist": [0, 1, 0], "knee_left": [0, "high", 0]}})");
  try {
    read_landmark_file(bad_entry);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad_entry.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("knee_left"), std::string::npos) << e.what();
  }
  const auto unknown = write("unknown.json", R"({"landmarks": {"navle": [0, 1, 0]}})");
  try {
    read_landmark_file(unknown);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("landmarks.navle: no such landmark"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("shoulder_left"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_landmark_file(write("shape.json", R"({"points": {}})")), InputError);
  EXPECT_THROW(read_landmark_file("/nonexistent/landmarks.json"), InputError);
}

}  // namespace
}  // namespace toile
