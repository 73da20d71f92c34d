#pragma once
// The landmark finders, one per part of the body, over a BodyScan: each
// reads the landmarks it builds on (found before it, or given by the user)
// and adds its own, or throws LandmarkNotFound saying which and why.
// find_landmarks (landmarks.hpp) runs them in order; tests run them alone.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "toile/avatar/body_slicer.hpp"
#include "toile/avatar/landmarks.hpp"
#include "toile/error.hpp"

namespace toile {

/// A landmark a finder could not find: its names (what a landmark file
/// must give instead) and why.
class LandmarkNotFound : public InputError {
 public:
  LandmarkNotFound(std::vector<std::string> names, const std::string& why);
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
};

/// Where an arm leaves the torso, just below its armpit: a point on its
/// outside and its section's centroid (the arm finder starts there).
struct ArmStart {
  std::optional<Eigen::Vector3d> outside, centroid;
};

/// The points of a torso section at height y: its centroid as `name`, the
/// contour's points straight to the front, back, left and right of it as
/// `name_front` …, and its tape girth.
void add_section(Landmarks& l, const std::string& name, const Contour& section, double y);

/// crotch: going up from 30% of the height, the first section round the
/// centre line that stays joined for 3% of the height (a web between the
/// thighs is no crotch), refined by bisection; both legs below it.
void find_crotch(BodyScan& scan, Landmarks& l);

/// armpit_left, armpit_right: where the torso's reach to a side jumps (the
/// arm joins it), bisected; the point halfway across the gap between torso
/// and arm just below. Returns each arm's start (left, right).
std::array<ArmStart, 2> find_armpits(BodyScan& scan, Landmarks& l);

/// neck (and its front and back points, its girth): the narrowest section
/// above the higher armpit, below 91% of the height.
void find_neck(BodyScan& scan, Landmarks& l);

/// shoulder_left, shoulder_right (the acromion): on the front outline (the
/// torso's reach per level) from the armpit to the neck, the sharpest turn
/// in its outer 70%; with the arms raised (the outline reaching out along
/// the arm above the armpit), the top of the body straight above the
/// armpit.
void find_shoulders(BodyScan& scan, Landmarks& l);

/// The across-back girth (a tape from shoulder point to shoulder point over
/// the back), and on top of each shoulder its high point beside the neck
/// (neck_shoulder_*) and its middle (mid_shoulder_*).
void find_shoulder_line(BodyScan& scan, Landmarks& l);

/// bust (its section's points and girth), and the chest girth (the fullest
/// section from the bust to the armpits): going down from the armpits, the
/// first peak of the torso's front standing out over ±1.2% of the height,
/// else the most forward level.
void find_bust(BodyScan& scan, Landmarks& l);

/// waist: the narrowest section between 35% and 85% of the way from the
/// crotch to the bust.
void find_waist(BodyScan& scan, Landmarks& l);

/// underbust: going up from the waist, where the front rises a third of
/// the way from the ribcage to the bust (flat chests: 27% of the way from
/// the bust to the waist).
void find_underbust(BodyScan& scan, Landmarks& l);

/// hips: the seat's fullest level, where the torso reaches farthest back
/// between the crotch and the waist.
void find_hips(BodyScan& scan, Landmarks& l);

/// knee_*, ankle_*: the thinnest leg sections at 25–32% and 3.5–12% of the
/// height (at a band's end, no minimum: 28.5% and 7%, Drillis & Contini
/// 1966).
void find_knees_and_ankles(BodyScan& scan, Landmarks& l);

/// elbow_*, wrist_* and the upper arm's girth: the arm's centre line from
/// its shoulder joint, followed section by section across its own direction
/// so it bends with the elbow; the wrist the first section within 3% of the
/// thinnest at 60–86% of its length, the elbow 55% of the way to it.
/// `side` +1 the left arm, −1 the right.
void find_arm(BodyScan& scan, int side, const ArmStart& start, Landmarks& l);

}  // namespace toile
