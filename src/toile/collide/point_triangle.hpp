#pragma once
// Point–triangle geometry for the body collider: Provot's continuous
// point–plane test (Provot 1997, "Collision and self-collision handling in
// cloth model dedicated to design garments"; docs/paper.md §4.1, Eq. 7–9), the
// inside test that follows it, and the closest point on a triangle (Ericson,
// "Real-Time Collision Detection", 2005, §5.1.5) with the feature it lies on,
// which the signed distance needs to pick its pseudonormal.

#include <optional>

#include <Eigen/Core>

namespace toile {

/// When a point moving as P(t) = P0 + t·V, t ∈ [0, 1] (Eq. 7; V is the
/// displacement over the substep, m) lies in the plane through `a` with
/// normal `n` (any length): coplanarity (P(t) − A)·N = 0 (Eq. 8) gives
/// t = ((A·N) − (P0·N)) / (V·N) (Eq. 9). Motion in either direction counts.
/// Returns nothing when t is outside [0, 1], or when the motion is parallel
/// to the plane within `parallel_tolerance`: |V·N| ≤ parallel_tolerance·|V|·|N|
/// (then Eq. 9 would divide by ~0; a point sliding along the plane is left
/// to the proximity test). A zero V or N is parallel.
std::optional<double> plane_crossing_time(const Eigen::Vector3d& p0, const Eigen::Vector3d& v,
                                          const Eigen::Vector3d& a, const Eigen::Vector3d& n,
                                          double parallel_tolerance = 1e-9);

/// Barycentric coordinates (u, v, w) of `p` projected into the plane of the
/// triangle abc, p ≈ u·a + v·b + w·c (Ericson §3.4). Nothing for a
/// degenerate triangle (area below 1e-14 of its squared longest edge).
std::optional<Eigen::Vector3d> barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Whether `p`, projected into the plane of abc, lies in the triangle: every
/// barycentric coordinate ≥ −tolerance (dimensionless; the default lets a
/// point crossing exactly on an edge hit both triangles that share it, so
/// none slips through the seam between them). False for a degenerate triangle.
bool inside_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     const Eigen::Vector3d& c, double tolerance = 1e-7);

/// The part of a triangle a closest point lies on.
enum class TriangleFeature { kFace, kVertexA, kVertexB, kVertexC, kEdgeAB, kEdgeBC, kEdgeCA };

struct ClosestPoint {
  Eigen::Vector3d point;  ///< m
  TriangleFeature feature = TriangleFeature::kFace;
};

/// The point of the triangle abc nearest `p` and the feature (face, edge,
/// vertex) it lies on: Ericson §5.1.5's Voronoi-region walk, which needs no
/// division except in the region found, and a degenerate triangle's face
/// region falls back to its nearest edge.
ClosestPoint closest_point_and_feature(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// The point of the triangle abc nearest `p` (m).
inline Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                                 const Eigen::Vector3d& b,
                                                 const Eigen::Vector3d& c) {
  return closest_point_and_feature(p, a, b, c).point;
}

}  // namespace toile
