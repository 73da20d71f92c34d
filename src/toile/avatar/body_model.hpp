#pragma once
// The built-in avatar's body as an implicit function (negative inside, about
// the signed distance): a torso of superelliptic sections through key
// heights, limbs as chains of round cones, joined by smooth minima; built
// from body measurements and a pose (make_avatar polygonizes it). Internal to
// the avatar module.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "toile/avatar/avatar.hpp"
#include "toile/avatar/convex_hull.hpp"
#include "toile/geometry/monotone_cubic.hpp"

namespace toile::avatar_model {

inline constexpr double kPi = std::numbers::pi;

using Eigen::Vector3d;

// Monotone piecewise-cubic interpolation (geometry/monotone_cubic.hpp):
// the torso's profiles follow the key sections without overshooting between
// them.
class MonotoneCubic {
 public:
  MonotoneCubic() = default;
  MonotoneCubic(std::vector<double> x, std::vector<double> y)
      : x_(std::move(x)),
        y_(std::move(y)),
        slope_(geometry::fritsch_carlson_slopes<double>(x_, y_)) {}
  double operator()(double x) const {
    if (x <= x_.front()) return y_.front();
    if (x >= x_.back()) return y_.back();
    const size_t i =
        static_cast<size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
    const double h = x_[i + 1] - x_[i], t = (x - x_[i]) / h;
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * y_[i] + (t3 - 2 * t2 + t) * h * slope_[i] +
           (-2 * t3 + 3 * t2) * y_[i + 1] + (t3 - t2) * h * slope_[i + 1];
  }

 private:
  std::vector<double> x_, y_, slope_;
};

// Polynomial smooth minimum of blend radius k (Quilez, "Smooth minimum",
// 2013): equal to min(a, b) when |a − b| ≥ k, a C1 fillet otherwise.
inline double smooth_min(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - 0.25 * k * h * h;
}

// A chain of round cones (segments with linearly varying radius), measured
// in a squashed space so hands and feet can be flat: p ↦ S (p − anchor).
// The value approximates the signed distance (exact for a cylinder).
struct Limb {
  std::vector<Vector3d> points;  // in the squashed space
  std::vector<double> radii;
  Vector3d anchor = Vector3d::Zero();
  Eigen::Matrix3d squash = Eigen::Matrix3d::Identity();
  double unsquash = 1.0;    // smallest axis factor of S⁻¹, keeps the value a distance bound
  Eigen::AlignedBox3d box;  // world bounds grown by the blends

  // A tube around the polyline: the distance to the nearest axis point less
  // the radius there. (The union of the separate cones would crease where two
  // meet with different tapers.)
  double value(const Vector3d& world) const {
    const Vector3d p = squash * (world - anchor);
    double nearest = std::numeric_limits<double>::max(), radius = 0;
    for (size_t s = 0; s + 1 < points.size(); ++s) {
      const Vector3d ab = points[s + 1] - points[s];
      const double t = std::clamp((p - points[s]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double d = (p - points[s] - t * ab).squaredNorm();
      if (d < nearest) nearest = d, radius = radii[s] + t * (radii[s + 1] - radii[s]);
    }
    return (std::sqrt(nearest) - radius) * unsquash;
  }
};

/// A limb through `world_points` with `radii`, its box grown by `margin`;
/// flattened to `flatness` of its thickness along `flat_axis` (hands, feet).
Limb make_limb(const std::vector<Vector3d>& world_points, const std::vector<double>& radii,
               double margin, const Vector3d& flat_axis = Vector3d::Zero(), double flatness = 1.0);

/// Resamples a limb's key points and radii to `samples` along monotone
/// cubics of the chord length.
void resample_chain(std::vector<Vector3d>& points, std::vector<double>& radii, int samples);

// A horizontal torso section: an asymmetric superellipse |x/a|ⁿ + |Δz/b|ⁿ = 1
// with b = front depth ahead of the centre and back depth behind it.
struct Section {
  double half_width = 0, front = 0, back = 0, centre_z = 0;
  bool present = false;  // false above and below the torso
};

/// The section's field at (x, z): about the signed distance to its curve.
double section_value(const Section& s, double x, double z);

/// Perimeter of the unit-width section (half width 1) with these depths.
double unit_section_perimeter(double front, double back);

// A key torso section: height, shape (depths relative to the half width) and
// the girth it must have (0: the half width is given instead).
struct KeySection {
  double y = 0;
  double half_width = 0;       // m; set from the girth when girth > 0
  double front = 1, back = 1;  // relative to the half width
  double centre_z = 0;
  double girth = 0;  // m
};

// The body's dimensions that its builders share (m), from the measurements:
// radii from girths, heights from the height (typical adult proportions;
// Drillis & Contini 1966 give the same ratios within 1–2% of the height).
struct Proportions {
  double H = 0, s = 0;  // height; scale for what no measurement gives (head, hands, feet)
  double r_neck = 0, r_upper_arm = 0, r_wrist = 0, r_thigh = 0, r_knee = 0, r_calf = 0, r_ankle = 0;
  double shoulder_x = 0;
  double y_crotch = 0, y_hip = 0, y_waist = 0, y_underbust = 0, y_bust = 0, y_armpit = 0,
         y_shoulder = 0, y_neck_base = 0, y_knee = 0, y_calf = 0, y_ankle = 0;
  bool female = true;
};

Proportions proportions_of(const BodyMeasurements& cm);

// The body as an implicit function: negative inside, about the distance.
class BodyModel {
 public:
  BodyModel(const BodyMeasurements& cm, const AvatarPose& pose);

  /// The skeleton's points where the builders put them (m, the model's
  /// frame: feet near y = 0, centred on x = 0).
  const std::map<std::string, Vector3d>& joints() const { return joints_; }
  /// How far the posed feet's soles rise above y = 0 (m): spread legs lift
  /// them.
  double sole_lift() const { return sole_lift_; }

  Section section_at(double y) const {
    Section s;
    if (y < bottom_ || y > top_) return s;
    s.present = true;
    s.half_width = std::max(half_width_(y), 1e-3);
    s.front = std::max(front_(y), 1e-3);
    s.back = std::max(back_(y), 1e-3);
    s.centre_z = centre_z_(y);
    return s;
  }

  /// The field at p, given the torso section at p's height; arms optional
  /// (the girth calibration leaves them out, as a tape measure does).
  double value(const Vector3d& p, const Section& s, bool with_arms = true) const {
    double core = section_value(s, p.x(), p.z());
    for (const Limb& limb : breasts_)
      if (limb.box.contains(p)) core = smooth_min(core, limb.value(p), kBreastBlend);
    for (const Limb& limb : core_limbs_)
      if (limb.box.contains(p)) core = smooth_min(core, limb.value(p), kCoreBlend);
    // Each foot blends into its leg; the two legs meet only through the
    // torso, so they stay apart up to the crotch.
    double legs = 1.0;
    for (size_t side = 0; side < 2; ++side) {
      double leg = 1.0;
      for (size_t l = side * 2; l < side * 2 + 2; ++l)
        if (legs_[l].box.contains(p)) leg = smooth_min(leg, legs_[l].value(p), kLegBlend);
      legs = std::min(legs, leg);
    }
    double body = smooth_min(core, legs, kLegBlend);
    if (with_arms)
      for (const Limb& limb : arms_)
        if (limb.box.contains(p)) body = smooth_min(body, limb.value(p), kArmBlend);
    return body;
  }

  Eigen::AlignedBox3d bounds() const { return bounds_; }

  /// The narrowest gap (m) between an arm's surface and the rest of the
  /// body, from below the armpit's fill to the wrist; under about half the
  /// arm's blend the smooth union fuses arm and torso there.
  double arm_clearance() const {
    double narrowest = std::numeric_limits<double>::max();
    for (const Limb& arm : arm_chains_)
      for (std::size_t i = 0; i < arm.points.size(); ++i) {
        const Vector3d p = arm.anchor + arm.points[i];
        if (p.y() > p_.y_armpit - 0.02 * p_.H) continue;  // the armpit's fill joins them on purpose
        narrowest = std::min(narrowest, value(p, section_at(p.y()), false) - arm.radii[i]);
      }
    return narrowest;
  }

 private:
  static constexpr double kCoreBlend = 0.03, kBreastBlend = 0.05, kLegBlend = 0.02,
                          kArmBlend = 0.03;  // m

  void set_profiles(const std::vector<KeySection>& keys) {
    std::vector<double> y, w, f, b, z;
    for (const KeySection& k : keys) {
      y.push_back(k.y);
      w.push_back(k.half_width);
      f.push_back(k.front * k.half_width);
      b.push_back(k.back * k.half_width);
      z.push_back(k.centre_z);
    }
    half_width_ = MonotoneCubic(y, w);
    front_ = MonotoneCubic(y, f);
    back_ = MonotoneCubic(y, b);
    centre_z_ = MonotoneCubic(y, z);
    bottom_ = keys.front().y;
    top_ = keys.back().y;
  }

  // Tape girth (m) of the body without arms at height y: rays from the torso
  // centre to the surface, then the convex hull.
  double girth_at(double y) const {
    const Section s = section_at(y);
    constexpr int kRays = 120;
    std::vector<Eigen::Vector2d> hits;
    for (int r = 0; r < kRays; ++r) {
      const double phi = 2 * kPi * r / kRays;
      const Eigen::Vector2d dir(std::cos(phi), std::sin(phi));
      auto f = [&](double t) {
        return value(Vector3d(dir.x() * t, y, s.centre_z + dir.y() * t), s, false);
      };
      double inside = 0, outside = 0.005;
      while (f(outside) < 0 && outside < 1.0) inside = outside, outside += 0.005;
      for (int it = 0; it < 20; ++it) {
        const double mid = 0.5 * (inside + outside);
        (f(mid) < 0 ? inside : outside) = mid;
      }
      hits.emplace_back(dir.x() * outside, s.centre_z + dir.y() * outside);
    }
    return convex_hull_perimeter(hits);
  }

  std::vector<KeySection> torso_keys(const BodyMeasurements& cm) const;
  void add_neck_and_head();
  void add_breasts(const BodyMeasurements& cm, double bust_half_width);
  void add_legs(double leg_spread_deg);
  void add_arms(const BodyMeasurements& cm, double arm_angle_deg);
  void match_girths(std::vector<KeySection>& keys);

  Proportions p_;
  double bottom_ = 0, top_ = 0;
  MonotoneCubic half_width_, front_, back_, centre_z_;
  std::vector<Limb> breasts_, core_limbs_, legs_, arms_;
  std::vector<Limb> arm_chains_;  // the arms alone, without fill, hand or thumb
  Eigen::AlignedBox3d bounds_;
  std::map<std::string, Vector3d> joints_;
  double sole_lift_ = 0;
};

}  // namespace toile::avatar_model
