#pragma once
// The body as garments divide it — torso, arms, legs — drawn as a skeleton
// of segments between its landmarks, and each piece of a garment assigned to
// the part it dresses. The placement carries a pattern's pieces from one
// body to another part by part; the drape's checks look for every sleeve
// round its arm and every trouser leg round its leg.

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "toile/avatar/landmarks.hpp"
#include "toile/pattern/garment.hpp"
#include "toile/pattern/piece_role.hpp"
#include "toile/sim/garment_cloth.hpp"

namespace toile {

/// A chain of joints (m) along one part of the body.
struct BodyChain {
  BodyPart part = BodyPart::kTorso;
  std::vector<Eigen::Vector3d> joints;  ///< from the part's root outward
};

/// The skeleton read off a body's landmarks: the torso from the crotch to
/// the neck; each arm from its shoulder joint (halfway between the shoulder
/// point and the armpit) through the elbow to the wrist; each leg from its
/// hip joint (above the knee, at the crotch's height) through the knee to
/// the ankle.
struct BodySkeleton {
  std::array<BodyChain, 5> chains;  ///< torso, left arm, right arm, left leg, right leg

  const BodyChain& chain(BodyPart part) const;
};

/// InputError naming the landmark when one the skeleton needs is missing.
BodySkeleton body_skeleton(const Landmarks& landmarks);

/// A point's nearest place on a chain: how far from it (m), how far along it
/// (m from its root), and which segment.
struct ChainPoint {
  double distance = 0.0, along = 0.0;
  int segment = 0;
  Eigen::Vector3d closest = Eigen::Vector3d::Zero();
};
ChainPoint nearest_on_chain(const BodyChain& chain, const Eigen::Vector3d& p);

/// The body part whose chain passes nearest `p` (the head counts as torso).
BodyPart nearest_body_part(const BodySkeleton& skeleton, const Eigen::Vector3d& p);

/// Each piece's body part, in the garment's order: the part its name says
/// (piece_role: a sleeve of a side, a trouser leg of a side) when it says
/// one; otherwise, where `place` puts it on a body of this skeleton: the
/// torso when the piece straddles the body's centre line, else a limb when
/// over 70% of its area (samples 4 cm apart) lies nearest that limb's chain
/// and out on the limb (below its hip joint, beyond its shoulder joint
/// across), else the torso.
std::vector<BodyPart> assign_body_parts(const Garment& garment, const PiecePlacement& place,
                                        const BodySkeleton& skeleton);

}  // namespace toile
