#pragma once
// Edits of a garment's pieces in the pattern workspace, GUI-free: move,
// mirror and duplicate a piece, reverse a seam, and the seam list's text
// with its length check. Edits keep seams, edges and constraint points
// pointing at the same outline stretches.

#include <string>
#include <vector>

#include "toile/pattern/garment.hpp"

namespace toile::studio {

/// Moves piece `index` by `delta_cm` on the board (its outline, pins with
/// it); a piece with its own 3D placement keeps it (its translation takes
/// the move back), so moving pieces about is layout only.
void move_piece(Garment& garment, int index, const Vec2& delta_cm);

/// Mirrors piece `index` left to right about its bounding box's centre. The
/// outline is reversed to stay counter-clockwise, so its edges, the seams
/// on it (their direction flipped) and its pins are renumbered to match.
void mirror_piece(Garment& garment, int index);

/// Appends a copy of piece `index` named "<name>_copy" (numbered when
/// taken), placed to its right; seams are not copied. Returns its index.
int duplicate_piece(Garment& garment, int index);

/// The board's rows: front pieces, back pieces, then sleeves, bands and
/// small pieces (under a fifth of the largest's area).
enum class PatternRow { kFront, kBack, kOthers };
PatternRow pattern_row(const Garment& garment, const Piece& piece);

/// When any two pieces' boxes overlap on the board (a sample's front and
/// back are drafted on one spot, a GarmentCode panel's outline is round its
/// own origin), lays every piece out side by side, `gap_cm` apart, without
/// overlaps: one row per PatternRow, from the top down, each in the order
/// the pieces lie round the body. A board without overlaps (a layout the
/// user made and saved) is kept as it is. 3D placements are kept
/// (move_piece).
void lay_out_pieces(Garment& garment, double gap_cm = 8.0);

/// Removes piece `index` with its seams and pins.
void remove_piece(Garment& garment, int index);

/// The name "<base>_N" with the smallest N ≥ 1 no piece has.
std::string unused_piece_name(const Garment& garment, const std::string& base);

/// `name` as the pattern files take a piece name (one token, no '#', not
/// a number): spaces and '#' become '_', a number gets a "piece_" prefix.
std::string piece_name(const std::string& name);

/// A piece of free points (cm), as grid_piece makes one of grid points:
/// repeated points dropped, counter-clockwise, an edge "e0", "e1", … per
/// stretch between two points. InputError for fewer than 3 distinct points
/// or no area.
Piece free_piece(const std::string& name, const std::vector<Vec2>& points_cm);

/// Bends the segment of piece `index` from outline vertex `segment` to the
/// next into a quadratic Bézier that passes through `through_cm` halfway
/// (t = ½: its control point is 2·through − (start + end)/2), flattened as
/// the core flattens curved edges (flatten_quadratic within `tolerance_cm`).
/// The points replace the straight segment; edges, seam spans and pins
/// keep pointing at the same stretches of outline (a span over the segment
/// takes its new points). Returns how many points were inserted.
int bend_segment(Garment& garment, int index, int segment, const Vec2& through_cm,
                 double tolerance_cm = kCurveToleranceCm);

/// The control point of the quadratic through `through` halfway from `a` to `b`.
Vec2 quadratic_control(const Vec2& a, const Vec2& b, const Vec2& through);

/// Seams whose sides differ by more than this (cm) are eased or gathered
/// (validate_garment's default tolerance).
inline constexpr double kSeamMismatchCm = 1.0;

/// How a seam's sides meet, as the seam list and the board say it: "" when
/// they match; "eased 1.2 cm" when they differ by more than kSeamMismatchCm
/// at a ratio a seam takes as ease; "gathered 1.30:1" up to kMaxGatherRatio;
/// and, refused by the drape, "⚠ 5.2:1, more than any gather (4:1)".
std::string seam_fit(const SeamCheck& check);

}  // namespace toile::studio
