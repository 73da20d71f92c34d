#pragma once
// The edges automatic sewing compares (auto_sew.cpp, auto_sew_edges.cpp):
// internal to the pattern module.

#include <complex>
#include <string>
#include <vector>

#include "toile/pattern/auto_sew.hpp"

namespace toile::auto_sew_detail {

using Complex = std::complex<double>;

/// Shorter edges (cm) are corners' slivers (between two darts), not seams
/// of their own; a band sewn along an opening goes past them.
inline constexpr double kMinEdgeCm = 2.0;

struct Edge {
  int piece = 0;
  NamedEdge edge;
  std::vector<Complex> samples;
  double length = 0;
  std::vector<double> notches;  ///< where along the edge (0–1)
  Complex up;                   ///< the piece's grain, turned to point up
  bool hem = false;             ///< a free edge: the piece's bottom, across the grain
  bool sleeve = false, leg = false, band = false;  ///< the piece's role (piece_role)
  bool beside_hem = false;                         ///< starts or ends where the piece's hem does
  bool short_end = false;  ///< under 30% of its piece's longest edge (a band's end)
  /// The side of the body it lies on: +1 the left, −1 the right, 0 either:
  /// a sleeve's by its name; another piece's edge by where it lies across
  /// the piece (seen from outside, a front's +x is the body's left, a back's
  /// its right), when clear of the middle; 0 for a band, which goes round.
  int body_side = 0;
};

std::vector<double> arc_lengths(const std::vector<Vec2>& outline);
Vec2 point_at(const std::vector<Vec2>& outline, const std::vector<double>& s, double at);

/// An edge of piece `piece_index` of the garment, described for comparison.
Edge make_edge(const Garment& g, int piece_index, const NamedEdge& e);
/// "piece.edge".
std::string edge_name(const Garment& g, const Edge& e);
/// Whether a pattern maker could sew these two edges together at all.
bool may_sew(const Edge& e, const Edge& f);
/// The two edges as a seam (e's start meeting f's end), with its confidence;
/// 0 where they cannot be one.
SeamProposal propose(const Garment& g, const Edge& e, const Edge& f);
/// How nearly an edge's chord runs with its piece's grain: cos² of the angle.
double along_grain(const Edge& e);
/// Two pieces cut as a pair, a right and a left one.
bool twins(const Piece& a, const Piece& b);
/// The turn (degrees) from the end of edge `in` into edge `out` where they meet.
double turn_between(const Edge& in, const Edge& out);
/// An outline with points added so that no segment is longer than `step` cm.
std::vector<Vec2> densified(const std::vector<Vec2>& outline, double step);

}  // namespace toile::auto_sew_detail
