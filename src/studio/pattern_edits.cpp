#include "studio/pattern_edits.hpp"

#include "toile/error.hpp"
#include "toile/pattern/piece_role.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <tuple>

#include <Eigen/Geometry>

namespace toile::studio {
namespace {

int piece_index(const Garment& g, const std::string& name) {
  for (std::size_t i = 0; i < g.pieces.size(); ++i)
    if (g.pieces[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

void move_piece(Garment& garment, int index, const Vec2& delta_cm) {
  Piece& p = garment.pieces.at(static_cast<std::size_t>(index));
  // Its own 3D placement puts outline point q at R·q + t: t − R·delta keeps
  // every point where it was in 3D.
  if (p.translation_cm)
    *p.translation_cm -= *own_position_cm(p, delta_cm) - *own_position_cm(p, Vec2::Zero());
  for (Vec2& v : p.outline) v += delta_cm;
  map_marks(p, [&](const Vec2& v) { return Vec2(v + delta_cm); });
  for (ConstraintPoint& c : garment.constraints)
    if (c.piece == p.name) c.point_cm += delta_cm;
}

void mirror_piece(Garment& garment, int index) {
  Piece& p = garment.pieces.at(static_cast<std::size_t>(index));
  const int n = static_cast<int>(p.outline.size());
  Eigen::AlignedBox2d box;
  for (const Vec2& v : p.outline) box.extend(v);
  const double cx = box.center().x();
  std::vector<Vec2> out(p.outline.rbegin(), p.outline.rend());
  for (Vec2& v : out) v.x() = 2 * cx - v.x();
  p.outline = std::move(out);
  map_marks(p, [cx](const Vec2& v) { return Vec2(2 * cx - v.x(), v.y()); });
  std::reverse(p.cut_outline.begin(), p.cut_outline.end());  // counter-clockwise again
  for (Notch& notch : p.notches) notch.angle_deg = 180.0 - notch.angle_deg;
  // Vertex i is now n − 1 − i, and a span from→to runs (n−1−to)→(n−1−from).
  const auto flip = [n](OutlineSpan s) { return OutlineSpan{n - 1 - s.to, n - 1 - s.from}; };
  for (NamedEdge& e : p.edges) e.span = flip(e.span);
  for (Seam& s : garment.seams) {
    // One side's direction is reversed: the ends it meets swap.
    bool touched = false;
    for (SeamSide* side : {&s.a, &s.b}) {
      if (side->piece != p.name) continue;
      side->span = flip(side->span);
      touched = !touched;
    }
    if (touched) s.same_direction = !s.same_direction;
  }
  for (ConstraintPoint& c : garment.constraints)
    if (c.piece == p.name) c.point_cm.x() = 2 * cx - c.point_cm.x();
  if (p.arrangement) p.arrangement->offset_cm.x() = -p.arrangement->offset_cm.x();
}

std::string unused_piece_name(const Garment& garment, const std::string& base) {
  for (int n = 1;; ++n) {
    const std::string name = base + "_" + std::to_string(n);
    if (piece_index(garment, name) < 0) return name;
  }
}

std::string piece_name(const std::string& name) {
  std::string out;
  for (const char c : name)
    out += std::isspace(static_cast<unsigned char>(c)) || c == '#' ? '_' : c;
  if (out.empty() || out.find_first_not_of("0123456789.+-eE_") == std::string::npos)
    out = "piece_" + out;
  return out;
}

int duplicate_piece(Garment& garment, int index) {
  Piece copy = garment.pieces.at(static_cast<std::size_t>(index));
  copy.name = piece_index(garment, copy.name + "_copy") < 0
                  ? copy.name + "_copy"
                  : unused_piece_name(garment, copy.name + "_copy");
  Eigen::AlignedBox2d box;
  for (const Vec2& v : copy.outline) box.extend(v);
  const double shift = std::ceil(box.sizes().x() + 4.0);
  for (Vec2& v : copy.outline) v.x() += shift;
  map_marks(copy, [shift](const Vec2& v) { return Vec2(v.x() + shift, v.y()); });
  garment.pieces.push_back(std::move(copy));
  return static_cast<int>(garment.pieces.size()) - 1;
}

PatternRow pattern_row(const Garment& garment, const Piece& piece) {
  const PieceRole role = piece_role(piece.name);
  if (role.sleeve || role.band) return PatternRow::kOthers;
  double largest = 0.0;
  for (const Piece& p : garment.pieces) largest = std::max(largest, outline_area(p.outline));
  if (outline_area(piece.outline) < 0.2 * largest) return PatternRow::kOthers;
  return piece.side == PieceSide::kBack ? PatternRow::kBack : PatternRow::kFront;
}

void lay_out_pieces(Garment& garment, double gap_cm) {
  std::vector<Eigen::AlignedBox2d> boxes;
  bool overlap = false;
  for (const Piece& p : garment.pieces) {
    Eigen::AlignedBox2d box;
    for (const Vec2& v : p.outline) box.extend(v);
    for (const Eigen::AlignedBox2d& b : boxes) overlap |= b.intersects(box);
    boxes.push_back(box);
  }
  if (!overlap) return;
  // Each row, its pieces' tops level, in the order the pieces lie on the
  // body seen from the side they face: a front row from the body's right
  // (+x, its left, is on the viewer's right), a back row from its left; by
  // their own 3D placement where they have one, else by their name's side.
  const auto across = [&](std::size_t i) {
    const Piece& p = garment.pieces[i];
    const double x = p.translation_cm ? own_position_cm(p, boxes[i].center())->x()
                                      : piece_role(p.name).left_right.value_or(0);
    return p.side == PieceSide::kBack ? -x : x;
  };
  std::array<std::vector<std::size_t>, 3> rows;
  for (std::size_t i = 0; i < garment.pieces.size(); ++i)
    rows[static_cast<std::size_t>(pattern_row(garment, garment.pieces[i]))].push_back(i);
  double top = 0.0;  // the rows run downward from y = 0, front first
  for (std::vector<std::size_t>& row : rows) {
    // Bodices before trouser legs, fronts before backs (in the last row),
    // then round the body.
    const auto key = [&](std::size_t i) {
      const Piece& p = garment.pieces[i];
      return std::tuple(piece_role(p.name).leg, p.side == PieceSide::kBack, across(i));
    };
    std::stable_sort(row.begin(), row.end(),
                     [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    double height = 0.0, x = 0.0;
    for (const std::size_t i : row) height = std::max(height, boxes[i].sizes().y());
    for (const std::size_t i : row) {
      move_piece(garment, static_cast<int>(i),
                 Vec2(x - boxes[i].min().x(), top - boxes[i].max().y()));
      x += boxes[i].sizes().x() + gap_cm;
    }
    if (!row.empty()) top -= height + gap_cm;
  }
}

std::string seam_fit(const SeamCheck& check) {
  char text[96];
  if (check.beyond_gather()) {
    std::snprintf(text, sizeof text, "\u26a0 %.1f:1, more than any gather (%.0f:1)",
                  check.gather_ratio(), kMaxGatherRatio);
  } else if (check.gathered()) {
    std::snprintf(text, sizeof text, "gathered %.2f:1", check.gather_ratio());
  } else if (check.mismatch_cm() > kSeamMismatchCm) {
    std::snprintf(text, sizeof text, "eased %.1f cm", check.mismatch_cm());
  } else {
    return {};
  }
  return text;
}

void remove_piece(Garment& garment, int index) {
  const std::string name = garment.pieces.at(static_cast<std::size_t>(index)).name;
  garment.pieces.erase(garment.pieces.begin() + index);
  std::erase_if(garment.seams,
                [&](const Seam& s) { return s.a.piece == name || s.b.piece == name; });
  std::erase_if(garment.constraints, [&](const ConstraintPoint& c) { return c.piece == name; });
}

Piece free_piece(const std::string& name, const std::vector<Vec2>& points_cm) {
  Piece p;
  p.name = name;
  for (const Vec2& v : points_cm) {
    if (!v.allFinite()) throw InputError("piece '" + name + "': a point is not finite");
    if (!p.outline.empty() && (p.outline.back() - v).norm() < 1e-9) continue;
    p.outline.push_back(v);
  }
  if (p.outline.size() > 1 && (p.outline.front() - p.outline.back()).norm() < 1e-9)
    p.outline.pop_back();
  if (p.outline.size() < 3) throw InputError("piece '" + name + "': place at least 3 points");
  const double area = outline_area(p.outline);
  if (std::abs(area) < 1e-9) throw InputError("piece '" + name + "': the points enclose no area");
  if (area < 0) std::reverse(p.outline.begin(), p.outline.end());
  const int n = static_cast<int>(p.outline.size());
  for (int k = 0; k < n; ++k) p.edges.push_back({"e" + std::to_string(k), {k, (k + 1) % n}});
  return p;
}

Vec2 quadratic_control(const Vec2& a, const Vec2& b, const Vec2& through) {
  // B(½) = (a + 2c + b) / 4 = through.
  return 2.0 * through - 0.5 * (a + b);
}

int bend_segment(Garment& garment, int index, int segment, const Vec2& through_cm,
                 double tolerance_cm) {
  Piece& p = garment.pieces.at(static_cast<std::size_t>(index));
  const int n = static_cast<int>(p.outline.size());
  if (segment < 0 || segment >= n) throw InputError("piece '" + p.name + "': no such segment");
  const Vec2 a = p.outline[static_cast<std::size_t>(segment)];
  const Vec2 b = p.outline[static_cast<std::size_t>((segment + 1) % n)];
  std::vector<Vec2> points =
      flatten_quadratic(a, quadratic_control(a, b, through_cm), b, tolerance_cm);
  points.pop_back();  // b itself is the next vertex already
  const int k = static_cast<int>(points.size());
  if (k == 0) return 0;
  p.outline.insert(p.outline.begin() + segment + 1, points.begin(), points.end());
  // Vertices after the segment move k on; a span over the segment takes
  // the new points (it runs from `segment` to a later vertex).
  const auto shift = [&](int& v) {
    if (v > segment) v += k;
  };
  for (NamedEdge& e : p.edges) {
    shift(e.span.from);
    shift(e.span.to);
  }
  for (Seam& s : garment.seams)
    for (SeamSide* side : {&s.a, &s.b})
      if (side->piece == p.name) {
        shift(side->span.from);
        shift(side->span.to);
      }
  return k;
}

}  // namespace toile::studio
