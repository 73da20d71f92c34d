#include "toile/drape/body.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "toile/avatar/avatar.hpp"
#include "toile/avatar/body_frame.hpp"
#include "toile/collide/point_triangle.hpp"
#include "toile/error.hpp"

namespace toile {

DrapeBody load_body(const std::filesystem::path& file, const ImportOptions& options,
                    const std::optional<std::filesystem::path>& landmark_file, Facing facing) {
  // Up found from the body, not from the file's longest extent (a T-pose's
  // arm span is as long as its height).
  ImportOptions as_is = options;
  if (options.up == UpAxis::kAuto) as_is.up = UpAxis::kY;
  ImportedMesh imported = import_mesh(file, as_is);
  DrapeBody body;
  body.source = file.string();
  body.mesh = std::move(imported.mesh);
  body.warnings = std::move(imported.warnings);
  Eigen::Matrix3d rotation = imported.rotation;  // file axes → the simulation's
  if (options.up == UpAxis::kAuto || facing == Facing::kAuto) {
    const BodyFrame frame = standing_frame(body.mesh, options.up == UpAxis::kAuto);
    for (Eigen::Vector3d& p : body.mesh.positions) p = frame.rotation * p;
    for (Eigen::Vector3d& n : body.mesh.normals) n = frame.rotation * n;
    rotation = frame.rotation * rotation;
    body.warnings.insert(body.warnings.end(), frame.notes.begin(), frame.notes.end());
  }
  body.to_file_axes = rotation.transpose();
  Landmarks given;
  if (landmark_file) {
    given = read_landmark_file(*landmark_file);
    for (auto& [name, p] : given.points) p = rotation * p;
  }
  try {
    body.landmarks = find_landmarks(body.mesh, given);
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what());
  }
  if (!body.landmarks.girths_cm.contains("upper_arm")) {
    body.warnings.push_back(
        "no arm was measured (elbows and wrists given): sleeves are drafted to the standard "
        "upper arm graded with the bust");
  }
  return body;
}

DrapeBody avatar_body(std::string_view size) {
  DrapeBody body;
  body.source = "avatar " + std::string(size);
  body.mesh = make_avatar(avatar_size(size).measurements);
  body.landmarks = find_landmarks(body.mesh);
  return body;
}

namespace {

Eigen::Vector3d triangle_normal(const TriangleMesh& body, int t) {
  const auto& v = body.triangles[static_cast<std::size_t>(t)];
  const Eigen::Vector3d& a = body.positions[static_cast<std::size_t>(v[0])];
  const Eigen::Vector3d& b = body.positions[static_cast<std::size_t>(v[1])];
  const Eigen::Vector3d& c = body.positions[static_cast<std::size_t>(v[2])];
  return (b - a).cross(c - a).normalized();
}

}  // namespace

BodyAnchor anchor_near(const TriangleMesh& body, const Eigen::Vector3d& point,
                       double normal_offset) {
  if (body.triangles.empty()) throw InputError("anchor: the body has no triangles");
  // Once per constraint point, so every triangle is visited.
  BodyAnchor best;
  best.normal_offset = normal_offset;
  double best_distance2 = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < body.triangles.size(); ++t) {
    const auto& v = body.triangles[t];
    const Eigen::Vector3d& a = body.positions[static_cast<std::size_t>(v[0])];
    const Eigen::Vector3d& b = body.positions[static_cast<std::size_t>(v[1])];
    const Eigen::Vector3d& c = body.positions[static_cast<std::size_t>(v[2])];
    const Eigen::Vector3d q = closest_point_on_triangle(point, a, b, c);
    const double d2 = (q - point).squaredNorm();
    if (d2 >= best_distance2) continue;
    // Barycentric coordinates of q (Ericson §3.4), from the sub-areas.
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double area2 = n.squaredNorm();
    if (!(area2 > 0.0)) continue;
    const double u = (c - b).cross(q - b).dot(n) / area2;
    const double w = (b - a).cross(q - a).dot(n) / area2;
    best_distance2 = d2;
    best.triangle = static_cast<int>(t);
    best.barycentric = Eigen::Vector3d(u, 1.0 - u - w, w);
  }
  return best;
}

Eigen::Vector3d anchor_position(const TriangleMesh& body, const BodyAnchor& anchor) {
  const auto& v = body.triangles[static_cast<std::size_t>(anchor.triangle)];
  const Eigen::Vector3d on_surface =
      anchor.barycentric[0] * body.positions[static_cast<std::size_t>(v[0])] +
      anchor.barycentric[1] * body.positions[static_cast<std::size_t>(v[1])] +
      anchor.barycentric[2] * body.positions[static_cast<std::size_t>(v[2])];
  return on_surface + anchor.normal_offset * triangle_normal(body, anchor.triangle);
}

Measurements body_measurements(const DrapeBody& body) {
  const Landmarks& l = body.landmarks;
  auto girth = [&](const std::string& name) {
    const auto g = l.girths_cm.find(name);
    if (g == l.girths_cm.end()) throw InputError(body.source + ": no " + name + " girth");
    return g->second;
  };
  // Heights (cm) of a landmark, or of a left/right pair's middle.
  auto y = [&](const std::string& name) { return 100 * l.at(name).y(); };
  auto pair_y = [&](const std::string& name) {
    return 0.5 * (y(name + "_left") + y(name + "_right"));
  };
  // The bodice's top: the shoulder line's end at the neck.
  const double neck_point_y = pair_y("neck_shoulder");
  Measurements m;
  m.height = 100 * mesh_bounds(body.mesh).sizes().y();
  m.bust = std::max(girth("bust"), l.girths_cm.contains("chest") ? girth("chest") : 0.0);
  m.waist = girth("waist");
  m.hip = girth("hips");
  m.neck = girth("neck");
  // A dress form has no arms to measure: the standard block's upper arm,
  // graded with the bust (load_body warns).
  m.upper_arm = l.girths_cm.contains("upper_arm")
                    ? girth("upper_arm")
                    : Measurements{}.upper_arm * m.bust / Measurements{}.bust;
  m.waist_to_hip = y("waist") - y("hips");
  m.waist_to_knee = y("waist") - pair_y("knee");
  // A tape over the back, not the straight distance: the back of a bodice
  // goes round the shoulder blades.
  m.shoulder_width = girth("across_back");
  m.shoulder_slope = std::clamp(neck_point_y - pair_y("shoulder"), 1.0, 8.0);
  // At least the standard block's: a body whose armpit landmark sits high
  // (where arm and torso part) would get an armhole no sleeve fits.
  m.armhole_depth = std::max(neck_point_y - pair_y("armpit") + 2, Measurements{}.armhole_depth);
  m.waist_length = neck_point_y - y("waist");
  return m;
}

}  // namespace toile
