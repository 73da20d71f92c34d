#pragma once
// Landmarks of a body: named points (neck, shoulders, bust, waist, hips,
// armpits, elbows, wrists, knees, ankles, …) and tape girths, found on any
// closed body mesh from its cross-sections, so that garments can be placed
// and constraint points bound to the body whatever its source. A side file
// can replace any of them (docs/formats/landmarks.md).

#include <filesystem>
#include <map>
#include <string>

#include <Eigen/Core>

#include "toile/mesh/triangle_mesh.hpp"

namespace toile {

struct Landmarks {
  std::map<std::string, Eigen::Vector3d> points;  ///< m, in the body's frame
  /// cm: "neck", "bust", "underbust", "waist", "hips", each the tape girth
  /// (convex hull perimeter) of the torso's cross-section at its landmark,
  /// "chest", the fullest torso section from the bust up to the armpits, and
  /// "upper_arm", the fuller arm's fullest section from armpit to elbow.
  std::map<std::string, double> girths_cm;

  /// The named point; InputError listing the names when it is missing.
  const Eigen::Vector3d& at(const std::string& name) const;
};

/// Finds the landmarks of a standing body: a closed mesh in metres, y up,
/// facing +z, arms in an A-pose or T-pose, any origin. Horizontal
/// cross-sections along the height are split into contours; the torso is
/// the contour around the body's centre line, legs and arms the others.
/// crotch: where the legs join; armpits: where an arm's contour joins the
/// torso's (the torso's width jumps); bust: the most forward torso section
/// below the armpits; waist: the narrowest between bust and crotch; hips:
/// the widest below the waist; underbust: where the front leaves the ribcage
/// under the bust; neck: the narrowest above the shoulders; shoulders: the
/// corner of the front outline between arm and shoulder slope (acromion);
/// mid-shoulders: the top of each shoulder halfway from the neck's side to
/// the shoulder point; wrists: the thinnest sections across the arm near its end, elbows 55% of
/// the way from shoulder to wrist; knees and ankles: the thinnest leg
/// sections at 25–32% and 3.5–12% of the height. Axis points ("neck",
/// "bust", "underbust", "waist", "hips", "crotch", elbows, wrists, knees,
/// ankles) are section centroids; "_front/_back/_left/_right" points lie on
/// the section's contour in the +z, −z, +x, −x directions from the centroid.
/// InputError when the mesh does not look like a standing body.
Landmarks find_landmarks(const TriangleMesh& body);

/// Replaces or adds landmarks from a JSON file {"landmarks": {"name": [x, y,
/// z], …}} (m, the body's frame). InputError naming the file and the key for
/// an unreadable file, bad JSON or a bad entry; `landmarks` is unchanged then.
void apply_landmark_overrides(Landmarks& landmarks, const std::filesystem::path& file);

}  // namespace toile
