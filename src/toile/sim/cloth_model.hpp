#pragma once
// The cloth as the simulator sees it (docs/paper.md §3.1–3.3): particles with
// their place on their pattern piece, springs between them, triangles, fixed
// particles, constraint points and the seam pairs still to be sewn. The
// pattern's garments (garment_cloth()) or make_grid_cloth() build one; it
// shares SpringKind with pattern/ and nothing else.
//
// The flat pattern is the cloth's rest state: rest lengths and rest areas come
// from the pieces' uv (cm), not from the 3D positions the cloth starts in.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "toile/mesh/triangle_mesh.hpp"
#include "toile/pattern/discretize.hpp"  // SpringKind

namespace toile {

struct Spring {
  int a = 0, b = 0;          ///< particle indices
  double rest_length = 0.0;  ///< m
  /// cos² of the angle between the spring and the grain (the piece's v axis):
  /// 1 along the warp, 0 along the weft. Stored with the spring, not derived
  /// from the particles' uv, so that it survives merging pieces whose uv
  /// frames differ.
  double warp_share = 0.0;
  SpringKind kind = SpringKind::kStructural;
};

/// A triangle of the cloth surface (for areas, masses, rendering and
/// collisions): three particles, counter-clockwise in uv, each corner's uv
/// (cm) in the triangle's piece, so a particle welded from two pieces keeps
/// both pieces' uvs, and that piece's index.
struct Triangle {
  std::array<int, 3> v{};
  std::array<Eigen::Vector2d, 3> uv_cm;
  int piece = 0;
};

/// A constraint point (docs/paper.md §3.3): a particle held at a world position
/// (m) during load phases, free during unload phases.
struct ConstraintTarget {
  int particle = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// Two particles, on one piece or two, to be sewn together, and the seam
/// they belong to (an index into the garment's seams; −1 when there is no
/// garment), so that an open seam can be named.
struct SeamPair {
  int a = 0, b = 0;
  int seam = -1;
};

/// A particle sewn to a point between two particles of the other side of
/// its seam, (1 − t)·x_a + t·x_b: where a seam's sides have particles at
/// different places (one side longer, a gather or ease; or a side crossing
/// more grid lines), the particles that pair with none follow their place on
/// the other side, so the seam is closed along its whole length. Merging
/// zips them into the other side's triangles.
struct SeamSlider {
  int particle = 0;
  int a = 0, b = 0;
  double t = 0.0;
  int seam = -1;  ///< the seam it belongs to, as SeamPair::seam
  /// Pulled there while sewing; false: it only says where the particle lies
  /// along the other side (the other side's particles slide along its own),
  /// for merging.
  bool pulls = true;
};

/// Where a slider's particle should be (m).
inline Eigen::Vector3d slider_target(const std::vector<Eigen::Vector3d>& positions,
                                     const SeamSlider& s) {
  return (1.0 - s.t) * positions[static_cast<std::size_t>(s.a)] +
         s.t * positions[static_cast<std::size_t>(s.b)];
}

struct ClothModel {
  std::vector<Eigen::Vector3d> positions;  ///< where each particle starts (m, world, y up)
  /// Each particle's point on its piece (cm, piece-local, v along the grain).
  /// A particle welded from two pieces keeps the first one's; the triangles
  /// keep every piece's.
  std::vector<Eigen::Vector2d> uv_cm;
  std::vector<int> piece;  ///< each particle's piece index
  std::vector<Spring> springs;
  std::vector<Triangle> triangles;
  std::vector<int> fixed;                     ///< particles that never move
  std::vector<ConstraintTarget> constraints;  ///< held only in load phases
  std::vector<SeamPair> seams;                ///< pairs still to be sewn
  std::vector<SeamSlider> sliders;            ///< seam particles sewn between two others

  int particle_count() const { return static_cast<int>(positions.size()); }
};

/// The spring of `kind` between particles a and b of one piece, its rest
/// length (m) and warp share taken from their uv; a seam spring gets rest
/// length 0. The indices must be valid.
Spring make_spring(const ClothModel& model, int a, int b, SpringKind kind);

/// The triangle over particles v0, v1, v2 with the particles' uv, on v0's
/// piece.
Triangle make_triangle(const ClothModel& model, int v0, int v1, int v2);

/// Rest area of a triangle (m², positive when counter-clockwise in uv).
double rest_area(const Triangle& triangle);

/// Each particle's share of the rest area (m²): one third of the rest area of
/// every triangle it is a corner of.
std::vector<double> particle_areas(const ClothModel& model);

/// The cloth's triangles as a mesh of its particles (one vertex per
/// particle, so pieces welded at a seam share their vertices there).
TriangleMesh cloth_surface(const ClothModel& model);

/// Checks a model before it is simulated: per-particle arrays of one size,
/// every index in range, finite values, no spring or triangle that repeats a
/// particle, rest lengths ≥ 0 (> 0 except for seam springs), warp shares in
/// [0, 1], triangles of positive rest area, every particle that is not
/// fixed in at least one triangle (so it has mass), and sliders whose t is
/// in [0, 1] and whose particle is not one of its two. Throws InputError
/// naming the first problem found.
void validate_cloth_model(const ClothModel& model);

}  // namespace toile
