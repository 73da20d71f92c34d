#include "toile/drape/body_placement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <map>
#include <numbers>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "toile/drape/body_map.hpp"
#include "toile/drape/body_parts.hpp"
#include "toile/drape/reference_bodies.hpp"
#include "toile/error.hpp"
#include "toile/pattern/discretize.hpp"
#include "toile/pattern/piece_role.hpp"

namespace toile {
namespace {

constexpr double kCm = 0.01;  // m per cm

struct PieceBox {
  double x0, x1, y0, y1;  // cm, the outline's bounding box
  double centre_x() const { return 0.5 * (x0 + x1); }
};

PieceBox box_of(const Piece& piece) {
  PieceBox b{piece.outline[0].x(), piece.outline[0].x(), piece.outline[0].y(),
             piece.outline[0].y()};
  for (const Vec2& v : piece.outline) {
    b.x0 = std::min(b.x0, v.x());
    b.x1 = std::max(b.x1, v.x());
    b.y0 = std::min(b.y0, v.y());
    b.y1 = std::max(b.y1, v.y());
  }
  return b;
}

// Points of a piece to check against the body: its outline and its
// discretisation's nodes at `spacing_cm` (inside and on the outline).
std::vector<Vec2> probe_points(const Piece& piece, double spacing_cm) {
  std::vector<Vec2> points = piece.outline;
  const std::vector<Vec2> nodes = discretize_piece(piece, spacing_cm).positions;
  points.insert(points.end(), nodes.begin(), nodes.end());
  return points;
}

// An arm landmark names its side: "shoulder_left", "elbow_right", …
std::optional<std::string> arm_side(const std::string& landmark) {
  for (const char* joint : {"shoulder_", "armpit_", "elbow_", "wrist_"}) {
    if (landmark.starts_with(joint)) return landmark.substr(std::string(joint).size());
  }
  return std::nullopt;
}

// An ellipse x = a sin φ, z = b cos φ around the torso (φ = 0 at the front),
// walked by arc length: the pieces wrap it without stretching.
class WrapEllipse {
 public:
  WrapEllipse(double a, double b) : a_(a), b_(b) {
    arc_[0] = 0.0;
    for (std::size_t k = 1; k < kSamples; ++k) {
      const double p0 = angle(k - 1), p1 = angle(k), mid = 0.5 * (p0 + p1);
      arc_[k] = arc_[k - 1] + (p1 - p0) * std::hypot(a_ * std::cos(mid), b_ * std::sin(mid));
    }
  }
  // The point (x, z) at arc length s (m) from the front centre, positive
  // toward +x; beyond half the perimeter it carries on round.
  Eigen::Vector2d at(double s) const {
    const double half = arc_[kSamples - 1];
    const double sign = s < 0 ? -1.0 : 1.0;
    const double t = std::min(std::abs(s), half);
    const std::size_t k =
        static_cast<std::size_t>(std::lower_bound(arc_.begin(), arc_.end(), t) - arc_.begin());
    double phi = std::numbers::pi;
    if (k == 0) {
      phi = 0.0;
    } else if (k < kSamples) {
      const double f = (t - arc_[k - 1]) / (arc_[k] - arc_[k - 1]);
      phi = angle(k - 1) + f * (angle(k) - angle(k - 1));
    }
    return {sign * a_ * std::sin(phi), b_ * std::cos(phi)};
  }

 private:
  static constexpr std::size_t kSamples = 1024;
  static double angle(std::size_t k) {
    return std::numbers::pi * static_cast<double>(k) / static_cast<double>(kSamples - 1);
  }
  double a_, b_;
  std::array<double, kSamples> arc_{};
};

// The torso's half-width and half-depth (m) around (cx, cz) over the section
// levels within [y0, y1] (m), or the nearest level when none is.
Eigen::Vector2d torso_extent(const Landmarks& lm, double cx, double cz, double y0, double y1) {
  struct Level {
    double y, half_width, half_depth;
  };
  std::vector<Level> levels;
  for (const char* name : {"bust", "waist", "hips"}) {
    const std::string n = name;
    const auto& left = lm.at(n + "_left");
    const auto& right = lm.at(n + "_right");
    const auto& front = lm.at(n + "_front");
    const auto& back = lm.at(n + "_back");
    levels.push_back({lm.at(n).y(), std::max(left.x() - cx, cx - right.x()),
                      std::max(front.z() - cz, cz - back.z())});
  }
  Eigen::Vector2d extent = Eigen::Vector2d::Zero();
  for (const Level& l : levels) {
    if (l.y >= y0 && l.y <= y1)
      extent = extent.cwiseMax(Eigen::Vector2d(l.half_width, l.half_depth));
  }
  if (extent.isZero()) {
    const Level& nearest = *std::min_element(levels.begin(), levels.end(), [&](auto& p, auto& q) {
      return std::min(std::abs(p.y - y0), std::abs(p.y - y1)) <
             std::min(std::abs(q.y - y0), std::abs(q.y - y1));
    });
    extent = {nearest.half_width, nearest.half_depth};
  }
  return extent;
}

Eigen::Vector3d pattern_position(const Piece& piece, const Vec2& p) {
  return kCm * *own_position_cm(piece, p);
}

// The box of the garment as its own placement puts it (m); nothing when a
// piece has none.
std::optional<Eigen::AlignedBox3d> own_placement_box(const Garment& garment) {
  Eigen::AlignedBox3d box;
  for (const Piece& piece : garment.pieces) {
    if (!piece.translation_cm) return std::nullopt;
    for (const Vec2& v : piece.outline) box.extend(pattern_position(piece, v));
  }
  return box;
}

struct TorsoWrap {
  Eigen::Vector2d centre;  // x, z (m)
  std::shared_ptr<WrapEllipse> ellipse;
  double facing;    // +1 front, −1 back
  double dy;        // piece y (m) → world y
  Vec3 offset;      // m
  double centre_x;  // cm, the piece's middle, at the front or back centre

  Eigen::Vector3d at(const Vec2& p) const {
    // Seen from outside, a front piece's +x runs to the body's left (+x),
    // a back piece's to the body's right.
    const Eigen::Vector2d xz = ellipse->at(kCm * (p.x() - centre_x));
    return Eigen::Vector3d(centre.x() + facing * xz.x(), kCm * p.y() + dy,
                           centre.y() + facing * xz.y()) +
           offset;
  }
};

struct ArmWrap {
  Eigen::Vector3d origin, along, up, side;  // the arm's axis frame (m)
  double radius;                            // m
  double top_y;                             // m: the piece's top, at the origin
  double centre_x;                          // cm, the piece's middle, on top of the arm

  // Round the arm from its top, the piece's outer side outward; its top (a
  // sleeve cap) at the origin, its length down the arm.
  Eigen::Vector3d at(const Vec2& p) const {
    const double angle = kCm * (p.x() - centre_x) / radius;
    return origin + (top_y - kCm * p.y()) * along +
           radius * (std::cos(angle) * up + std::sin(angle) * side);
  }
};

// The distance (m) a placed piece keeps from the body: the placed probe
// points must all be at least this far outside.
constexpr double kStartGap = 0.01;
constexpr int kMaxGrowth = 20;  // tries, each 1 cm wider (torso) or down the arm and ½ cm wider

template <class Wrap>
bool clears_body(const Wrap& wrap, const std::vector<Vec2>& probes, const BodyCollider& collider) {
  for (const Vec2& p : probes) {
    if (collider.signed_distance(wrap.at(p), kStartGap) < kStartGap) return false;
  }
  return true;
}

// A piece of a pattern placed for a reference body, carried onto another:
// its own placement moved so that `anchor_from` lands on `anchor_to`, turned
// by `turn` about it, and pushed out by `push` (m).
struct CarriedPiece {
  Eigen::Vector3d anchor_from, anchor_to, push = Eigen::Vector3d::Zero();
  Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();

  Eigen::Vector3d at(const Piece& piece, const Vec2& p) const {
    return anchor_to + turn * (pattern_position(piece, p) - anchor_from) + push;
  }
};

// The middle of a piece's top (m, as placed): the mean of its outline
// points within 1 cm of the highest; a bodice or skirt hangs from there.
Eigen::Vector3d top_middle(const Piece& piece) {
  double top = -1e300;
  for (const Vec2& v : piece.outline) top = std::max(top, pattern_position(piece, v).y());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (const Vec2& v : piece.outline) {
    const Eigen::Vector3d p = pattern_position(piece, v);
    if (p.y() > top - kCm) sum += p, ++count;
  }
  return sum / count;
}

// The pattern's own placement, made for `reference`, carried onto `body`
// part by part (BodyMap): a torso piece moves with the middle of its top, a
// trouser leg too and turns with the leg, a sleeve turns with the arm about
// the shoulder joint. A piece that would start within kStartGap of the body
// moves out 1 cm at a time, away from the torso's axis or the arm's.
PiecePlacement carried_placement(const Garment& garment, const ReferenceBody& reference,
                                 const DrapeBody& body, const BodyCollider& collider,
                                 std::vector<std::string>& notes) {
  const BodyMap map(reference.landmarks, body.landmarks);
  const std::vector<BodyPart> parts = assign_body_parts(
      garment, [](const Piece& piece, const Vec2& p) { return pattern_position(piece, p); },
      map.from_skeleton());
  std::map<std::string, CarriedPiece> carried;
  std::array<int, 3> counts{};  // torso, arms, legs
  for (std::size_t i = 0; i < garment.pieces.size(); ++i) {
    const Piece& piece = garment.pieces[i];
    const BodyPart part = parts[i];
    const bool arm = part == BodyPart::kLeftArm || part == BodyPart::kRightArm;
    const bool leg = part == BodyPart::kLeftLeg || part == BodyPart::kRightLeg;
    ++counts[arm ? 1 : leg ? 2 : 0];
    CarriedPiece c;
    if (arm) {
      c.anchor_from = map.from_skeleton().chain(part).joints.front();
      c.anchor_to = map.to_skeleton().chain(part).joints.front();
    } else {
      c.anchor_from = top_middle(piece);
      c.anchor_to = map.torso(c.anchor_from);
    }
    c.turn = map.turn(part);
    // Out from the axis the piece lies beside: the arm's, or the torso's.
    const std::vector<Vec2> probes = probe_points(piece, 4.0);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Vec2& p : probes) centroid += c.at(piece, p);
    centroid /= static_cast<double>(probes.size());
    const BodyChain& axis = map.to_skeleton().chain(arm ? part : BodyPart::kTorso);
    Eigen::Vector3d out = centroid - nearest_on_chain(axis, centroid).closest;
    if (!arm) out.y() = 0.0;
    out = out.norm() > 1e-9 ? Eigen::Vector3d(out.normalized()) : Eigen::Vector3d::UnitZ();
    int tries = 0;
    for (; tries < kMaxGrowth; ++tries, c.push += kCm * out) {
      bool clear = true;
      for (const Vec2& p : probes)
        clear = clear && collider.signed_distance(c.at(piece, p), kStartGap) >= kStartGap;
      if (clear) break;
    }
    if (tries == kMaxGrowth) {
      throw InputError("garment '" + garment.name + "', piece '" + piece.name +
                       "' cannot be carried onto the body: 20 cm out from its " +
                       std::string(arm ? "arm" : "torso") + " it still meets the body");
    }
    if (tries > 0) {
      notes.push_back("piece '" + piece.name + "' would have started inside the body: moved " +
                      std::to_string(tries) + " cm out");
    }
    carried.emplace(piece.name, c);
  }
  notes.push_back("the pattern's own placement, made for " + std::string(reference.source) +
                  ", carried onto this body part by part: " + std::to_string(counts[0]) +
                  " piece(s) by the torso, " + std::to_string(counts[1]) + " by the arms, " +
                  std::to_string(counts[2]) + " by the legs");
  return [carried = std::move(carried)](const Piece& piece, const Vec2& p) {
    return carried.at(piece.name).at(piece, p);
  };
}

[[noreturn]] void cannot_place(const Garment& garment, const Piece& piece, const std::string& why) {
  throw InputError("garment '" + garment.name + "', piece '" + piece.name +
                   "' cannot be placed on the body: " + why);
}

// A piece's arrangement: the pattern's own, or one read from the piece's
// name (piece_role) for a piece that has none, with where its top goes.
struct PieceArrangement {
  Arrangement arrangement;
  std::optional<std::string> top_at;  // the landmark whose height the piece's top takes
  int left_right = 0;                 // a half piece: +1 on the body's left, −1 its right
};

bool has_word(const Piece& piece, std::initializer_list<std::string_view> words) {
  for (const std::string& w : name_words(piece.name)) {
    for (std::string_view k : words)
      if (w.find(k) != std::string::npos) return true;
  }
  return false;
}

// Whether a piece hangs from shoulder seams: sewn to another piece (not a
// band) along an edge in the top fifth of it that runs across it (over 45°
// from its up), as a sleeveless top's shoulders; a skirt's sides run down.
bool sewn_at_the_shoulders(const Garment& garment, const Piece& piece) {
  double low = 1e300, high = -1e300;
  for (const Vec2& v : piece.outline) low = std::min(low, v.y()), high = std::max(high, v.y());
  for (const Seam& s : garment.seams) {
    for (const auto& [side, other] : {std::pair{&s.a, &s.b}, std::pair{&s.b, &s.a}}) {
      const Piece* partner = garment.find_piece(other->piece);
      if (side->piece != piece.name || !partner || partner == &piece ||
          piece_role(partner->name).band) {
        continue;
      }
      const std::vector<Vec2> pts = span_points(piece, side->span);
      const Vec2 chord = pts.back() - pts.front();
      const bool across = std::abs(chord.y()) < std::abs(chord.x());
      const bool top = std::all_of(
          pts.begin(), pts.end(), [&](const Vec2& v) { return v.y() > high - 0.2 * (high - low); });
      if (across && top) return true;
    }
  }
  return false;
}

// From the piece's name, for a piece with no arrangement: a sleeve round
// its arm from the shoulder; a skirt, trouser leg or waistband with its top
// at the waist; a hood with its top a head above the neck; any other piece
// a bodice with its top at the shoulders' height when the garment has
// sleeves, its name says so or it hangs from shoulder seams, else (the front
// of a skirt) at the waist. A
// left or right half lies on its half of the body.
PieceArrangement arrangement_from_role(const Garment& garment, const Piece& piece,
                                       std::vector<std::string>& notes) {
  const PieceRole role = piece_role(piece.name);
  PieceArrangement a;
  a.arrangement.side = role.side;
  a.left_right = role.left_right.value_or(0);
  std::string said;
  if (role.sleeve) {
    if (!role.part) cannot_place(garment, piece, "a sleeve whose name says neither left nor right");
    const bool left = *role.part == BodyPart::kLeftArm;
    a.arrangement.landmark = left ? "shoulder_left" : "shoulder_right";
    a.left_right = 0;
    said = std::string("a sleeve on the ") + (left ? "left" : "right") + " arm";
  } else {
    const bool sleeves = std::any_of(garment.pieces.begin(), garment.pieces.end(),
                                     [](const Piece& p) { return piece_role(p.name).sleeve; });
    const bool lower = role.leg || has_word(piece, {"skirt", "pant", "trouser", "wb", "waistband",
                                                    "belt", "culotte", "short"});
    const bool bodice = has_word(piece, {"bodice", "torso", "top", "shirt", "dress", "yoke"});
    a.arrangement.landmark = lower ? "hips" : "bust";
    if (has_word(piece, {"hood"})) {
      a.top_at = "head_top";
      said = "a hood, its top at the top of the head";
    } else if (!lower && (sleeves || bodice || sewn_at_the_shoulders(garment, piece))) {
      a.top_at = "neck_shoulder";
      said = "a bodice, its top at the shoulders";
    } else {
      a.top_at = "waist";
      said = std::string(role.leg ? "a trouser leg" : "a skirt or band") + ", its top at the waist";
    }
    if (a.left_right != 0) said += a.left_right > 0 ? ", on the left" : ", on the right";
  }
  said += role.side == PieceSide::kBack ? ", at the back" : ", at the front";
  notes.push_back("piece '" + piece.name + "' has no arrangement: arranged from its name as " +
                  said);
  return a;
}

PieceArrangement arrangement_of(const Garment& garment, const Piece& piece,
                                std::vector<std::string>& notes) {
  if (piece.arrangement) return {*piece.arrangement, std::nullopt, 0};
  return arrangement_from_role(garment, piece, notes);
}

// The height (m) of a landmark, or of a left/right pair's middle; the top
// of the head is the neck plus its height above the shoulders, doubled.
std::optional<double> landmark_height(const Landmarks& lm, const std::string& name) {
  if (lm.points.contains(name)) return lm.at(name).y();
  if (lm.points.contains(name + "_left") && lm.points.contains(name + "_right"))
    return 0.5 * (lm.at(name + "_left").y() + lm.at(name + "_right").y());
  if (name == "head_top") {
    const auto neck = landmark_height(lm, "neck"), shoulder = landmark_height(lm, "shoulder");
    if (neck && shoulder) return *neck + 2.0 * std::max(*neck - *shoulder, 0.1);
  }
  return std::nullopt;
}

// The garment's height on the body from its constraint points: the mean of
// (landmark height − piece point height); nothing without any.
std::optional<double> constraint_height(const Garment& garment, const Landmarks& lm) {
  double sum = 0.0;
  int count = 0;
  for (const ConstraintPoint& c : garment.constraints) {
    const Piece* piece = garment.find_piece(c.piece);
    if (!piece || !piece->arrangement || arm_side(piece->arrangement->landmark)) continue;
    if (!lm.points.contains(c.landmark)) continue;
    sum += lm.at(c.landmark).y() - kCm * c.point_cm.y();
    ++count;
  }
  if (count == 0) return std::nullopt;
  return sum / count;
}

// Along the upper arm: from the shoulder joint (halfway from the shoulder
// point down to the armpit) to the elbow. Not along the forearm: a body
// whose elbows bend (MakeHuman's forearms point forward) would get a sleeve
// round nothing, which sews shut above the arm.
ArmWrap arm_wrap(const Garment& garment, const Piece& piece, const Arrangement& arr,
                 const std::string& side, const Landmarks& lm, const BodyCollider& collider) {
  const Eigen::Vector3d shoulder = lm.at("shoulder_" + side);
  const Eigen::Vector3d joint = 0.5 * (shoulder + lm.at("armpit_" + side));
  const Eigen::Vector3d elbow = lm.at("elbow_" + side);
  const PieceBox box = box_of(piece);
  ArmWrap w;
  w.along = (elbow - joint).normalized();
  w.origin = joint + (shoulder - joint).dot(w.along) * w.along;
  // "Up" round the arm: the part of the vertical across the arm; the
  // outward horizontal for an arm that hangs straight down.
  Eigen::Vector3d reference = Eigen::Vector3d::UnitY();
  if (std::abs(w.along.y()) > 0.95) reference = Eigen::Vector3d(side == "left" ? 1.0 : -1.0, 0, 0);
  w.up = (reference - reference.dot(w.along) * w.along).normalized();
  w.side = w.up.cross(w.along);
  w.radius = kCm * (arr.wrap_radius_cm > 0 ? arr.wrap_radius_cm : 8.0);
  w.top_y = kCm * box.y1;
  w.centre_x = box.centre_x();
  const std::vector<Vec2> probes = probe_points(piece, 4.0);
  for (int tries = 0; !clears_body(w, probes, collider); ++tries) {
    if (tries == kMaxGrowth) cannot_place(garment, piece, "no tube round the arm clears the body");
    w.origin += kCm * w.along;  // off the armpit, down the arm,
    w.radius += 0.5 * kCm;      // and wider, for a thick arm
  }
  return w;
}

// On an ellipse round the torso at the arrangement's landmark, at the
// garment's constraint height, or with the piece's top at `top_at`, or its
// middle at the landmark; a half piece from the centre line to its side.
TorsoWrap torso_wrap(const Garment& garment, const Piece& piece, const PieceArrangement& a,
                     std::optional<double> garment_dy, const Landmarks& lm,
                     const BodyCollider& collider, const PlacementSettings& settings) {
  const Arrangement& arr = a.arrangement;
  const PieceBox box = box_of(piece);
  const Eigen::Vector3d& centre = lm.at(arr.landmark);
  double dy = centre.y() - kCm * 0.5 * (box.y0 + box.y1);
  if (a.top_at) {
    const auto top = landmark_height(lm, *a.top_at);
    if (!top) cannot_place(garment, piece, "the body has no landmark '" + *a.top_at + "'");
    dy = *top - kCm * box.y1;
  } else if (garment_dy) {
    dy = *garment_dy;
  }
  const Vec3 offset = kCm * arr.offset_cm;
  const Eigen::Vector2d extent = torso_extent(
      lm, centre.x(), centre.z(), kCm * box.y0 + dy + offset.y(), kCm * box.y1 + dy + offset.y());
  const double facing = piece.side == PieceSide::kFront ? 1.0 : -1.0;
  // A half's middle half its width from the centre line, toward its side
  // (+x on the body's left; a back piece's +x runs to the body's right).
  const double half_shift = 0.5 * (box.x1 - box.x0) * a.left_right * facing;
  const std::vector<Vec2> probes = probe_points(piece, 4.0);
  TorsoWrap w{{centre.x(), centre.z()}, nullptr, facing, dy, offset, box.centre_x() - half_shift};
  for (int tries = 0;; ++tries) {
    if (tries == kMaxGrowth)
      cannot_place(garment, piece, "no wrap round the torso clears the body");
    const Eigen::Vector2d axes =
        extent + Eigen::Vector2d::Constant(kCm * (settings.clearance_cm + tries));
    w.ellipse = std::make_shared<WrapEllipse>(axes.x(), axes.y());
    if (clears_body(w, probes, collider)) return w;
  }
}

// Every piece by the body's landmarks (issue 4, "arranged around the body").
void arrange_by_landmarks(const Garment& garment, const DrapeBody& body,
                          const BodyCollider& collider, const PlacementSettings& settings,
                          BodyPlacement& result) {
  const Landmarks& lm = body.landmarks;
  const std::optional<double> garment_dy = constraint_height(garment, lm);
  std::map<std::string, TorsoWrap> torso;
  std::map<std::string, ArmWrap> arms;
  for (const Piece& piece : garment.pieces) {
    const PieceArrangement a = arrangement_of(garment, piece, result.notes);
    if (!lm.points.contains(a.arrangement.landmark))
      cannot_place(garment, piece, "the body has no landmark '" + a.arrangement.landmark + "'");
    if (const auto side = arm_side(a.arrangement.landmark)) {
      arms.emplace(piece.name, arm_wrap(garment, piece, a.arrangement, *side, lm, collider));
    } else {
      torso.emplace(piece.name, torso_wrap(garment, piece, a, garment_dy, lm, collider, settings));
    }
  }
  result.place = [torso = std::move(torso), arms = std::move(arms)](
                     const Piece& piece, const Vec2& p) -> Eigen::Vector3d {
    if (const auto t = torso.find(piece.name); t != torso.end()) return t->second.at(p);
    return arms.at(piece.name).at(p);
  };
}

}  // namespace

BodyPlacement place_on_body(const Garment& garment, const DrapeBody& body,
                            const BodyCollider& collider, const PlacementSettings& settings) {
  BodyPlacement result;
  if (const auto own = own_placement_box(garment);
      own && settings.mode == PlacementMode::kPattern) {
    if (!garment.placed_for.empty()) {
      result.uses_pattern_placement = true;
      result.place = carried_placement(garment, reference_body(garment.placed_for), body, collider,
                                       result.notes);
      return result;
    }
    if (mesh_bounds(body.mesh).contains(own->center())) {
      result.uses_pattern_placement = true;
      result.place = [](const Piece& piece, const Vec2& p) { return pattern_position(piece, p); };
      return result;
    }
    result.notes.push_back(
        "the pattern's own 3D placement is not on this body (its centre lies outside the "
        "body's box) and names no body it was made for; arranged by the body's landmarks "
        "instead");
  }
  arrange_by_landmarks(garment, body, collider, settings, result);
  return result;
}

}  // namespace toile
