#pragma once
// Garments as 2D pattern pieces (docs/paper.md §3.1–3.3): pieces with outlines
// in centimetres, named edges, seams between edge spans, constraint points
// bound to body landmarks, and where each piece starts around the body.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace toile {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

enum class PieceSide { kFront, kBack };

/// A span of a piece's outline: from outline vertex `from` forward (in
/// outline order, wrapping past the last vertex) to vertex `to`. from == to
/// is the whole outline starting and ending there.
struct OutlineSpan {
  int from = 0, to = 0;
  friend bool operator==(const OutlineSpan&, const OutlineSpan&) = default;
};

struct NamedEdge {
  std::string name;
  OutlineSpan span;
  friend bool operator==(const NamedEdge&, const NamedEdge&) = default;
};

/// Where a piece starts around the body before sewing: next to a landmark,
/// on the body's front or back, shifted by an offset (cm, body frame: x to
/// the body's left, y up, z forward), and optionally wrapped around a
/// vertical cylinder of the given radius (cm) so it starts curved.
struct Arrangement {
  std::string landmark;
  PieceSide side = PieceSide::kFront;
  Vec3 offset_cm = Vec3::Zero();
  double wrap_radius_cm = 0.0;  ///< 0: flat
  friend bool operator==(const Arrangement&, const Arrangement&) = default;
};

/// The kinds of notch a pattern maker cuts: a plain slit (DXF-AAMA layer 4)
/// or, as ASTM D6673 adds on layers 80–83, a T, castle, check or U notch.
enum class NotchKind { kSlit, kT, kCastle, kCheck, kU };

/// A notch: a short cut into the seam allowance where pieces must meet.
struct Notch {
  Vec2 at_cm = Vec2::Zero();  ///< on (or at) the outline
  double angle_deg = 0.0;     ///< the cut's direction, degrees counter-clockwise from +x
  NotchKind kind = NotchKind::kSlit;
  double depth_cm = 0.0, width_cm = 0.0;  ///< 0: not given
  friend bool operator==(const Notch&, const Notch&) = default;
};

struct Piece {
  std::string name;
  /// Closed polygon in cm, counter-clockwise seen from the piece's right
  /// (outer) side; curved edges are flattened to polylines.
  std::vector<Vec2> outline;
  PieceSide side = PieceSide::kFront;
  double grain_deg = 0.0;  ///< grain (warp) direction, degrees from the piece's +y axis
  std::vector<NamedEdge> edges;
  std::optional<Arrangement> arrangement;
  /// A 3D placement given by the source format (GarmentCode: translation in
  /// cm, XYZ Euler rotation in degrees), kept so the piece can start where
  /// its author put it.
  std::optional<Vec3> translation_cm, rotation_deg;
  // What a pattern maker's file carries besides the outline (DXF-AAMA:
  // docs/formats/dxf-aama.md); the drape does not use them.
  std::vector<Notch> notches;
  std::vector<std::vector<Vec2>> internal_lines;  ///< open polylines drawn on the piece (cm)
  std::vector<Vec2> drill_holes;                  ///< cm
  /// The cut line, when the outline is the sew line inside it (the seam
  /// allowance between them); empty when the outline is cut as it is.
  std::vector<Vec2> cut_outline;
  int quantity = 1;           ///< pieces cut as drawn
  int quantity_mirrored = 0;  ///< pieces cut face down (the other side's piece)
  std::string material;       ///< the fabric the piece is cut from, as its file names it
  friend bool operator==(const Piece&, const Piece&) = default;
};

/// Every point a piece carries besides its outline (its cut line, notches,
/// internal lines, drill holes) moved by `to` (cm to cm), so they go where
/// the outline goes.
template <class Map>
void map_marks(Piece& p, Map&& to) {
  for (Vec2& v : p.cut_outline) v = to(v);
  for (Notch& n : p.notches) n.at_cm = to(n.at_cm);
  for (auto& line : p.internal_lines) {
    for (Vec2& v : line) v = to(v);
  }
  for (Vec2& v : p.drill_holes) v = to(v);
}

/// Where the piece's own 3D placement puts an outline point (cm): the
/// rotation (GarmentCode's XYZ Euler angles: extrinsic x, then y, then z, as
/// scipy's from_euler("xyz")) applied to (p, 0), then the translation.
/// Nothing when the piece has no translation.
std::optional<Vec3> own_position_cm(const Piece& piece, const Vec2& p);

/// One side of a seam: a span of a piece's outline.
struct SeamSide {
  std::string piece;
  OutlineSpan span;
  friend bool operator==(const SeamSide&, const SeamSide&) = default;
};

/// Sews side a to side b. By default a's start meets b's end (the two pieces
/// face each other, as their outlines run opposite ways along a seam);
/// `same_direction` makes a's start meet b's start.
struct Seam {
  std::string name;
  SeamSide a, b;
  bool same_direction = false;
  friend bool operator==(const Seam&, const Seam&) = default;
};

/// A piece point held in the local frame of the body near a landmark.
struct ConstraintPoint {
  std::string piece;
  Vec2 point_cm = Vec2::Zero();
  std::string landmark;
  friend bool operator==(const ConstraintPoint&, const ConstraintPoint&) = default;
};

struct Garment {
  std::string name;
  std::vector<Piece> pieces;
  std::vector<Seam> seams;
  std::vector<ConstraintPoint> constraints;
  std::string fabric;  ///< fabric preset or catalog name; empty: the default
  /// The body the pieces' own 3D placement was made for: the name of a body
  /// a pattern dataset places on ("garmentcode", "garment_pattern_generator";
  /// drape/reference_bodies.hpp), carried from it onto the body being
  /// dressed; empty when the placement is in the dressed body's own frame.
  std::string placed_for;
  /// The size this garment is cut in (a pattern file with graded sizes
  /// holds one garment per size); empty when unsized.
  std::string size;

  const Piece* find_piece(const std::string& name) const;
  friend bool operator==(const Garment&, const Garment&) = default;
};

/// What a pattern file holds: one or more garments.
struct Pattern {
  std::vector<Garment> garments;
  friend bool operator==(const Pattern&, const Pattern&) = default;
};

/// The paper's grid piece design (§3.1): an outline drawn by selecting grid
/// points (column i, row j) in turn on a grid of `spacing_cm`; each selected
/// point becomes an outline vertex at (i·spacing, j·spacing) cm and each
/// stretch between two selections an edge named "e0", "e1", …. A clockwise
/// selection is reversed so the outline runs counter-clockwise. Throws
/// InputError for fewer than 3 distinct points or a spacing outside
/// (0, 100] cm.
Piece grid_piece(const std::string& name, double spacing_cm,
                 const std::vector<std::array<int, 2>>& selected);

/// Edges e1, e2, … between consecutive corners (outline vertex indices, in
/// any order, repeats ignored), the last back round to the first; none for
/// fewer than two corners.
std::vector<NamedEdge> edges_between(std::vector<int> corners);

/// The outline points of a span, in order, both ends included.
std::vector<Vec2> span_points(const Piece& piece, OutlineSpan span);

/// Length of a span along the outline (cm).
double span_length(const Piece& piece, OutlineSpan span);

/// Signed area of an outline (cm², positive counter-clockwise).
double outline_area(const std::vector<Vec2>& outline);

/// A dart: a seam sewing two spans of one piece that meet at a vertex, its
/// apex, so that sewn the wedge between them closes.
struct Dart {
  std::vector<Vec2> leg_a, leg_b;  ///< each leg's points from the apex outward (cm)
  const Vec2& apex() const { return leg_a.front(); }
  /// The wedge's outline: out along leg a, back along leg b.
  std::vector<Vec2> wedge() const;
  /// The rotation about the apex (radians, counter-clockwise positive) that
  /// lays leg b's far end onto leg a's direction: the dart closed.
  double closing_angle() const;
};

/// The seam as a dart when its sides are spans of one piece sharing one end
/// vertex (as the two legs of a waist dart meet at its point); nothing for
/// any other seam.
std::optional<Dart> dart_of(const Piece& piece, const Seam& seam);

/// The wedges of a piece's darts as a grid of some spacing meshes them: cut
/// from where a wedge is 1.5 spacings wide to its base, and bridged nearer
/// its apex, where the grid cannot give each leg its own particles (the mesh
/// is continuous there and closes the dart by its springs' rest lengths:
/// close_darts_across_the_mesh, src/toile/sim/garment_cloth.cpp).
struct DartWedges {
  std::vector<std::vector<Vec2>> cut, bridged;
};
DartWedges dart_wedges(const Garment& garment, const Piece& piece, double grid_cm);

/// A gather sews a longer edge onto a shorter one; no garment gathers more
/// than this (longer over shorter): a seam beyond it joins the wrong edges.
inline constexpr double kMaxGatherRatio = 4.0;
/// Sides differing by more than this ratio are a gather (or ease), not a
/// seam of equal sides that the discretisation makes a little unequal.
inline constexpr double kGatherThreshold = 1.05;

/// A seam's two span lengths and their difference.
struct SeamCheck {
  double length_a_cm, length_b_cm;
  double mismatch_cm() const { return std::abs(length_a_cm - length_b_cm); }
  /// The longer side over the shorter (infinite when one side has no length).
  double gather_ratio() const {
    const double shorter = std::min(length_a_cm, length_b_cm);
    return shorter > 0 ? std::max(length_a_cm, length_b_cm) / shorter
                       : std::numeric_limits<double>::infinity();
  }
  bool gathered() const { return gather_ratio() > kGatherThreshold; }
  /// Sides differing more than any gather: the drape refuses the seam.
  bool beyond_gather() const { return gather_ratio() > kMaxGatherRatio; }
};
SeamCheck check_seam(const Garment& garment, const Seam& seam);

/// Checks a garment: at least one piece; every outline has ≥ 3 finite points
/// and positive area; piece names are unique; every seam and constraint names
/// an existing piece and vertices within its outline; seam spans differ in
/// length by at most `tolerance_cm` (so a reversed or wrong seam shows).
/// Throws InputError naming the garment, the piece or the seam.
void validate_garment(const Garment& garment, double tolerance_cm = 1.0);

/// validate_garment() for every garment a file holds, seam lengths left to
/// check_seam() (a seam may gather a longer side onto a shorter one); the
/// error names `file` first.
void validate_garments(const std::vector<Garment>& garments, const std::string& file);

// ---- curved edges ------------------------------------------------------------

/// Points of a quadratic Bézier from p0 to p2 with control c, flattened so
/// that no chord strays more than `tolerance_cm` from the curve; p0 is not
/// included, p2 is.
std::vector<Vec2> flatten_quadratic(const Vec2& p0, const Vec2& c, const Vec2& p2,
                                    double tolerance_cm);
/// The same for a cubic Bézier with controls c1, c2.
std::vector<Vec2> flatten_cubic(const Vec2& p0, const Vec2& c1, const Vec2& c2, const Vec2& p3,
                                double tolerance_cm);
/// The same for a circular arc from p0 to p1 of the given radius, with SVG's
/// large-arc and sweep flags (sweep: counter-clockwise in a y-up frame).
std::vector<Vec2> flatten_arc(const Vec2& p0, const Vec2& p1, double radius, bool large_arc,
                              bool sweep, double tolerance_cm);

/// The default flattening tolerance for curved edges (cm).
inline constexpr double kCurveToleranceCm = 0.05;

}  // namespace toile
