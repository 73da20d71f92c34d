#include "toile/avatar/avatar.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

#include "toile/avatar/convex_hull.hpp"
#include "toile/avatar/isosurface.hpp"
#include "toile/error.hpp"

namespace toile {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Eigen::Vector3d;

// ---------------------------------------------------------------------------
// Size table (cm). Sources, honestly:
// * Women's bust / waist / hip: the German women's size numbers for the
//   "normal" figure at 168 cm height, 4 cm per size in all three girths,
//   size 38 = 88 / 72 / 96 (as in the Hohenstein / DOB-derived charts that
//   pattern publishers print; EN 13402-3 uses the same 4 cm bust steps). The
//   table text itself could not be checked while this was written, and above
//   size 44 the published charts grow by 6 cm per size; here 46 keeps 4 cm.
// * Men's chest: the German size number is half the chest girth (46 → 92 cm);
//   waist and seat steps (4 and 3 cm) and heights (172 … 186 cm) as in the
//   same kind of men's charts, likewise unchecked.
// * Everything else (underbust, neck, shoulder width, arm length, upper arm,
//   wrist, inseam, thigh, knee, calf, ankle) is estimated: typical adult
//   proportions graded linearly per size, not from a table.
std::vector<AvatarSize> build_sizes() {
  std::vector<AvatarSize> sizes;
  for (int step = 0; step <= 6; ++step) {  // women 34 … 46
    const double s = step - 2;             // 0 at size 38
    BodyMeasurements m;
    m.female = true;
    m.height = 168;
    m.bust = 88 + 4 * s;
    m.underbust = m.bust - 13;  // a B cup (EN 13402: cup = bust − underbust ≈ 12–14 cm)
    m.waist = 72 + 4 * s;
    m.hip = 96 + 4 * s;
    m.neck = 34 + 0.8 * s;
    m.shoulder_width = 38 + 0.6 * s;
    m.arm_length = 59.5 + 0.3 * s;
    m.upper_arm = 28 + 1.5 * s;
    m.wrist = 15.5 + 0.4 * s;
    m.inseam = 78;
    m.thigh = 55 + 2.2 * s;
    m.knee = 36 + 1.0 * s;
    m.calf = 35 + 1.0 * s;
    m.ankle = 22 + 0.5 * s;
    sizes.push_back({"women-" + std::to_string(38 + 2 * static_cast<int>(s)), m});
  }
  const std::array<double, 6> heights = {172, 176, 180, 182, 184, 186};
  for (int step = 0; step < 6; ++step) {  // men 46 … 56
    const double s = step;
    BodyMeasurements m;
    m.female = false;
    m.height = heights[static_cast<size_t>(step)];
    m.bust = 92 + 4 * s;
    m.underbust = m.bust - 6;
    m.waist = 80 + 4 * s;
    m.hip = 96 + 3 * s;
    m.neck = 38 + 1.0 * s;
    m.shoulder_width = 43 + 0.8 * s;
    m.arm_length = 61 + 0.8 * (m.height - 172) / 2.8;
    m.upper_arm = 29 + 1.3 * s;
    m.wrist = 16.5 + 0.4 * s;
    m.inseam = 0.465 * m.height;
    m.thigh = 53 + 2.0 * s;
    m.knee = 37 + 0.8 * s;
    m.calf = 36 + 0.8 * s;
    m.ankle = 23 + 0.4 * s;
    sizes.push_back({"men-" + std::to_string(46 + 2 * step), m});
  }
  return sizes;
}

// ---------------------------------------------------------------------------
// Monotone piecewise-cubic interpolation (Fritsch & Carlson 1980, "Monotone
// piecewise cubic interpolation"): the torso's profiles follow the key
// sections without overshooting between them.
class MonotoneCubic {
 public:
  MonotoneCubic() = default;
  MonotoneCubic(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
    const size_t n = x_.size();
    std::vector<double> delta(n - 1);
    for (size_t i = 0; i + 1 < n; ++i) delta[i] = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
    slope_.assign(n, 0.0);
    slope_[0] = delta[0];
    slope_[n - 1] = delta[n - 2];
    for (size_t i = 1; i + 1 < n; ++i)
      slope_[i] = delta[i - 1] * delta[i] <= 0.0 ? 0.0 : 0.5 * (delta[i - 1] + delta[i]);
    for (size_t i = 0; i + 1 < n; ++i) {
      if (delta[i] == 0.0) {
        slope_[i] = slope_[i + 1] = 0.0;
        continue;
      }
      const double a = slope_[i] / delta[i], b = slope_[i + 1] / delta[i];
      const double r = a * a + b * b;
      if (r > 9.0) {  // the Fritsch–Carlson circle: rescale to keep monotone
        const double t = 3.0 / std::sqrt(r);
        slope_[i] = t * a * delta[i];
        slope_[i + 1] = t * b * delta[i];
      }
    }
  }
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
double smooth_min(double a, double b, double k) {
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

Limb make_limb(const std::vector<Vector3d>& world_points, const std::vector<double>& radii,
               double margin, const Vector3d& flat_axis = Vector3d::Zero(), double flatness = 1.0) {
  Limb limb;
  limb.anchor = world_points.front();
  if (flatness != 1.0) {
    const Vector3d n = flat_axis.normalized();
    // S scales the flat axis by 1 / flatness: a round cone in the squashed
    // space is flatness times as thick along n in the world.
    limb.squash = Eigen::Matrix3d::Identity() + (1.0 / flatness - 1.0) * n * n.transpose();
    limb.unsquash = flatness;
  }
  for (size_t i = 0; i < world_points.size(); ++i) {
    limb.points.push_back(limb.squash * (world_points[i] - limb.anchor));
    limb.radii.push_back(radii[i]);
    limb.box.extend(world_points[i] - Vector3d::Constant(radii[i] + margin));
    limb.box.extend(world_points[i] + Vector3d::Constant(radii[i] + margin));
  }
  return limb;
}

// Key points and radii of a limb resampled along monotone cubics of the
// chord length: the radius and direction change smoothly through the keys,
// so knees, calves and elbows show no ring where two cones meet.
void resample_chain(std::vector<Vector3d>& points, std::vector<double>& radii, int samples) {
  std::vector<double> arc = {0.0};
  for (size_t i = 1; i < points.size(); ++i)
    arc.push_back(arc.back() + (points[i] - points[i - 1]).norm());
  std::array<MonotoneCubic, 3> coordinate;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> values;
    for (const Vector3d& p : points) values.push_back(p[a]);
    coordinate[static_cast<size_t>(a)] = MonotoneCubic(arc, values);
  }
  const MonotoneCubic radius(arc, radii);
  std::vector<Vector3d> new_points;
  std::vector<double> new_radii;
  for (int i = 0; i < samples; ++i) {
    const double t = arc.back() * i / (samples - 1);
    new_points.emplace_back(coordinate[0](t), coordinate[1](t), coordinate[2](t));
    new_radii.push_back(radius(t));
  }
  points = std::move(new_points);
  radii = std::move(new_radii);
}

// A horizontal torso section: an asymmetric superellipse |x/a|ⁿ + |Δz/b|ⁿ = 1
// with b = front depth ahead of the centre and back depth behind it.
struct Section {
  double half_width = 0, front = 0, back = 0, centre_z = 0;
  bool present = false;  // false above and below the torso
};

constexpr double kExponent =
    2.4;  // between an ellipse (2) and a rounded box: a torso's flat back and sides

double section_value(const Section& s, double x, double z) {
  if (!s.present) return 1.0;
  const double dz = z - s.centre_z;
  const double b = dz > 0.0 ? s.front : s.back;
  const double rho = std::hypot(x, dz);
  const double r = std::pow(
      std::pow(std::abs(x) / s.half_width, kExponent) + std::pow(std::abs(dz) / b, kExponent),
      1.0 / kExponent);
  if (!(r > 1e-12)) return -std::min(s.half_width, b);
  return rho * (1.0 - 1.0 / r);  // radial distance to the curve
}

// Perimeter of the unit-width section (half width 1), by a fine polygon.
double unit_section_perimeter(double front, double back) {
  constexpr int kSamples = 512;
  auto point = [&](int i) {
    const double phi = 2 * kPi * i / kSamples;
    const double c = std::cos(phi), s = std::sin(phi);
    const double x = std::copysign(std::pow(std::abs(c), 2.0 / kExponent), c);
    const double z =
        std::copysign(std::pow(std::abs(s), 2.0 / kExponent), s) * (s > 0 ? front : back);
    return Eigen::Vector2d(x, z);
  };
  double perimeter = 0;
  for (int i = 0; i < kSamples; ++i) perimeter += (point(i + 1) - point(i)).norm();
  return perimeter;
}

// A key torso section: height, shape (depths relative to the half width) and
// the girth it must have (0: the half width is given instead).
struct KeySection {
  double y = 0;
  double half_width = 0;       // m; set from the girth when girth > 0
  double front = 1, back = 1;  // relative to the half width
  double centre_z = 0;
  double girth = 0;  // m
};

// The body as an implicit function: negative inside, about the distance.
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

double ratio_check(const char* name, double value, double height, double low, double high) {
  if (!std::isfinite(value) || value < low * height || value > high * height) {
    std::ostringstream message;
    message << "avatar measurements: " << name << " = " << value
            << " cm is implausible for a height of " << height << " cm (expected " << low * height
            << " to " << high * height << " cm)";
    throw InputError(message.str());
  }
  return value;
}

void validate(const BodyMeasurements& m) {
  if (!std::isfinite(m.height) || m.height < 130 || m.height > 220)
    throw InputError("avatar measurements: height = " + std::to_string(m.height) +
                     " cm is outside the adult range 130 to 220 cm");
  const double H = m.height;
  ratio_check("bust", m.bust, H, 0.40, 0.90);
  ratio_check("underbust", m.underbust, H, 0.35, 0.85);
  ratio_check("waist", m.waist, H, 0.30, 0.90);
  ratio_check("hip", m.hip, H, 0.40, 0.95);
  ratio_check("neck", m.neck, H, 0.15, 0.30);
  ratio_check("shoulder_width", m.shoulder_width, H, 0.18, 0.32);
  ratio_check("arm_length", m.arm_length, H, 0.28, 0.42);
  ratio_check("upper_arm", m.upper_arm, H, 0.11, 0.30);
  ratio_check("wrist", m.wrist, H, 0.07, 0.13);
  ratio_check("inseam", m.inseam, H, 0.38, 0.52);
  ratio_check("thigh", m.thigh, H, 0.25, 0.50);
  ratio_check("knee", m.knee, H, 0.15, 0.32);
  ratio_check("calf", m.calf, H, 0.15, 0.32);
  ratio_check("ankle", m.ankle, H, 0.10, 0.20);
  auto order = [](const char* small, double a, const char* large, double b) {
    if (!(a < b))
      throw InputError(std::string("avatar measurements: ") + small + " (" + std::to_string(a) +
                       " cm) must be smaller than " + large + " (" + std::to_string(b) + " cm)");
  };
  order("underbust", m.underbust, "bust", m.bust);
  order("wrist", m.wrist, "upper_arm", m.upper_arm);
  order("knee", m.knee, "thigh", m.thigh);
  order("calf", m.calf, "thigh", m.thigh);
  order("ankle", m.ankle, "calf", m.calf);
  order("neck", m.neck, "waist", m.waist);
  // Both thighs, side by side, must fit under the hips.
  order("twice the thigh", 2 * m.thigh, "1.35 × the hip", 1.35 * m.hip);
  order("waist", m.waist, "1.25 × the hip", 1.25 * m.hip);
}

void validate(const AvatarPose& pose, const AvatarSettings& settings) {
  if (!(pose.arm_angle_deg >= 20 && pose.arm_angle_deg <= 90))
    throw InputError("avatar pose: arm_angle_deg = " + std::to_string(pose.arm_angle_deg) +
                     " is outside 20 to 90 degrees");
  if (!(pose.leg_spread_deg >= 0 && pose.leg_spread_deg <= 15))
    throw InputError("avatar pose: leg_spread_deg = " + std::to_string(pose.leg_spread_deg) +
                     " is outside 0 to 15 degrees");
  if (!(settings.resolution_m >= 0.003 && settings.resolution_m <= 0.05))
    throw InputError("avatar settings: resolution_m = " + std::to_string(settings.resolution_m) +
                     " m is outside 0.003 to 0.05 m");
  if (settings.smoothing_iterations < 0)
    throw InputError("avatar settings: smoothing_iterations must not be negative");
}

// Closer than this an arm meets the torso just under the armpit (the
// smooth union fuses gaps under about a centimetre, and the surfaces bulge
// towards each other before that): the armpit is found low, and the bust
// with it, up to 4% small at a 12 mm gap, under 1.5% from 20 mm
// (tests/avatar/posed_avatar_test.cpp).
constexpr double kMinArmClearance = 0.020;  // m

void refuse_fused_arms(const BodyMeasurements& m, const AvatarPose& pose, const BodyModel& body) {
  const double gap = body.arm_clearance();
  if (gap >= kMinArmClearance) return;
  std::ostringstream message;
  message << "avatar pose: arm_angle_deg = " << pose.arm_angle_deg
          << " puts the arms against the torso for these measurements (narrowest gap "
          << std::lround(gap * 1000) << " mm)";
  for (double angle = 5 * std::ceil(pose.arm_angle_deg / 5 + 1e-9); angle <= 90; angle += 5) {
    AvatarPose wider = pose;
    wider.arm_angle_deg = angle;
    if (BodyModel(m, wider).arm_clearance() >= kMinArmClearance) {
      message << "; " << angle << " degrees keeps them apart";
      break;
    }
  }
  throw InputError(message.str());
}

// A grid over the body's bounds with two empty layers around it, so the
// surface closes inside the grid, its samples mirrored about x = 0 so the
// left and right halves come out the same.
ScalarGrid grid_around(const BodyModel& body, double cell) {
  ScalarGrid grid;
  grid.cell = cell;
  const Eigen::AlignedBox3d box = body.bounds();
  grid.origin = box.min() - Vector3d::Constant(2 * cell);
  const Vector3d extent = box.sizes() + Vector3d::Constant(4 * cell);
  grid.nx = static_cast<int>(std::ceil(extent.x() / cell)) + 1;
  grid.ny = static_cast<int>(std::ceil(extent.y() / cell)) + 1;
  grid.nz = static_cast<int>(std::ceil(extent.z() / cell)) + 1;
  grid.origin.x() = -0.5 * (grid.nx - 1) * cell;
  grid.values.resize(static_cast<size_t>(grid.nx) * static_cast<size_t>(grid.ny) *
                     static_cast<size_t>(grid.nz));
  return grid;
}

// Samples the field on the grid, coarse to fine: the field on a grid 4
// cells apart first; a coarse cell whose corners are all farther from the
// surface than twice its diagonal (a margin for the field being only about a
// distance) is filled by trilinear interpolation, which keeps the sign; only
// cells near the surface are sampled finely.
void sample_field(const BodyModel& body, ScalarGrid& grid) {
  std::vector<Section> sections(static_cast<size_t>(grid.ny));
  for (int j = 0; j < grid.ny; ++j)
    sections[static_cast<size_t>(j)] = body.section_at(grid.origin.y() + j * grid.cell);
  constexpr int kStep = 4;
  const int cnx = (grid.nx - 1) / kStep + 2, cny = (grid.ny - 1) / kStep + 2,
            cnz = (grid.nz - 1) / kStep + 2;
  auto coarse_index = [&](int i, int j, int k) {
    return static_cast<size_t>(i) +
           static_cast<size_t>(cnx) *
               (static_cast<size_t>(j) + static_cast<size_t>(cny) * static_cast<size_t>(k));
  };
  std::vector<float> coarse(static_cast<size_t>(cnx) * static_cast<size_t>(cny) *
                            static_cast<size_t>(cnz));
  tbb::parallel_for(0, cnz, [&](int k) {
    for (int j = 0; j < cny; ++j) {
      const Section section = body.section_at(grid.origin.y() + kStep * j * grid.cell);
      for (int i = 0; i < cnx; ++i)
        coarse[coarse_index(i, j, k)] = static_cast<float>(
            body.value(grid.origin + kStep * grid.cell * Vector3d(i, j, k), section));
    }
  });
  const double far = 2.0 * std::sqrt(3.0) * kStep * grid.cell;
  std::vector<char> near(coarse.size(), 0);
  for (int k = 0; k + 1 < cnz; ++k)
    for (int j = 0; j + 1 < cny; ++j)
      for (int i = 0; i + 1 < cnx; ++i) {
        bool all_far = true;
        for (int c = 0; c < 8 && all_far; ++c)
          all_far =
              std::abs(coarse[coarse_index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))]) >
              far;
        near[coarse_index(i, j, k)] = all_far ? 0 : 1;
      }
  tbb::parallel_for(0, grid.nz, [&](int k) {
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        const bool boundary =
            i == 0 || j == 0 || k == 0 || i == grid.nx - 1 || j == grid.ny - 1 || k == grid.nz - 1;
        const int ci = i / kStep, cj = j / kStep, ck = k / kStep;
        double v = 1.0;
        if (boundary) {
          v = 1.0;
        } else if (near[coarse_index(ci, cj, ck)]) {
          v = body.value(grid.origin + grid.cell * Vector3d(i, j, k),
                         sections[static_cast<size_t>(j)]);
        } else {
          const double fx = static_cast<double>(i - ci * kStep) / kStep,
                       fy = static_cast<double>(j - cj * kStep) / kStep,
                       fz = static_cast<double>(k - ck * kStep) / kStep;
          v = 0;
          for (int c = 0; c < 8; ++c)
            v += ((c & 1) ? fx : 1 - fx) * (((c >> 1) & 1) ? fy : 1 - fy) *
                 (((c >> 2) & 1) ? fz : 1 - fz) *
                 coarse[coarse_index(ci + (c & 1), cj + ((c >> 1) & 1), ck + ((c >> 2) & 1))];
        }
        // A zero sample counts as outside; keep values away from it so no
        // vertex lands exactly on a grid point (no zero-area triangles).
        if (std::abs(v) < 1e-7) v = 1e-7;
        grid.values[static_cast<size_t>(i) +
                    static_cast<size_t>(grid.nx) *
                        (static_cast<size_t>(j) +
                         static_cast<size_t>(grid.ny) * static_cast<size_t>(k))] =
            static_cast<float>(v);
      }
  });
}

// Where two parts of the body nearly touch (the armpits), the grid can open
// a tunnel between them; a body is a sphere-like surface (Euler
// characteristic V − F/2 = 2 for a closed triangle mesh), so a grid shifted
// by a third of a cell is tried when it is not.
TriangleMesh polygonize_body(const BodyModel& body, double cell) {
  ScalarGrid grid = grid_around(body, cell);
  const Vector3d base_origin = grid.origin;
  TriangleMesh mesh;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const double shift = attempt * cell / 3;
    grid.origin = base_origin + Vector3d(0, shift, shift);
    sample_field(body, grid);
    mesh = polygonize(grid);
    keep_largest_component(mesh);
    if (2 * mesh.vertex_count() - mesh.triangle_count() == 4) break;
  }
  return mesh;
}

// Smoothing evens out the triangles; Newton steps along the field's gradient
// (forward differences) put the vertices back on the surface, so girths and
// heights are the model's, not the grid's. Alternating the two leaves no
// trace of the grid's layers: the full smoothing and two Newton steps, then
// a light smoothing (a third) and one step.
void settle_on_surface(TriangleMesh& mesh, const BodyModel& body, const AvatarSettings& settings) {
  const double cell = settings.resolution_m;
  auto project = [&](int steps) {
    tbb::parallel_for(size_t{0}, mesh.positions.size(), [&](size_t v) {
      Vector3d& p = mesh.positions[v];
      const double e = 0.05 * cell;
      auto f = [&](const Vector3d& q) { return body.value(q, body.section_at(q.y())); };
      for (int it = 0; it < steps; ++it) {
        const double value = f(p);
        Vector3d gradient;
        for (int a = 0; a < 3; ++a) gradient[a] = (f(p + e * Vector3d::Unit(a)) - value) / e;
        const double g2 = gradient.squaredNorm();
        if (!(g2 > 1e-6)) break;
        const Vector3d move = (value / g2) * gradient;
        if (move.norm() > 0.5 * cell) break;  // far from the surface: leave it as smoothed
        p -= move;
      }
    });
  };
  taubin_smooth(mesh, settings.smoothing_iterations);
  project(2);
  taubin_smooth(mesh, (settings.smoothing_iterations + 2) / 3);
  project(1);
}

// Feet at y = 0 and the top of the head at the measured height less the
// soles' lift exactly (the grid and the smoothing move them by under a
// millimetre or two), the box centred on x = z = 0; the joints move with
// the mesh.
void stand_in_frame(Avatar& avatar, const BodyModel& body, double height_m) {
  const Eigen::AlignedBox3d b = mesh_bounds(avatar.mesh);
  const double y_scale = (height_m - body.sole_lift()) / b.sizes().y();
  const Vector3d centre = b.center();
  auto place = [&](const Vector3d& p) {
    return Vector3d(p.x() - centre.x(), (p.y() - b.min().y()) * y_scale, p.z() - centre.z());
  };
  for (Vector3d& p : avatar.mesh.positions) p = place(p);
  for (const auto& [name, joint] : body.joints()) avatar.joints[name] = place(joint);
  avatar.mesh.normals = vertex_normals(avatar.mesh);
}

}  // namespace

std::span<const AvatarSize> avatar_sizes() {
  static const std::vector<AvatarSize> sizes = build_sizes();
  return sizes;
}

const AvatarSize& avatar_size(std::string_view name) {
  for (const AvatarSize& size : avatar_sizes())
    if (size.name == name) return size;
  std::string names;
  for (const AvatarSize& size : avatar_sizes()) names += (names.empty() ? "" : ", ") + size.name;
  throw InputError("unknown avatar size \"" + std::string(name) + "\"; the sizes are " + names);
}

Avatar make_posed_avatar(const BodyMeasurements& m, const AvatarPose& pose,
                         const AvatarSettings& settings) {
  validate(m);
  validate(pose, settings);
  const BodyModel body(m, pose);
  refuse_fused_arms(m, pose, body);
  Avatar avatar;
  avatar.arm_clearance_m = body.arm_clearance();
  avatar.mesh = polygonize_body(body, settings.resolution_m);
  settle_on_surface(avatar.mesh, body, settings);
  stand_in_frame(avatar, body, m.height / 100);
  return avatar;
}

TriangleMesh make_avatar(const BodyMeasurements& m, const AvatarSettings& settings) {
  return make_posed_avatar(m, AvatarPose{}, settings).mesh;
}

}  // namespace toile
