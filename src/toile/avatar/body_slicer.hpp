#pragma once
// Plane sections of a body mesh, and the body read as a stack of horizontal
// sections: what the landmark finders measure on. A section's contours are
// closed loops (a closed manifold gives closed loops); the torso is the
// contour round the body's centre line, the legs the two nearest it below
// the crotch, the arms the others.

#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "toile/mesh/triangle_mesh.hpp"

namespace toile {

/// One closed contour of a plane section, in the plane's coordinates (u, v)
/// and in 3D.
struct Contour {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector3d> points3;
  double area = 0;  ///< m², unsigned
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::Vector3d centroid3 = Eigen::Vector3d::Zero();
  double min_u = 0, max_u = 0;

  bool contains(const Eigen::Vector2d& q) const;  ///< even-odd rule
  double girth() const;                           ///< convex hull perimeter (m): a tape's
};

/// Plane sections of a mesh: each triangle the plane crosses gives a segment
/// between two crossed edges; segments chain through their shared edges
/// into closed contours.
class Slicer {
 public:
  /// Triangles are bucketed by height (every bucket they reach), so a
  /// horizontal slice visits only the triangles near its height.
  explicit Slicer(const TriangleMesh& mesh);

  /// The section at height y, in the plane coordinates (x, z).
  std::vector<Contour> horizontal(double y);

  /// The section by the plane through `origin` with `normal`, in the
  /// coordinates of its in-plane axes u, v.
  std::vector<Contour> slice(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal,
                             const Eigen::Vector3d& u, const Eigen::Vector3d& v);

 private:
  static constexpr int kBuckets = 256;
  int bucket(double y) const;
  std::vector<Contour> slice_triangles(std::span<const int> triangles,
                                       const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
                                       const Eigen::Vector3d& v);
  void link(int a, int b);

  const TriangleMesh& mesh_;
  std::vector<double> distance_;
  std::unordered_map<std::uint64_t, int> crossing_;
  std::vector<Eigen::Vector3d> points_;
  std::vector<std::array<int, 2>> links_;
  double bottom_ = 0, bucket_height_ = 1;
  std::vector<int> bucket_triangles_, all_triangles_;
  std::vector<std::size_t> bucket_start_;
};

/// Where the line through `from` along `direction` (plane coordinates)
/// leaves the contour farthest from `from`, in 3D (the plane's origin and
/// axes u, v).
Eigen::Vector3d contour_point_towards(const Contour& c, const Eigen::Vector2d& from,
                                      const Eigen::Vector2d& direction,
                                      const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
                                      const Eigen::Vector3d& v);

/// A standing body (metres, y up, facing +z) as horizontal sections along
/// its height, and its centre line: the centroid of the torso, the largest
/// section at 55% of the height (above any crotch, below any armpit, in
/// every standing pose), whatever the body's origin and however its arms
/// reach (the bounding box's middle is off by a raised hand).
class BodyScan {
 public:
  explicit BodyScan(const TriangleMesh& body);

  const TriangleMesh& mesh() const { return body_; }
  double bottom() const { return bottom_; }
  double height() const { return height_; }
  double centre_x() const { return centre_x_; }
  double centre_z() const { return centre_z_; }

  /// Levels every height / kLevels from the bottom.
  static constexpr int kLevels = 300;
  double level_y(int k) const { return bottom_ + k * height_ / kLevels; }
  int level_of(double y) const;
  int level_at_fraction(double f) const;

  std::vector<Contour> at(double y) { return slicer_.horizontal(y); }

  /// The section across the plane through `origin` with `normal`; u and v
  /// are set to its in-plane axes.
  std::vector<Contour> across(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal,
                              Eigen::Vector3d& u, Eigen::Vector3d& v);

  /// The torso at height y: the largest contour round the centre line.
  std::optional<Contour> torso(double y);
  /// The same at level k, kept for the next finder that asks.
  const std::optional<Contour>& torso_at_level(int k);
  /// The lowest level at or above y.
  int level_above(double y) const;

  /// A leg's contour below the crotch: the contour on that side (+1 the
  /// body's left, −1 its right) of the centre line nearest it, not round it
  /// (hands hang farther out).
  std::optional<Contour> leg(double y, int side);

  /// How far the contour reaches to one side of the centre line, and the
  /// point there (plane coordinates x, z).
  double reach(const Contour& contour, int side, Eigen::Vector2d* where = nullptr) const;

 private:
  const TriangleMesh& body_;
  Slicer slicer_;
  std::unordered_map<int, std::optional<Contour>> torso_levels_;
  double bottom_ = 0, height_ = 0, centre_x_ = 0, centre_z_ = 0;
};

}  // namespace toile
