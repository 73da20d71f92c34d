#include "toile/pattern/sample_garments.hpp"

#include <cmath>
#include <numbers>

#include "toile/error.hpp"

namespace toile {
namespace {

// Builds an outline edge by edge: each edge starts where the last ended and
// is recorded as a named span.
class Outline {
 public:
  explicit Outline(Vec2 start) { points_.push_back(start); }
  Outline& line(const std::string& name, const std::vector<Vec2>& to) {
    const int from = static_cast<int>(points_.size()) - 1;
    for (const Vec2& p : to) points_.push_back(p);
    edges_.push_back({name, {from, static_cast<int>(points_.size()) - 1}});
    return *this;
  }
  Outline& curve(const std::string& name, const Vec2& control, const Vec2& to) {
    const int from = static_cast<int>(points_.size()) - 1;
    for (const Vec2& p : flatten_quadratic(points_.back(), control, to, kCurveToleranceCm)) {
      points_.push_back(p);
    }
    edges_.push_back({name, {from, static_cast<int>(points_.size()) - 1}});
    return *this;
  }
  // The last edge runs through `via` back to the first point.
  Piece close(const std::string& name, const std::string& last_edge, PieceSide side,
              const std::vector<Vec2>& via = {}) {
    const int from = static_cast<int>(points_.size()) - 1;
    for (const Vec2& p : via) points_.push_back(p);
    edges_.push_back({last_edge, {from, 0}});
    Piece p;
    p.name = name;
    p.outline = points_;
    p.side = side;
    p.edges = edges_;
    return p;
  }

 private:
  std::vector<Vec2> points_;
  std::vector<NamedEdge> edges_;
};

OutlineSpan edge(const Piece& p, const std::string& name) {
  for (const NamedEdge& e : p.edges)
    if (e.name == name) return e.span;
  throw InputError("sample garment: piece '" + p.name + "' has no edge '" + name + "'");
}

Seam seam(const Piece& a, const std::string& ea, const Piece& b, const std::string& eb) {
  return {a.name + "." + ea + "-" + b.name + "." + eb,
          {a.name, edge(a, ea)},
          {b.name, edge(b, eb)},
          false};
}

Vec2 vertex(const Piece& p, const std::string& edge_name, bool end) {
  const OutlineSpan s = edge(p, edge_name);
  return p.outline[static_cast<std::size_t>(end ? s.to : s.from)];
}

Arrangement around(const std::string& landmark, PieceSide side, double radius) {
  return {landmark, side, Vec3::Zero(), radius};
}

// Skirts: a front and a back of the same shape, sewn at both sides; the
// waist is held at the front, back and sides.
Garment skirt(const std::string& name, const Measurements& m, bool a_line) {
  const double waist_w = (m.waist + 2) / 2, hip_w = (m.hip + 4) / 2, length = m.waist_to_knee;
  const double hip_y = length - m.waist_to_hip;
  const double hem_w = a_line ? hip_w + 30 : hip_w;
  const double inset = (hem_w - waist_w) / 2;
  Garment g;
  g.name = name;
  for (const PieceSide side : {PieceSide::kFront, PieceSide::kBack}) {
    Outline o(Vec2(0, 0));
    o.line("hem", {{hem_w, 0}});
    if (a_line) {
      o.line("right_side", {{hem_w - inset, length}});
    } else {
      o.line("right_side", {{hip_w, hip_y}, {hem_w - inset, length}});
    }
    o.line("waist", {{inset, length}});
    const std::vector<Vec2> hip_corner =
        a_line ? std::vector<Vec2>{} : std::vector<Vec2>{Vec2(0, hip_y)};
    Piece p = o.close(side == PieceSide::kFront ? "front" : "back", "left_side", side, hip_corner);
    p.arrangement = around("hips", side, m.hip / (2 * std::numbers::pi) + 4);
    g.pieces.push_back(p);
  }
  const Piece& front = g.pieces[0];
  const Piece& back = g.pieces[1];
  g.seams = {seam(front, "right_side", back, "left_side"),
             seam(front, "left_side", back, "right_side")};
  // Viewed from outside, a front's +x end is the wearer's left and a back's
  // +x end the wearer's right.
  const Vec2 fw0 = vertex(front, "waist", false), fw1 = vertex(front, "waist", true);
  g.constraints = {{"front", 0.5 * (fw0 + fw1), "waist_front"},
                   {"back", 0.5 * (fw0 + fw1), "waist_back"},
                   {"front", fw0, "waist_left"},
                   {"front", fw1, "waist_right"}};
  return g;
}

// The cut of a bodice front or back (cm): its length at the centre, its
// half-widths at the hem, hips, waist and bust, the neckline's drop, how far
// below the measured armhole depth the armhole ends, and the bust length:
// how much longer a front is between its underarm and its waist than the
// back it is sewn to. A dartless front needs that length over the bust
// (a bust dart would take it out at the side seam); the back's side seam
// takes it in as ease above the waist's notch.
struct BodiceCut {
  double length = 0, half_hem = 0, half_hip = 0, half_waist = 0, half_bust = 0;
  double neck_drop = 0, armhole_drop = 0, bust_length = 0;
};

// A bodice front or back (y up from the hem, centre line at x = half_hem):
// hem, sides, armholes, shoulders and neckline. The shoulders end at the
// measured shoulder points (a tape across the back): cut in by 1.5 cm, the
// back was narrower than the body across the shoulder blades and stretched
// there by 10% (docs/benchmarks.md, "Draping").
Piece bodice(const std::string& name, PieceSide side, const Measurements& m, const BodiceCut& cut) {
  const double length = cut.length + cut.bust_length;
  const double c = cut.half_hem;
  const double underarm = length - m.armhole_depth - cut.armhole_drop;
  const double waist_y = length - m.waist_length - cut.bust_length;
  const double hip_y = waist_y - m.waist_to_hip;
  const double half_shoulder = m.shoulder_width / 2;
  const double half_neck = m.neck / 6 + 1;
  const double shoulder_y = length - m.shoulder_slope;
  // The side seam in two, notched at the waist, when the bodice reaches it:
  // the front's bust length goes into the upper part as ease, and the
  // lower parts, of one length, meet point for point.
  std::vector<Vec2> right_side;
  if (hip_y > 0) right_side.emplace_back(c + cut.half_hip, hip_y);
  if (waist_y > 0) right_side.emplace_back(c + cut.half_waist, waist_y);
  Outline o(Vec2(0, 0));
  o.line("hem", {{2 * c, 0}});
  if (right_side.empty()) {
    o.line("right_side", {{c + cut.half_bust, underarm}});
  } else {
    o.line("right_side", right_side);
    o.line("right_side_top", {{c + cut.half_bust, underarm}});
  }
  o.curve("right_armhole", {c + half_shoulder, underarm + 4}, {c + half_shoulder, shoulder_y});
  o.line("right_shoulder", {{c + half_neck, length}});
  o.curve("neck_right", {c + half_neck - 0.5, length - cut.neck_drop}, {c, length - cut.neck_drop});
  o.curve("neck_left", {c - half_neck + 0.5, length - cut.neck_drop}, {c - half_neck, length});
  o.line("left_shoulder", {{c - half_shoulder, shoulder_y}});
  o.curve("left_armhole", {c - half_shoulder, underarm + 4}, {c - cut.half_bust, underarm});
  if (waist_y <= 0) return o.close(name, "left_side", side);
  o.line("left_side_top", {{c - cut.half_waist, waist_y}});
  return o.close(
      name, "left_side", side,
      hip_y > 0 ? std::vector<Vec2>{Vec2(c - cut.half_hip, hip_y)} : std::vector<Vec2>{});
}

// A bodice front held by the middle of each shoulder seam at the top of
// the wearer's shoulder: the bodice hangs from there. (Pins at the seams'
// outer ends, held at the shoulder points, pulled the straps apart:
// docs/benchmarks.md, "Draping".) Seen from outside, the front's +x end is
// the wearer's left.
std::vector<ConstraintPoint> shoulder_constraints(const Piece& front) {
  auto middle = [&](const std::string& edge_name) -> Vec2 {
    return 0.5 * (vertex(front, edge_name, false) + vertex(front, edge_name, true));
  };
  return {{"front", middle("right_shoulder"), "mid_shoulder_left"},
          {"front", middle("left_shoulder"), "mid_shoulder_right"}};
}

// The seams of a bodice front and back: the sides (above and below the
// waist's notch, where they have one) and the shoulders.
std::vector<Seam> bodice_seams(const Piece& front, const Piece& back) {
  std::vector<Seam> seams = {seam(front, "right_side", back, "left_side"),
                             seam(front, "left_side", back, "right_side")};
  const auto has = [](const Piece& p, const std::string& edge_name) {
    return std::any_of(p.edges.begin(), p.edges.end(),
                       [&](const NamedEdge& e) { return e.name == edge_name; });
  };
  if (has(front, "right_side_top")) {
    seams.push_back(seam(front, "right_side_top", back, "left_side_top"));
    seams.push_back(seam(front, "left_side_top", back, "right_side_top"));
  }
  seams.push_back(seam(front, "right_shoulder", back, "left_shoulder"));
  seams.push_back(seam(front, "left_shoulder", back, "right_shoulder"));
  return seams;
}

Garment sleeveless_dress(const Measurements& m) {
  Garment g;
  g.name = "sleeveless_dress";
  const double length = m.waist_length + m.waist_to_knee;
  for (const PieceSide side : {PieceSide::kFront, PieceSide::kBack}) {
    const bool front = side == PieceSide::kFront;
    // A semi-fitted dress: 12 cm of ease at the bust, the front 2 cm wider
    // than the back (a bust takes more width in front than a back does),
    // 4 cm of bust length, and the armhole 1 cm below the block's. With the
    // 6 cm of a fitted block, no bust length and the front as wide as the
    // back, the drape stretched the front across the bust and down over it
    // by 10% (docs/benchmarks.md, "Draping").
    const double wider = front ? 1 : 0;
    BodiceCut cut;
    cut.length = length;
    cut.half_hem = (m.hip + 4) / 4 + 5 + wider;
    cut.half_hip = (m.hip + 4) / 4 + wider;
    cut.half_waist = (m.waist + 4) / 4 + wider;
    cut.half_bust = (m.bust + 10) / 4 + wider;
    cut.neck_drop = front ? 8 : 2;
    cut.armhole_drop = 1;
    cut.bust_length = front ? 4 : 0;
    Piece p = bodice(front ? "front" : "back", side, m, cut);
    p.arrangement = around("bust", side, m.bust / (2 * std::numbers::pi) + 4);
    g.pieces.push_back(p);
  }
  const Piece& front = g.pieces[0];
  const Piece& back = g.pieces[1];
  g.seams = bodice_seams(front, back);
  g.constraints = shoulder_constraints(front);
  return g;
}

// A short sleeve whose cap halves are as long as the armholes they join:
// the cap height is found by bisection. A T-shirt's sleeve is roomy: 14 cm
// of ease round the upper arm (with 6 cm, the cap came out nearly flat, a
// sleeve for a raised arm, which stood out from an A-posed arm and
// stretched the shoulders by 10–15%).
Piece sleeve(const std::string& name, const Measurements& m, double armhole_length) {
  const double bw = (m.upper_arm + 14) / 2, under = 16;
  auto build = [&](double cap) {
    Outline o(Vec2(1, 0));
    o.line("hem", {{2 * bw - 1, 0}});
    o.line("right_underarm", {{2 * bw, under}});
    o.curve("cap_right", {2 * bw - 2, under + cap}, {bw, under + cap});
    o.curve("cap_left", {2, under + cap}, {0, under});
    return o.close(name, "left_underarm", PieceSide::kFront);
  };
  double lo = 1, hi = 40;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    const Piece p = build(mid);
    (span_length(p, edge(p, "cap_right")) < armhole_length ? lo : hi) = mid;
  }
  return build(0.5 * (lo + hi));
}

Garment tshirt(const Measurements& m) {
  Garment g;
  g.name = "tshirt";
  for (const PieceSide side : {PieceSide::kFront, PieceSide::kBack}) {
    const bool front = side == PieceSide::kFront;
    // A relaxed fit: 18 cm of ease, the front 2 cm wider than the back and
    // 3 cm longer over the bust (as the dress's), and the armhole 4 cm below
    // the block's, as a T-shirt's is: deep enough for the roomy sleeve's cap
    // to rise over the shoulder.
    const double half = m.bust / 4 + (front ? 5 : 4);
    BodiceCut cut;
    cut.length = 65;
    cut.half_hem = cut.half_hip = cut.half_waist = cut.half_bust = half;
    cut.neck_drop = front ? 7 : 2;
    cut.armhole_drop = 4;
    cut.bust_length = front ? 3 : 0;
    Piece p = bodice(front ? "front" : "back", side, m, cut);
    p.arrangement = around("bust", side, m.bust / (2 * std::numbers::pi) + 4);
    g.pieces.push_back(p);
  }
  // The front's armhole is a little longer than the back's (the front is
  // wider at the bust): each cap half takes their mean.
  const double armhole = 0.5 * (span_length(g.pieces[0], edge(g.pieces[0], "right_armhole")) +
                                span_length(g.pieces[1], edge(g.pieces[1], "left_armhole")));
  for (const char* arm : {"left_sleeve", "right_sleeve"}) {
    Piece p = sleeve(arm, m, armhole);
    const bool left = std::string(arm) == "left_sleeve";
    p.arrangement = Arrangement{left ? "shoulder_left" : "shoulder_right", PieceSide::kFront,
                                Vec3(left ? 8 : -8, -8, 0), 8};
    g.pieces.push_back(p);
  }
  const Piece& front = g.pieces[0];
  const Piece& back = g.pieces[1];
  const Piece& ls = g.pieces[2];
  const Piece& rs = g.pieces[3];
  g.seams = bodice_seams(front, back);
  const std::vector<Seam> sleeves = {seam(front, "right_armhole", ls, "cap_left"),
                                     seam(back, "left_armhole", ls, "cap_right"),
                                     seam(front, "left_armhole", rs, "cap_right"),
                                     seam(back, "right_armhole", rs, "cap_left"),
                                     seam(ls, "left_underarm", ls, "right_underarm"),
                                     seam(rs, "left_underarm", rs, "right_underarm")};
  g.seams.insert(g.seams.end(), sleeves.begin(), sleeves.end());
  g.constraints = shoulder_constraints(front);
  return g;
}

}  // namespace

std::vector<std::string> sample_garment_names() {
  return {"straight_skirt", "aline_skirt", "tshirt", "sleeveless_dress"};
}

Garment make_sample_garment(const std::string& name, const Measurements& m) {
  if (name == "straight_skirt") return skirt(name, m, false);
  if (name == "aline_skirt") return skirt(name, m, true);
  if (name == "sleeveless_dress") return sleeveless_dress(m);
  if (name == "tshirt") return tshirt(m);
  throw InputError("unknown sample garment '" + name +
                   "' (expected straight_skirt, aline_skirt, tshirt or sleeveless_dress)");
}

}  // namespace toile
