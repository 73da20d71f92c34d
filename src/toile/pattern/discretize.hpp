#pragma once
// The paper's discretisation of a 2D piece into a mass-spring cloth
// (docs/paper.md §3.1): mass points are the grid points inside the outline
// (even-odd test) plus the outline's crossings with grid lines; each crossing
// is associated with its nearest grid point, and that grid point is replaced
// by the nearest of its associated crossings, which then represents them.
// Springs join grid neighbours; triangles come from the grid cells.

#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "toile/pattern/garment.hpp"

namespace toile {

/// The springs of a mass-spring cloth (shared with sim/): structural between
/// grid neighbours, shear on cell diagonals, bending two apart, and seam
/// springs (rest length 0) while pieces are sewn.
enum class SpringKind : std::uint8_t { kStructural, kShear, kBending, kSeam };

/// Grid nodes that carry a particle: grid column i, row j (node at
/// (i·h, j·h) in the piece's cm frame) → its position (cm) and, for nodes
/// on the outline, the outline parameter (cm of arc length from vertex 0).
struct GridNode {
  Vec2 position = Vec2::Zero();
  double dz_cm = 0.0;           ///< initial offset out of the piece's plane (.cloth corrections)
  double outline_param = -1.0;  ///< < 0 for nodes inside the piece
  bool corner = false;          ///< placed on an outline vertex
};
using GridNodes = std::map<std::pair<int, int>, GridNode>;  ///< key (i, j)

/// A discretised piece: particles, springs and triangles over the grid.
struct PieceMesh {
  double grid_cm = 1.0;
  std::vector<Vec2> positions;           ///< cm, in the piece's frame (also its UVs)
  std::vector<double> dz_cm;             ///< initial out-of-plane offsets
  std::vector<std::array<int, 2>> grid;  ///< (i, j) of each particle's node
  std::vector<double> outline_param;     ///< per particle, < 0 inside
  struct Spring {
    int a, b;
    SpringKind kind;
  };
  std::vector<Spring> springs;
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise
  std::vector<int> boundary;                  ///< particles on the mesh boundary, in loop order
};

/// The most grid points a piece's bounds may cover (4 million: 4 × 4 m at
/// 2 mm); more is refused with an InputError naming the piece.
inline constexpr double kMaxGridPoints = 4e6;

/// The paper's nodes of a piece at grid spacing `grid_cm`: inside grid
/// points, and grid points replaced by their nearest associated crossing of
/// the outline with a grid line. Extension: the outline's corners —
/// the ends of its named edges, where seams start and stop, and vertices
/// where it turns by more than 10° between segments of at least half a grid
/// spacing (every vertex, for a piece without named edges) — compete with
/// the crossings and win, so they stay particles, a named edge's end over
/// another corner; the many vertices of flattened curves do not.
/// Throws InputError when the piece's bounds cover more than kMaxGridPoints.
GridNodes discretize_nodes(const Piece& piece, double grid_cm);

/// Particles, springs and triangles over a set of nodes: structural springs
/// between 4-neighbours, shear springs on diagonals, bending springs two
/// apart (with the middle node present); triangles from every cell with 3 or
/// 4 nodes (4: split along the shorter diagonal), dropping any with less than
/// 1% of a half cell of area or turned over. With `outline`, springs and
/// triangles whose midpoint lies outside it by more than a quarter of the
/// spacing are left out (so notches are not bridged), but for triangles
/// centred in one of `wedges.bridged`; a spring or triangle reaching into
/// one of `wedges.cut` (more than a twentieth of the spacing inside it, at
/// a triangle's centre or a quarter, half or three quarters along an edge)
/// too, so a dart narrower than the slack is still cut. Particles in no
/// triangle are dropped.
PieceMesh build_piece_mesh(const GridNodes& nodes, double grid_cm,
                           const std::vector<Vec2>* outline = nullptr,
                           const DartWedges& wedges = {});

/// discretize_nodes() then build_piece_mesh(), with the darts' wedges
/// (dart_wedges).
PieceMesh discretize_piece(const Piece& piece, double grid_cm, const DartWedges& wedges = {});

/// The particles on a span of the piece's outline, ordered from the span's
/// start to its end (by outline parameter), both ends included where the
/// mesh has particles there.
std::vector<int> span_particles(const PieceMesh& mesh, const Piece& piece, OutlineSpan span);

/// Pairs the particles of two sewn sides by normalised arc length (each
/// particle's share of its side's length), in the seam's direction: a
/// particle and its nearest partner on the other side are paired when each
/// is the other's nearest, so no particle is sewn to two, and their shares
/// differ by under 0.3 of the sides' typical particle spacing, so a longer
/// side's surplus is spread along the seam rather than packed into one spot.
/// Both ends always pair. Returns (particle of a, particle of b).
std::vector<std::pair<int, int>> pair_seam(const PieceMesh& mesh_a, const std::vector<int>& side_a,
                                           const PieceMesh& mesh_b, const std::vector<int>& side_b,
                                           bool same_direction);

/// A particle of one side of a seam that pairs with none of the other's —
/// its side is longer (a gather, or ease), or crosses more grid lines — sewn
/// instead to its place on the other side: the point at t (0–1) between that
/// side's consecutive particles `from` and `to`. Its place keeps its share
/// of the seam's length between the pairs on either side of it, so the
/// gathered side spreads evenly along the shorter one.
struct SeamSlide {
  bool on_side_a = false;  ///< the particle is of side a (and slides along b)
  int particle = 0;
  int from = 0, to = 0;
  double t = 0.0;
  /// Whether sewing pulls it there: between two consecutive pairs, the side
  /// with more particles slides along the other, whose particles are then
  /// the seam's line (sliding both ways would tie each side to the other);
  /// the other side's slides only say where its particles lie along the
  /// first, so that merging can join both sides at every particle.
  bool pulls = true;
};

/// The slides of every particle that `pairs` (from pair_seam of the same
/// sides) leaves out, on both sides.
std::vector<SeamSlide> slide_unpaired(const PieceMesh& mesh_a, const std::vector<int>& side_a,
                                      const PieceMesh& mesh_b, const std::vector<int>& side_b,
                                      bool same_direction,
                                      const std::vector<std::pair<int, int>>& pairs);

/// Total area of the mesh's triangles (cm²).
double mesh_area(const PieceMesh& mesh);

}  // namespace toile
