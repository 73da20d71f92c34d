#include "toile/drape/body_parts.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <map>

#include "toile/pattern/discretize.hpp"

namespace toile {
namespace {

std::size_t chain_index(BodyPart part) {
  switch (part) {
    case BodyPart::kLeftArm:
      return 1;
    case BodyPart::kRightArm:
      return 2;
    case BodyPart::kLeftLeg:
      return 3;
    case BodyPart::kRightLeg:
      return 4;
    case BodyPart::kTorso:
    case BodyPart::kHead:
      break;
  }
  return 0;
}

constexpr double kSampleSpacingCm = 4.0;  // the samples of a piece's area that vote
constexpr double kLimbMajority = 0.7;

// A sample's part: the limb it lies nearest when it is out on that limb,
// below the hip joint for a leg, beyond the shoulder joint across for an
// arm; else the torso (a skirt's side panel by the hips lies nearer the
// thigh's top than the body's centre line, and hands hang by the hips).
BodyPart out_on_its_limb(const BodySkeleton& skeleton, BodyPart nearest, const Eigen::Vector3d& p,
                         double centre_x) {
  if (nearest == BodyPart::kTorso || nearest == BodyPart::kHead) return BodyPart::kTorso;
  const Eigen::Vector3d& root = skeleton.chain(nearest).joints.front();
  if (nearest == BodyPart::kLeftLeg || nearest == BodyPart::kRightLeg)
    return p.y() < root.y() ? nearest : BodyPart::kTorso;
  const double side = root.x() > centre_x ? 1.0 : -1.0;
  return side * (p.x() - root.x()) > 0 ? nearest : BodyPart::kTorso;
}

}  // namespace

const BodyChain& BodySkeleton::chain(BodyPart part) const {
  return chains[chain_index(part)];
}

BodySkeleton body_skeleton(const Landmarks& lm) {
  BodySkeleton s;
  s.chains[0] = {BodyPart::kTorso, {lm.at("crotch"), lm.at("waist"), lm.at("bust"), lm.at("neck")}};
  for (const int side : {1, -1}) {
    const std::string suffix = side > 0 ? "_left" : "_right";
    const Eigen::Vector3d joint = 0.5 * (lm.at("shoulder" + suffix) + lm.at("armpit" + suffix));
    s.chains[side > 0 ? 1 : 2] = {side > 0 ? BodyPart::kLeftArm : BodyPart::kRightArm,
                                  {joint, lm.at("elbow" + suffix), lm.at("wrist" + suffix)}};
    const Eigen::Vector3d& knee = lm.at("knee" + suffix);
    const Eigen::Vector3d& crotch = lm.at("crotch");
    const Eigen::Vector3d hip(knee.x(), crotch.y(), 0.5 * (crotch.z() + knee.z()));
    s.chains[side > 0 ? 3 : 4] = {side > 0 ? BodyPart::kLeftLeg : BodyPart::kRightLeg,
                                  {hip, knee, lm.at("ankle" + suffix)}};
  }
  return s;
}

ChainPoint nearest_on_chain(const BodyChain& chain, const Eigen::Vector3d& p) {
  ChainPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  double along = 0.0;
  for (std::size_t k = 0; k + 1 < chain.joints.size(); ++k) {
    const Eigen::Vector3d& a = chain.joints[k];
    const Eigen::Vector3d d = chain.joints[k + 1] - a;
    const double length = d.norm();
    const double t = length > 0 ? std::clamp((p - a).dot(d) / (length * length), 0.0, 1.0) : 0.0;
    const Eigen::Vector3d closest = a + t * d;
    const double distance = (p - closest).norm();
    if (distance < best.distance) {
      best = {distance, along + t * length, static_cast<int>(k), closest};
    }
    along += length;
  }
  return best;
}

BodyPart nearest_body_part(const BodySkeleton& skeleton, const Eigen::Vector3d& p) {
  BodyPart best = BodyPart::kTorso;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const BodyChain& chain : skeleton.chains) {
    const double d = nearest_on_chain(chain, p).distance;
    if (d < best_distance) best_distance = d, best = chain.part;
  }
  return best;
}

std::vector<BodyPart> assign_body_parts(const Garment& garment, const PiecePlacement& place,
                                        const BodySkeleton& skeleton) {
  const BodyChain& torso = skeleton.chain(BodyPart::kTorso);
  std::vector<BodyPart> parts;
  for (const Piece& piece : garment.pieces) {
    const PieceRole role = piece_role(piece.name);
    if (role.part && *role.part != BodyPart::kTorso) {
      parts.push_back(*role.part == BodyPart::kHead ? BodyPart::kTorso : *role.part);
      continue;
    }
    // Where the piece lies: the body's centre line at each sample's height
    // (from the torso chain), and the part nearest each sample.
    bool left_of_centre = false, right_of_centre = false;
    std::map<BodyPart, int> votes;
    const std::vector<Vec2> samples = discretize_piece(piece, kSampleSpacingCm).positions;
    for (const Vec2& v : samples) {
      const Eigen::Vector3d p = place(piece, v);
      const double centre_x = nearest_on_chain(torso, p).closest.x();
      constexpr double kStraddle = 0.02;  // m past the centre line
      left_of_centre |= p.x() > centre_x + kStraddle;
      right_of_centre |= p.x() < centre_x - kStraddle;
      ++votes[out_on_its_limb(skeleton, nearest_body_part(skeleton, p), p, centre_x)];
    }
    const auto most =
        std::max_element(votes.begin(), votes.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    // A limb only by a clear majority: a bodice's armhole lies near the arm.
    const bool limb = most != votes.end() && most->first != BodyPart::kTorso &&
                      most->second > kLimbMajority * static_cast<double>(samples.size());
    parts.push_back(!left_of_centre || !right_of_centre ? (limb ? most->first : BodyPart::kTorso)
                                                        : BodyPart::kTorso);
  }
  return parts;
}

}  // namespace toile
