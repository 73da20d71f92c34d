// Bodies as users bring them: the avatar written out in other units, axes,
// facings and places must load to the same body with the same landmarks;
// a landmark file's points are in the file's own axes; and a body the
// finders cannot read (a dress form, its arms cut off) is measured once a
// landmark file gives what they miss.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "drape/default_avatar.hpp"
#include "test_util.hpp"
#include "toile/avatar/avatar.hpp"
#include "toile/drape/body.hpp"
#include "toile/error.hpp"
#include "toile/mesh/mesh_io.hpp"

namespace toile {
namespace {

using V = Eigen::Vector3d;

// A file's own frame: its positions are scale · (rotation · p + offset) for
// an avatar point p (m, y up, facing +z).
struct FileFrame {
  std::string name;
  double units_per_metre;
  Eigen::Matrix3d rotation;
  V offset;
};

// gtest prints a parameter by its name, not its bytes.
void PrintTo(const FileFrame& f, std::ostream* os) {
  *os << f.name;
}

Eigen::Matrix3d rows(const V& x, const V& y, const V& z) {
  Eigen::Matrix3d m;
  m.row(0) = x;
  m.row(1) = y;
  m.row(2) = z;
  return m;
}

std::vector<FileFrame> file_frames() {
  return {
      // Blender's: z up, the front towards −y; centimetres.
      {"blender_cm", 100, rows(V(1, 0, 0), V(0, 0, -1), V(0, 1, 0)), V(0.2, -0.4, 0)},
      // y up but facing −z, millimetres, far from the origin.
      {"back_to_front_mm", 1000, rows(V(-1, 0, 0), V(0, 1, 0), V(0, 0, -1)), V(3, -1, 2)},
      // x up, decimetres.
      {"x_up_dm", 10, rows(V(0, 1, 0), V(-1, 0, 0), V(0, 0, 1)), V(0, 0, 0)},
      // Upside down, metres.
      {"upside_down_m", 1, rows(V(-1, 0, 0), V(0, -1, 0), V(0, 0, 1)), V(0, 1.7, 0)},
  };
}

std::filesystem::path write_in_frame(const test::TempDir& dir, const FileFrame& f,
                                     const TriangleMesh& mesh) {
  NamedMesh out{"body", mesh, {0.5, 0.5, 0.5, 1.0}, false};
  for (V& p : out.mesh.positions) p = f.units_per_metre * (f.rotation * p + f.offset);
  out.mesh.normals.clear();
  const std::filesystem::path file = dir / (f.name + ".obj");
  write_obj(file, std::span<const NamedMesh>(&out, 1));
  return file;
}

void write_landmarks(const std::filesystem::path& file, const std::map<std::string, V>& points) {
  std::ofstream out(file);
  out << "{\"landmarks\": {";
  const char* comma = "";
  for (const auto& [name, p] : points) {
    out << comma << '"' << name << "\": [" << p.x() << ", " << p.y() << ", " << p.z() << "]";
    comma = ", ";
  }
  out << "}}\n";
}

class FileFrames : public ::testing::TestWithParam<FileFrame> {};

TEST_P(FileFrames, LoadToTheSameBodyAndLandmarks) {
  const FileFrame& f = GetParam();
  const test::TempDir dir;
  const DrapeBody body = load_body(write_in_frame(dir, f, test::default_avatar().mesh));
  // Stood up and turned back exactly; only the place differs.
  const V shift = mesh_bounds(body.mesh).min() - mesh_bounds(test::default_avatar().mesh).min();
  EXPECT_NEAR(
      (mesh_bounds(body.mesh).sizes() - mesh_bounds(test::default_avatar().mesh).sizes()).norm(),
      0.0, 1e-5);
  for (const auto& [name, p] : test::default_avatar().landmarks.points)
    EXPECT_LT((body.landmarks.at(name) - shift - p).norm(), 1e-3) << name;
  for (const auto& [name, g] : test::default_avatar().landmarks.girths_cm)
    EXPECT_NEAR(body.landmarks.girths_cm.at(name), g, 0.05) << name;
  // Back in the file's axes (metres): the file's rotation of the avatar.
  EXPECT_LT((body.to_file_axes - f.rotation).norm(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Frames, FileFrames, ::testing::ValuesIn(file_frames()),
                         [](const auto& param_info) { return param_info.param.name; });

TEST(LandmarkFile, PointsAreInTheBodyFilesAxes) {
  const FileFrame f = file_frames()[0];  // z up, centimetres
  const test::TempDir dir;
  const std::filesystem::path obj = write_in_frame(dir, f, test::default_avatar().mesh);
  // The waist given 4 cm higher than found, in the file's axes and metres.
  const V waist = test::default_avatar().landmarks.at("waist") + V(0, 0.04, 0);
  write_landmarks(dir / "given.json", {{"waist", f.rotation * waist + f.offset}});
  const DrapeBody body = load_body(obj, {}, dir / "given.json");
  const V shift = mesh_bounds(body.mesh).min() - mesh_bounds(test::default_avatar().mesh).min();
  EXPECT_LT((body.landmarks.at("waist") - shift - waist).norm(), 1e-6);
  // Measured where it was given: the body is fuller 4 cm above its waist.
  EXPECT_GT(body.landmarks.girths_cm.at("waist"),
            test::default_avatar().landmarks.girths_cm.at("waist") + 0.5);
  EXPECT_NEAR(body.landmarks.at("waist_front").y() - shift.y(), waist.y(), 1e-6);
}

// The avatar with its arms cut off at the shoulders and the cuts capped
// (a fan round each hole's centre): closed, but with nothing for the
// armpit, elbow and wrist finders to find.
TriangleMesh dress_form(const TriangleMesh& body, double cut_x) {
  TriangleMesh form;
  std::vector<int> index(body.positions.size(), -1);
  const auto arm = [&](const V& p) { return std::abs(p.x()) > cut_x && p.y() > 0.95; };
  for (const auto& t : body.triangles) {
    bool keep = true;
    for (int v : t) keep = keep && !arm(body.positions[static_cast<std::size_t>(v)]);
    if (!keep) continue;
    std::array<int, 3> kept{};
    for (std::size_t c = 0; c < 3; ++c) {
      int& i = index[static_cast<std::size_t>(t[c])];
      if (i < 0) {
        i = static_cast<int>(form.positions.size());
        form.positions.push_back(body.positions[static_cast<std::size_t>(t[c])]);
      }
      kept[c] = i;
    }
    form.triangles.push_back(kept);
  }
  // Boundary: directed edges whose reverse no triangle has.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : form.triangles)
    for (std::size_t c = 0; c < 3; ++c) ++directed[{t[c], t[(c + 1) % 3]}];
  std::map<int, int> next;  // along the hole, against the triangles' direction
  for (const auto& [e, n] : directed)
    if (!directed.contains({e.second, e.first})) next[e.second] = e.first;
  while (!next.empty()) {
    std::vector<int> loop = {next.begin()->first};
    while (true) {
      const auto it = next.find(loop.back());
      if (it == next.end()) break;
      const int to = it->second;
      next.erase(it);
      if (to == loop.front()) break;
      loop.push_back(to);
    }
    V centre = V::Zero();
    for (int v : loop) centre += form.positions[static_cast<std::size_t>(v)];
    form.positions.push_back(centre / static_cast<double>(loop.size()));
    const int c = static_cast<int>(form.positions.size()) - 1;
    for (std::size_t i = 0; i < loop.size(); ++i)
      form.triangles.push_back({loop[i], loop[(i + 1) % loop.size()], c});
  }
  return form;
}

TEST(LandmarkFile, GivesWhatTheFindersCannotFindOnADressForm) {
  const test::TempDir dir;
  const FileFrame as_is{"form", 1, Eigen::Matrix3d::Identity(), V::Zero()};
  const TriangleMesh form = dress_form(test::default_avatar().mesh,
                                       test::default_avatar().landmarks.at("shoulder_left").x());
  const std::filesystem::path obj = write_in_frame(dir, as_is, form);
  try {
    load_body(obj);
    FAIL() << "a body without arms has no armpits to find";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(obj.string()), std::string::npos) << what;
    EXPECT_NE(what.find("elbow_left"), std::string::npos) << what;
    EXPECT_NE(what.find("landmark file"), std::string::npos) << what;
  }
  std::map<std::string, V> given;
  for (const std::string name : {"armpit", "elbow", "wrist"})
    for (const std::string side : {"_left", "_right"})
      given[name + side] = test::default_avatar().landmarks.at(name + side);
  write_landmarks(dir / "form.json", given);
  const DrapeBody body = load_body(obj, {}, dir / "form.json");
  for (const std::string name : {"bust", "waist", "hips", "neck"})
    EXPECT_NEAR(body.landmarks.girths_cm.at(name),
                test::default_avatar().landmarks.girths_cm.at(name),
                0.005 * test::default_avatar().landmarks.girths_cm.at(name))
        << name;
  // Enough to draft a sample garment; the sleeves' upper arm is graded.
  ASSERT_FALSE(body.landmarks.girths_cm.contains("upper_arm"));
  EXPECT_FALSE(body.warnings.empty());
  const Measurements m = body_measurements(body);
  EXPECT_NEAR(m.upper_arm / m.bust, Measurements{}.upper_arm / Measurements{}.bust, 1e-9);
}

}  // namespace
}  // namespace toile
