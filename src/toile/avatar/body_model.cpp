// The avatar's body model (body_model.hpp): proportions from the
// measurements, then the torso's key sections, the head, breasts, legs and
// arms, and the girths matched to the measurements.

#include <algorithm>
#include <cmath>

#include "toile/avatar/body_model.hpp"

namespace toile::avatar_model {

Proportions proportions_of(const BodyMeasurements& cm) {
  const auto radius = [](double girth_cm) { return girth_cm / 100 / (2 * kPi); };
  Proportions p;
  p.H = cm.height / 100;
  p.s = p.H / 1.68;
  p.r_neck = radius(cm.neck);
  p.r_upper_arm = radius(cm.upper_arm);
  p.r_wrist = radius(cm.wrist);
  p.r_thigh = radius(cm.thigh);
  p.r_knee = radius(cm.knee);
  p.r_calf = radius(cm.calf);
  p.r_ankle = radius(cm.ankle);
  p.shoulder_x = cm.shoulder_width / 200;
  p.female = cm.female;
  p.y_crotch = cm.inseam / 100;
  p.y_hip = p.y_crotch + 0.05 * p.H;
  p.y_waist = (p.female ? 0.625 : 0.61) * p.H;
  p.y_underbust = (p.female ? 0.675 : 0.69) * p.H;
  p.y_bust = 0.72 * p.H;
  p.y_armpit = 0.745 * p.H;
  p.y_shoulder = 0.818 * p.H;
  p.y_neck_base = 0.830 * p.H;
  p.y_knee = 0.285 * p.H;
  p.y_calf = 0.205 * p.H;
  p.y_ankle = 0.045 * p.H;
  return p;
}

// Key sections; girths are matched after the limbs are in place.
std::vector<KeySection> BodyModel::torso_keys(const BodyMeasurements& cm) const {
  const Proportions& p = p_;
  const double hip_front = 0.62, hip_back = p.female ? 0.80 : 0.72;
  std::vector<KeySection> keys = {
      {p.y_crotch + 0.006 * p.H, 0, 0.5, 0.6, 0.0, 0},
      {p.y_crotch + 0.025 * p.H, 0, 0.55, 0.70, -0.005, 0},
      {p.y_hip, 0, hip_front, hip_back, -0.005, cm.hip / 100},
      {p.y_waist, 0, 0.68, 0.70, 0.0, cm.waist / 100},
      {p.y_underbust, 0, 0.68, 0.66, 0.0, cm.underbust / 100},
      {p.y_bust, 0, 0.66, 0.62, 0.0, cm.bust / 100},
      // Above the bust the chest narrows under the shoulders (men's shoulders
      // reach farther beyond the chest).
      {p.y_armpit, (p.female ? 0.40 : 0.355) * cm.shoulder_width / 100, 0.62, 0.62, -0.005, 0},
      {p.y_shoulder - 0.03 * p.H, (p.female ? 0.37 : 0.33) * cm.shoulder_width / 100, 0.50, 0.55,
       -0.012, 0},
      {p.y_neck_base, 1.55 * p.r_neck, 0.75, 0.85, -0.018, 0},
      {p.y_neck_base + 0.02 * p.H, 0.8 * p.r_neck, 1.0, 1.0, -0.015, 0},
  };
  for (KeySection& k : keys)
    if (k.girth > 0) k.half_width = k.girth / unit_section_perimeter(k.front, k.back);
  keys[0].half_width = 0.30 * keys[2].half_width;  // the crotch closes under the legs
  keys[1].half_width = 0.86 * keys[2].half_width;
  return keys;
}

namespace {

// Ellipsoids: unit spheres in a space scaled per axis.
Limb ellipsoid(const Vector3d& centre, const Vector3d& semi_axes, double margin) {
  Limb e;
  e.anchor = centre;
  e.squash = semi_axes.cwiseInverse().asDiagonal();
  e.unsquash = semi_axes.minCoeff();
  e.points = {Vector3d::Zero(), Vector3d(1e-6, 0, 0)};
  e.radii = {1.0, 1.0};
  e.box = Eigen::AlignedBox3d(centre - semi_axes - Vector3d::Constant(margin),
                              centre + semi_axes + Vector3d::Constant(margin));
  return e;
}

}  // namespace

// The neck, head and jaw, and the shoulder slopes, joined to the torso.
void BodyModel::add_neck_and_head() {
  const Proportions& p = p_;
  const double H = p.H, s = p.s, margin = kCoreBlend;
  core_limbs_.push_back(make_limb(
      {Vector3d(0, p.y_neck_base - 0.012 * H, -0.018 * s), Vector3d(0, H - 0.155 * s, -0.005 * s)},
      {p.r_neck, p.r_neck}, margin));
  core_limbs_.push_back(
      ellipsoid(Vector3d(0, H - 0.115 * s, 0.008 * s), Vector3d(0.073, 0.115, 0.094) * s, margin));
  core_limbs_.push_back(
      ellipsoid(Vector3d(0, H - 0.180 * s, 0.030 * s), Vector3d(0.050, 0.042, 0.056) * s, margin));
  const double r_shoulder = 0.042 * s;
  for (int side : {1, -1}) {
    core_limbs_.push_back(make_limb(
        {Vector3d(side * 0.9 * p.r_neck, p.y_neck_base - 0.008 * H, -0.016 * s),
         Vector3d(side * (p.shoulder_x - r_shoulder), p.y_shoulder - r_shoulder, -0.012 * s)},
        {0.9 * p.r_neck, r_shoulder}, margin));
    joints_[side > 0 ? "shoulder_left" : "shoulder_right"] =
        Vector3d(side * p.shoulder_x, p.y_shoulder, -0.012 * s);
  }
}

// Breasts: ellipsoids on the chest, sized by the cup (bust − underbust),
// blended widely so they sit on the chest without a ledge.
void BodyModel::add_breasts(const BodyMeasurements& cm, double bust_half_width) {
  if (!p_.female) return;
  const double cup = std::clamp((cm.bust - cm.underbust) / 13.0, 0.6, 1.6);
  const double r = 0.058 * p_.s * std::sqrt(cup);
  const double chest_front = 0.66 * bust_half_width;
  for (int side : {1, -1})
    breasts_.push_back(ellipsoid(Vector3d(side * 0.29 * bust_half_width * 2,
                                          p_.y_bust - 0.004 * p_.H, chest_front - 0.55 * r),
                                 Vector3d(r, 0.92 * r, 0.78 * r), kCoreBlend));
}

// Legs: hip joint, thigh, knee, calf (behind the shin line), ankle, foot,
// each leg turned out about its hip joint by the spread. The hip joints sit
// far enough apart that the thighs do not touch. Thighs are oval, narrower
// side to side than front to back (flatness 0.9 along x); the round-cone
// radius keeps each girth (ellipse perimeter ≈ π (a + b)).
void BodyModel::add_legs(double leg_spread_deg) {
  const Proportions& p = p_;
  const double H = p.H, s = p.s;
  constexpr double kLegFlatness = 0.9;
  const double leg_radius = 2.0 / (1.0 + kLegFlatness);
  const double hip_x = kLegFlatness * leg_radius * p.r_thigh + 0.012;
  const double spread = leg_spread_deg * kPi / 180.0;
  double lowest_posed = std::numeric_limits<double>::max(), lowest_unposed = lowest_posed;
  for (int side : {1, -1}) {
    const Vector3d pivot(side * hip_x, p.y_crotch + 0.05 * H, -0.005);
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(side * spread, Vector3d::UnitZ()).toRotationMatrix();
    const auto posed = [&](const Vector3d& q) -> Vector3d { return pivot + turn * (q - pivot); };
    auto at = [&](double x_factor, double y, double z) {
      return posed(Vector3d(side * hip_x * x_factor, y, z));
    };
    std::vector<Vector3d> points = {at(1.0, p.y_crotch + 0.05 * H, -0.005),
                                    at(0.98, p.y_crotch - 0.025 * H, -0.004),
                                    at(0.93, 0.5 * (p.y_crotch + p.y_knee), 0.0),
                                    at(0.88, p.y_knee, 0.008),
                                    at(0.86, p.y_calf, -0.012 * s),
                                    at(0.83, 0.075 * H, -0.012 * s),
                                    at(0.82, p.y_ankle, -0.012 * s)};
    const std::string suffix = side > 0 ? "_left" : "_right";
    joints_["hip_joint" + suffix] = points[0];
    joints_["knee" + suffix] = points[3];
    joints_["ankle" + suffix] = points[6];
    std::vector<double> radii = {1.02 * p.r_thigh, p.r_thigh, 1.02 * 0.5 * (p.r_thigh + p.r_knee),
                                 p.r_knee,         p.r_calf,  p.r_ankle,
                                 1.15 * p.r_ankle};
    for (double& r : radii) r *= leg_radius;
    resample_chain(points, radii, 18);
    legs_.push_back(make_limb(points, radii, kLegBlend, Vector3d::UnitX(), kLegFlatness));
    const double ankle_x = side * hip_x * 0.82;
    constexpr double kFootFlat = 0.75;
    const std::vector<Vector3d> unposed_foot = {
        Vector3d(ankle_x, 0.75 * 0.036 * s, -0.05 * s),
        Vector3d(ankle_x + side * 0.012 * s, 0.75 * 0.038 * s, 0.11 * s),
        Vector3d(ankle_x + side * 0.018 * s, 0.75 * 0.022 * s, 0.175 * s)};
    const std::vector<double> foot_radii = {0.036 * s, 0.038 * s, 0.022 * s};
    std::vector<Vector3d> foot;
    for (std::size_t k = 0; k < unposed_foot.size(); ++k) {
      foot.push_back(posed(unposed_foot[k]));
      // The sole's lowest point below each key (flattened along the foot's up).
      lowest_posed = std::min(lowest_posed, foot.back().y() - kFootFlat * foot_radii[k]);
      lowest_unposed = std::min(lowest_unposed, unposed_foot[k].y() - kFootFlat * foot_radii[k]);
    }
    legs_.push_back(make_limb(foot, foot_radii, kLegBlend, turn * Vector3d::UnitY(), kFootFlat));
  }
  // Turned out, the soles rise off the floor they stood on.
  sole_lift_ = std::max(0.0, lowest_posed - lowest_unposed);
}

// Arms at the pose's angle from vertical (the forearm turned slightly
// forward), with the armpit's fill, a mitt and a thumb.
void BodyModel::add_arms(const BodyMeasurements& cm, double arm_angle_deg) {
  const Proportions& p = p_;
  const double H = p.H, s = p.s;
  const double arm_angle = arm_angle_deg * kPi / 180.0;
  for (int side : {1, -1}) {
    const Vector3d down(side * std::sin(arm_angle), -std::cos(arm_angle), 0.0);
    const Vector3d joint(side * (p.shoulder_x - 0.7 * p.r_upper_arm), p.y_shoulder - p.r_upper_arm,
                         -0.012 * s);
    const double arm = cm.arm_length / 100;
    const double upper = 0.56 * arm - 0.3 * p.r_upper_arm, lower = arm - 0.56 * arm;
    const Vector3d elbow = joint + upper * down;
    const Vector3d forearm_dir = (down + Vector3d(0, 0, 0.15)).normalized();
    const Vector3d wrist = elbow + lower * forearm_dir;
    const std::string suffix = side > 0 ? "_left" : "_right";
    joints_["shoulder_joint" + suffix] = joint;
    joints_["elbow" + suffix] = elbow;
    joints_["wrist" + suffix] = wrist;
    std::vector<Vector3d> points = {joint, joint + 0.35 * upper * down, elbow,
                                    elbow + 0.25 * lower * forearm_dir, wrist};
    std::vector<double> radii = {1.05 * p.r_upper_arm, p.r_upper_arm, 0.82 * p.r_upper_arm,
                                 0.88 * p.r_upper_arm, p.r_wrist};
    resample_chain(points, radii, 14);
    arms_.push_back(make_limb(points, radii, kArmBlend));
    arm_chains_.push_back(arms_.back());
    // The armpit's fill: a cone from inside the chest's side to the top of
    // the upper arm makes the junction one solid (without it, arm and chest
    // can touch in front and behind and leave a tunnel between them). It
    // ends on the arm where its underside meets the armpit's height, so
    // the armpit stays there however low the arm hangs.
    const double chest_side = (p.female ? 0.40 : 0.355) * cm.shoulder_width / 100;
    const double drop = joint.y() - (p.y_armpit + 0.5 * p.r_upper_arm);
    const double fill_end =
        std::clamp(drop / std::max(std::cos(arm_angle), 1e-3), 0.12 * upper, 0.3 * upper);
    arms_.push_back(make_limb({Vector3d(side * 0.8 * chest_side, p.y_armpit + 0.02 * H, -0.012 * s),
                               joint + fill_end * down},
                              {p.r_upper_arm, p.r_upper_arm}, kArmBlend));
    // A mitt, flat across the palm (the palms face the thighs), and a thumb
    // pointing forward.
    const Vector3d palm_normal(std::cos(arm_angle) * side, std::sin(arm_angle), 0.0);
    arms_.push_back(make_limb({wrist, wrist + 0.045 * s * forearm_dir,
                               wrist + 0.095 * s * forearm_dir, wrist + 0.16 * s * forearm_dir},
                              {p.r_wrist, 0.042 * s, 0.041 * s, 0.028 * s}, kArmBlend, palm_normal,
                              0.5));
    arms_.push_back(make_limb({wrist + 0.03 * s * forearm_dir + Vector3d(0, 0, 0.012 * s),
                               wrist + 0.085 * s * forearm_dir + Vector3d(0, 0, 0.04 * s)},
                              {0.013 * s, 0.010 * s}, kArmBlend));
  }
}

// Scales each measured key section by target / measured, a few rounds
// (neighbouring sections and limbs interact a little).
void BodyModel::match_girths(std::vector<KeySection>& keys) {
  set_profiles(keys);
  for (int round = 0; round < 4; ++round) {
    for (KeySection& k : keys)
      if (k.girth > 0) k.half_width *= k.girth / girth_at(k.y);
    set_profiles(keys);
  }
}

BodyModel::BodyModel(const BodyMeasurements& cm, const AvatarPose& pose) : p_(proportions_of(cm)) {
  std::vector<KeySection> keys = torso_keys(cm);
  add_neck_and_head();
  add_breasts(cm, keys[5].half_width);
  add_legs(pose.leg_spread_deg);
  add_arms(cm, pose.arm_angle_deg);
  match_girths(keys);
  for (const auto* group : {&breasts_, &core_limbs_, &legs_, &arms_})
    for (const Limb& limb : *group) bounds_.extend(limb.box);
  const double hip_front = 0.62, hip_back = p_.female ? 0.80 : 0.72;
  const double widest =
      std::max({keys[2].half_width * std::max(hip_front, hip_back), keys[5].half_width});
  bounds_.extend(Vector3d(-widest - 0.05, 0, -widest - 0.05));
  bounds_.extend(Vector3d(widest + 0.05, p_.H, widest + 0.05));
  joints_["crotch"] = Vector3d(0, p_.y_crotch, 0);
}

}  // namespace toile::avatar_model
