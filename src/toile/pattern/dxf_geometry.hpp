#pragma once
// The geometry a pattern piece read from CAD needs (dxf_aama.cpp): a
// boundary chained from the segments a CAD system writes, a half piece
// unfolded about its mirror line, and edges between turn points.

#include <string>
#include <vector>

#include "toile/pattern/garment.hpp"

namespace toile {

/// Boundary segments join, and a boundary closes, within this (cm).
inline constexpr double kJoinCm = 0.05;

struct Polyline {
  std::vector<Vec2> points;  ///< cm
  bool closed = false;
};

/// Segments joined end to end into one closed loop (cm), either way round
/// (within kJoinCm); the largest, when several closed polylines are given,
/// and the others noted in `notes`. `what` ("boundary", "sew line") and
/// `where` (file, line, block) name it in messages. Throws InputError when
/// there is no segment, the chain does not close, or it has fewer than
/// three points.
std::vector<Vec2> chain_loop(std::vector<Polyline> segments, const std::string& what,
                             const std::string& where, std::vector<std::string>& notes);

/// The distance from p to the line through a and b (a ≠ b).
double distance_to_line(const Vec2& p, const Vec2& a, const Vec2& b);

/// A half piece unfolded about its mirror (fold) line a–b: the outline off
/// the line, then its reflection back; notches (angles mirrored), drill
/// holes, internal lines and `turn_points` reflected too. False, leaving
/// the piece as it was, when the line does not run along one stretch of
/// the outline.
bool unfold(Piece& p, std::vector<Vec2>& turn_points, const Vec2& a, const Vec2& b);

/// Edges e1, e2, … between the outline vertices within kJoinCm of turn
/// points, in outline order; none for fewer than two.
std::vector<NamedEdge> edges_at(const std::vector<Vec2>& outline,
                                const std::vector<Vec2>& turn_points);

}  // namespace toile
