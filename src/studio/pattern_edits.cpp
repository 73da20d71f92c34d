#include "studio/pattern_edits.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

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
  for (Vec2& v : p.outline) v += delta_cm;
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
  garment.pieces.push_back(std::move(copy));
  return static_cast<int>(garment.pieces.size()) - 1;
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
  double x = 0.0;
  for (std::size_t i = 0; i < garment.pieces.size(); ++i) {
    if (garment.pieces[i].translation_cm) continue;
    move_piece(garment, static_cast<int>(i), Vec2(x - boxes[i].min().x(), -boxes[i].min().y()));
    x += boxes[i].sizes().x() + gap_cm;
  }
}

void remove_piece(Garment& garment, int index) {
  const std::string name = garment.pieces.at(static_cast<std::size_t>(index)).name;
  garment.pieces.erase(garment.pieces.begin() + index);
  std::erase_if(garment.seams,
                [&](const Seam& s) { return s.a.piece == name || s.b.piece == name; });
  std::erase_if(garment.constraints, [&](const ConstraintPoint& c) { return c.piece == name; });
}

}  // namespace toile::studio
