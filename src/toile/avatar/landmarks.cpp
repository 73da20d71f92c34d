#include "toile/avatar/landmarks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "toile/avatar/landmark_finders.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"

namespace toile {
namespace {

constexpr std::array<std::string_view, 40> kNames = {"crotch",
                                                     "armpit_left",
                                                     "armpit_right",
                                                     "neck",
                                                     "neck_front",
                                                     "neck_back",
                                                     "shoulder_left",
                                                     "shoulder_right",
                                                     "neck_shoulder_left",
                                                     "neck_shoulder_right",
                                                     "mid_shoulder_left",
                                                     "mid_shoulder_right",
                                                     "bust",
                                                     "bust_front",
                                                     "bust_back",
                                                     "bust_left",
                                                     "bust_right",
                                                     "underbust",
                                                     "underbust_front",
                                                     "underbust_back",
                                                     "underbust_left",
                                                     "underbust_right",
                                                     "waist",
                                                     "waist_front",
                                                     "waist_back",
                                                     "waist_left",
                                                     "waist_right",
                                                     "hips",
                                                     "hips_front",
                                                     "hips_back",
                                                     "hips_left",
                                                     "hips_right",
                                                     "knee_left",
                                                     "knee_right",
                                                     "ankle_left",
                                                     "ankle_right",
                                                     "elbow_left",
                                                     "elbow_right",
                                                     "wrist_left",
                                                     "wrist_right"};

// The landmarks measured on a torso section at their height: given there,
// they are measured at the given height.
constexpr std::array<const char*, 5> kSections = {"neck", "bust", "underbust", "waist", "hips"};

[[noreturn]] void not_a_body(const std::string& why) {
  throw InputError(
      "find_landmarks: the mesh does not look like a standing body (metres, y up, facing +z, "
      "arms apart from the torso): " +
      why);
}

// Runs the finders in order, each followed by what the user gave.
class FinderRun {
 public:
  FinderRun(BodyScan& scan, const Landmarks& given) : scan_(scan), given_(given) {}

  // Runs `finder`, which finds `outputs`; when it fails, the given
  // landmarks must hold all of them.
  void step(const std::vector<std::string>& outputs, const std::function<void()>& finder) {
    try {
      finder();
    } catch (const LandmarkNotFound& e) {
      std::vector<std::string> missing;
      for (const std::string& name : outputs)
        if (!given_.points.contains(name)) missing.push_back(name);
      if (!missing.empty()) {
        std::string names;
        for (const std::string& n : missing) names += (names.empty() ? "" : ", ") + n;
        throw InputError("find_landmarks: " + std::string(e.what()) +
                         "; a landmark file (--landmarks, docs/formats/landmarks.md) can give " +
                         names);
      }
    }
    for (const std::string& name : outputs) use_given(name);
  }

  Landmarks& result() { return found_; }

 private:
  void use_given(const std::string& name) {
    const auto given = given_.points.find(name);
    if (given == given_.points.end()) return;
    const bool section = std::find(kSections.begin(), kSections.end(), name) != kSections.end();
    if (section) {
      if (const auto s = scan_.torso(given->second.y()))
        add_section(found_, name, *s, given->second.y());
      if (name == "neck") {
        for (const char* drop : {"neck_left", "neck_right"}) found_.points.erase(drop);
      }
    }
    for (const auto& [other, p] : given_.points) {
      if (other == name || (section && other.starts_with(name + "_"))) found_.points[other] = p;
    }
  }

  BodyScan& scan_;
  const Landmarks& given_;
  Landmarks found_;
};

}  // namespace

std::span<const std::string_view> landmark_names() {
  return kNames;
}

const Eigen::Vector3d& Landmarks::at(const std::string& name) const {
  const auto it = points.find(name);
  if (it != points.end()) return it->second;
  std::string names;
  for (const auto& [key, point] : points) names += (names.empty() ? "" : ", ") + key;
  throw InputError("no landmark \"" + name + "\"; the landmarks are " +
                   (names.empty() ? "(none)" : names));
}

Landmarks find_landmarks(const TriangleMesh& body, const Landmarks& given) {
  validate_mesh(body, "find_landmarks: body");
  if (body.triangles.empty()) not_a_body("it has no triangles");
  const Eigen::AlignedBox3d box = mesh_bounds(body);
  const double H = box.sizes().y();
  if (!(H > 0.5 && H < 3.0))
    not_a_body("its height is " + std::to_string(H) + " (expected 0.5 to 3 m)");
  if (box.sizes().x() > 1.3 * H || box.sizes().z() > 0.6 * H)
    not_a_body("it is wider or deeper than tall");
  BodyScan scan(body);
  FinderRun run(scan, given);
  Landmarks& l = run.result();
  std::array<ArmStart, 2> arms;
  run.step({"crotch"}, [&] { find_crotch(scan, l); });
  run.step({"armpit_left", "armpit_right"}, [&] { arms = find_armpits(scan, l); });
  run.step({"neck"}, [&] { find_neck(scan, l); });
  run.step({"shoulder_left", "shoulder_right"}, [&] { find_shoulders(scan, l); });
  run.step({"neck_shoulder_left", "neck_shoulder_right", "mid_shoulder_left", "mid_shoulder_right"},
           [&] { find_shoulder_line(scan, l); });
  run.step({"bust"}, [&] { find_bust(scan, l); });
  run.step({"waist"}, [&] { find_waist(scan, l); });
  run.step({"underbust"}, [&] { find_underbust(scan, l); });
  run.step({"hips"}, [&] { find_hips(scan, l); });
  run.step({"knee_left", "knee_right", "ankle_left", "ankle_right"},
           [&] { find_knees_and_ankles(scan, l); });
  run.step({"elbow_left", "wrist_left"}, [&] { find_arm(scan, 1, arms[0], l); });
  run.step({"elbow_right", "wrist_right"}, [&] { find_arm(scan, -1, arms[1], l); });
  // The rest of what a file gives (points no finder finds).
  for (const auto& [name, p] : given.points) l.points[name] = p;
  return l;
}

Landmarks read_landmark_file(const std::filesystem::path& file) {
  const std::string text = read_file(file.string());
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file.string() + ": not valid JSON: " + e.what());
  }
  if (!document.is_object() || !document.contains("landmarks") ||
      !document["landmarks"].is_object()) {
    throw InputError(file.string() +
                     ": expected an object {\"landmarks\": {\"name\": [x, y, z], ...}}");
  }
  Landmarks read;
  for (const auto& [name, value] : document["landmarks"].items()) {
    if (std::find(kNames.begin(), kNames.end(), name) == kNames.end()) {
      std::string names;
      for (const std::string_view n : kNames) names += (names.empty() ? "" : ", ") + std::string(n);
      throw InputError(file.string() + ": landmarks." + name +
                       ": no such landmark; the landmarks are " + names);
    }
    if (!value.is_array() || value.size() != 3) {
      throw InputError(file.string() + ": landmarks." + name + ": expected [x, y, z] in metres");
    }
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i) {
      const auto& c = value[static_cast<std::size_t>(i)];
      if (!c.is_number() || !std::isfinite(c.get<double>())) {
        throw InputError(file.string() + ": landmarks." + name + "[" + std::to_string(i) +
                         "]: expected a finite number");
      }
      p[i] = c.get<double>();
    }
    read.points[name] = p;
  }
  return read;
}

}  // namespace toile
