#pragma once
// Cloth–cloth contact: the cloth's particles against its own triangles, so
// that a fold, a hood hanging on a back or a gathered skirt does not pass
// through itself (docs/algorithms.md, "Self-collision").
//
// Each substep, every particle closer than the thickness to a triangle's
// face is pushed out along the triangle's normal to the thickness, on the
// side it came from, the push shared between the particle and the
// triangle's corners by their inverse masses and barycentric weights
// (Müller et al. 2007, "Position based dynamics", §4.4, the point–triangle
// constraint), with positional Coulomb friction between the two layers.
// The side is remembered per pair while the particle is over the face, and
// taken anew while it is beside the face (where it can move from one side of
// the plane to the other without crossing the triangle) and when the list
// is built again, from the positions at the start of the substep: a
// particle that crosses a face within a substep, however deep, comes back.
// Edges crossing edges are not tested.
//
// Broad phase: a Verlet list (Verlet 1967). The pairs nearer than the
// thickness plus a margin are found once, over a spatially hashed grid of
// the triangles' bounds, and kept while no particle has moved half the
// margin from where they were found: until then no other pair can have
// come within the thickness.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace toile {

/// Triangles by the cells of a uniform grid their boxes overlap, the cells
/// hashed into a table (Teschner et al. 2003, "Optimized spatial hashing
/// for collision detection of deformable objects"): a counting sort into
/// one array, its buffers kept from build to build.
class TriangleHash {
 public:
  /// Hashes each triangle by its box grown by `grow` (m) into cells as
  /// wide as the grown boxes are on average.
  void build(std::span<const Eigen::Vector3d> x, std::span<const std::array<int, 3>> triangles,
             double grow);
  /// The triangles hashed with the cell of `p`: every triangle whose grown
  /// box holds p, and others whose cells share its slot in the table.
  std::span<const int> near(const Eigen::Vector3d& p) const;

 private:
  int coord(double v) const;

  double cell_ = 1.0;
  std::vector<std::pair<std::uint64_t, int>> entries_;              // (slot, triangle)
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> boxes_;  // grown, per triangle
  std::vector<std::size_t> start_;  // members_ of slot s: [start_[s], start_[s+1])
  std::vector<int> members_;
};

/// Garments worn one over another, as one cloth: each particle's layer (0
/// the innermost) and each triangle's outward sign (+1 when its normal,
/// (b − a) × (c − a), faces away from the body). Between two layers the
/// side is not remembered but prescribed: a particle stays on the outer
/// side of a lower layer's triangles and on the inner side of a higher
/// layer's, so that a crossing between layers is undone rather than kept
/// (the "layer" order of commercial tools).
struct SelfCollisionLayers {
  std::vector<int> particle_layer;   ///< per particle; empty: one layer
  std::vector<signed char> outward;  ///< per triangle
  bool within_layers = true;         ///< false: only contacts between layers (sewing)
};

class SelfCollider {
 public:
  /// `triangles` over particles 0 … particle_count − 1. `same_point[i]` is a
  /// label of particle i shared by the particles that are, or are being sewn
  /// into, one point (a seam pair, a slider and its two), a label in
  /// [0, particle_count). A particle is never tested against a triangle with
  /// a corner of its label, and against one with a corner of a label it
  /// shares a triangle with only once it is well inside the face (a fold). `thickness` (m,
  /// > 0): the distance two layers keep; `friction`: Coulomb, between
  /// layers. Throws InputError for indices out of range or a bad thickness.
  SelfCollider(std::vector<std::array<int, 3>> triangles, std::vector<int> same_point,
               double thickness, double friction);

  /// One substep's contact: moves `predicted` (m) so that no particle is
  /// within the thickness of a triangle's face on the side it came from;
  /// `previous` are the positions at the start of the substep (for
  /// friction); particles of inverse mass 0 do not move.
  void resolve(std::span<const Eigen::Vector3d> previous, std::span<Eigen::Vector3d> predicted,
               std::span<const double> inverse_masses);

  /// Particles left free of the self-collision (1 per particle; empty:
  /// none): a pair is skipped while its particle or a corner of its
  /// triangle is free. For a cloth that already passes through itself
  /// there: held, it would stay through itself.
  void set_free(std::vector<char> free);

  /// The layers (SelfCollisionLayers); a triangle's layer is its first
  /// corner's. Free particles (set_free) stay held between layers.
  void set_layers(SelfCollisionLayers layers);

 private:
  struct Pair {
    int particle;
    int triangle;
    signed char side;  // +1: on the side the triangle's normal points to
    bool neighbour;    // a corner of the triangle shares a triangle with the particle
    bool prescribed;   // between layers: the side is the layers' order
  };
  enum class Nearness { kApart, kNeighbour, kCorner };

  void build_pairs(std::span<const Eigen::Vector3d> positions,
                   std::span<const Eigen::Vector3d> predicted);
  static bool pair_order(const Pair& l, const Pair& r);
  void find_pairs(std::span<const Eigen::Vector3d> x, int particle, std::vector<Pair>& out) const;
  bool list_is_stale(std::span<const Eigen::Vector3d> positions) const;
  Nearness nearness(int particle, const std::array<int, 3>& triangle) const;

  std::vector<std::array<int, 3>> triangles_;
  std::vector<int> same_point_;
  // The labels each label shares a triangle with, sorted: labels
  // neighbours_[neighbour_start_[l] … neighbour_start_[l + 1]).
  std::vector<std::size_t> neighbour_start_;
  std::vector<int> neighbours_;
  double thickness_, friction_, margin_;
  double list_margin_ = 0.0;  // the current list's: margin_ and twice its substep's largest move
  TriangleHash hash_;
  std::vector<Pair> pairs_;  // sorted by particle, then triangle
  std::vector<char> free_;
  SelfCollisionLayers layers_;
  std::vector<Eigen::Vector3d> listed_at_;  // positions when pairs_ was built
};

}  // namespace toile
