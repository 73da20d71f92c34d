#pragma once
// Landmarks of a body: named points (neck, shoulders, bust, waist, hips,
// armpits, elbows, wrists, knees, ankles, …) and tape girths, found on any
// closed body mesh from its cross-sections (landmark_finders.hpp), so that
// garments can be placed and constraint points bound to the body whatever
// its source. A side file can give any of them, also for a body whose
// automatic detection fails (docs/formats/landmarks.md).

#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "toile/mesh/triangle_mesh.hpp"

namespace toile {

struct Landmarks {
  std::map<std::string, Eigen::Vector3d> points;  ///< m, in the body's frame
  /// cm: "neck", "bust", "underbust", "waist", "hips", each the tape girth
  /// (convex hull perimeter) of the torso's cross-section at its landmark,
  /// "chest", the fullest torso section from the bust up to the armpits,
  /// "across_back", a tape over the back between the shoulder points, and
  /// "upper_arm", the fuller arm's fullest section from armpit to elbow.
  std::map<std::string, double> girths_cm;

  /// The named point; InputError listing the names when it is missing.
  const Eigen::Vector3d& at(const std::string& name) const;
};

/// Every landmark name find_landmarks gives a body.
std::span<const std::string_view> landmark_names();

/// Finds the landmarks of a standing body: a closed mesh in metres, y up,
/// facing +z, arms apart from the torso (A-pose to T-pose), any origin.
/// Each finder of landmark_finders.hpp runs in turn on the body's sections;
/// a landmark in `given` replaces the one found, and the finders after it
/// build on it; a finder that fails is no error when `given` has all it
/// finds. Girths are measured at the landmarks' heights, given or found.
/// InputError when the mesh does not look like a standing body, or naming
/// the landmarks that could not be found, why, and that a landmark file can
/// give them.
Landmarks find_landmarks(const TriangleMesh& body, const Landmarks& given = {});

/// Reads a landmark file {"landmarks": {"name": [x, y, z], …}} (m, the
/// body's frame). InputError naming the file and the key for an unreadable
/// file, bad JSON, a bad entry or a name that is not a landmark (the names
/// are listed).
Landmarks read_landmark_file(const std::filesystem::path& file);

}  // namespace toile
