#include "toile/avatar/avatar.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include <tbb/parallel_for.h>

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
class BodyModel {
 public:
  explicit BodyModel(const BodyMeasurements& cm);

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

  double bottom_ = 0, top_ = 0;
  MonotoneCubic half_width_, front_, back_, centre_z_;
  std::vector<Limb> breasts_, core_limbs_, legs_, arms_;
  Eigen::AlignedBox3d bounds_;
};

BodyModel::BodyModel(const BodyMeasurements& cm) {
  const double H = cm.height / 100;
  const double s = H / 1.68;  // scale for what no measurement gives (head, hands, feet)
  auto radius = [](double girth_cm) { return girth_cm / 100 / (2 * kPi); };
  const double r_neck = radius(cm.neck), r_upper_arm = radius(cm.upper_arm),
               r_wrist = radius(cm.wrist);
  const double r_thigh = radius(cm.thigh), r_knee = radius(cm.knee), r_calf = radius(cm.calf),
               r_ankle = radius(cm.ankle);
  const double shoulder_x = cm.shoulder_width / 200;
  const bool female = cm.female;

  // Heights: the crotch from the inseam, the rest in proportion to the height
  // (typical adult proportions; Drillis & Contini 1966 give the same ratios
  // within 1–2% of the height).
  const double y_crotch = cm.inseam / 100;
  const double y_hip = y_crotch + 0.05 * H;
  const double y_waist = (female ? 0.625 : 0.61) * H;
  const double y_underbust = (female ? 0.675 : 0.69) * H, y_bust = 0.72 * H, y_armpit = 0.745 * H;
  const double y_shoulder = 0.818 * H, y_neck_base = 0.830 * H;
  const double y_knee = 0.285 * H, y_calf = 0.205 * H, y_ankle = 0.045 * H;

  // Key sections; girths are matched below, after the limbs are in place.
  const double hip_front = 0.62, hip_back = female ? 0.80 : 0.72;
  std::vector<KeySection> keys = {
      {y_crotch + 0.006 * H, 0, 0.5, 0.6, 0.0, 0},
      {y_crotch + 0.025 * H, 0, 0.55, 0.70, -0.005, 0},
      {y_hip, 0, hip_front, hip_back, -0.005, cm.hip / 100},
      {y_waist, 0, 0.68, 0.70, 0.0, cm.waist / 100},
      {y_underbust, 0, 0.68, 0.66, 0.0, cm.underbust / 100},
      {y_bust, 0, female ? 0.66 : 0.66, 0.62, 0.0, cm.bust / 100},
      // Above the bust the chest narrows under the shoulders (men's shoulders
      // reach farther beyond the chest).
      {y_armpit, (female ? 0.40 : 0.355) * cm.shoulder_width / 100, 0.62, 0.62, -0.005, 0},
      {y_shoulder - 0.03 * H, (female ? 0.37 : 0.33) * cm.shoulder_width / 100, 0.50, 0.55, -0.012,
       0},
      {y_neck_base, 1.55 * r_neck, 0.75, 0.85, -0.018, 0},
      {y_neck_base + 0.02 * H, 0.8 * r_neck, 1.0, 1.0, -0.015, 0},
  };
  for (KeySection& k : keys)
    if (k.girth > 0) k.half_width = k.girth / unit_section_perimeter(k.front, k.back);
  keys[0].half_width = 0.30 * keys[2].half_width;  // the crotch closes under the legs
  keys[1].half_width = 0.86 * keys[2].half_width;

  // Neck, head, jaw and the shoulder slopes join the torso.
  const double margin = kCoreBlend;
  core_limbs_.push_back(make_limb(
      {Vector3d(0, y_neck_base - 0.012 * H, -0.018 * s), Vector3d(0, H - 0.155 * s, -0.005 * s)},
      {r_neck, r_neck}, margin));
  // Ellipsoids: unit spheres in a space scaled per axis.
  auto ellipsoid = [&](const Vector3d& centre, const Vector3d& semi_axes) {
    Limb e;
    e.anchor = centre;
    e.squash = semi_axes.cwiseInverse().asDiagonal();
    e.unsquash = semi_axes.minCoeff();
    e.points = {Vector3d::Zero(), Vector3d(1e-6, 0, 0)};
    e.radii = {1.0, 1.0};
    e.box = Eigen::AlignedBox3d(centre - semi_axes - Vector3d::Constant(margin),
                                centre + semi_axes + Vector3d::Constant(margin));
    return e;
  };
  core_limbs_.push_back(
      ellipsoid(Vector3d(0, H - 0.115 * s, 0.008 * s), Vector3d(0.073, 0.115, 0.094) * s));
  core_limbs_.push_back(
      ellipsoid(Vector3d(0, H - 0.180 * s, 0.030 * s), Vector3d(0.050, 0.042, 0.056) * s));
  if (female) {
    // Breasts: ellipsoids on the chest, sized by the cup (bust − underbust),
    // blended widely so they sit on the chest without a ledge.
    const double cup = std::clamp((cm.bust - cm.underbust) / 13.0, 0.6, 1.6);
    const double r = 0.058 * s * std::sqrt(cup);
    const double chest_front = 0.66 * keys[5].half_width;
    for (int side : {1, -1})
      breasts_.push_back(ellipsoid(Vector3d(side * 0.29 * keys[5].half_width * 2,
                                            y_bust - 0.004 * H, chest_front - 0.55 * r),
                                   Vector3d(r, 0.92 * r, 0.78 * r)));
  }
  const double r_shoulder = 0.042 * s;
  for (int side : {1, -1}) {
    core_limbs_.push_back(
        make_limb({Vector3d(side * 0.9 * r_neck, y_neck_base - 0.008 * H, -0.016 * s),
                   Vector3d(side * (shoulder_x - r_shoulder), y_shoulder - r_shoulder, -0.012 * s)},
                  {0.9 * r_neck, r_shoulder}, margin));
  }

  // Legs: hip joint, thigh, knee, calf (behind the shin line), ankle, foot.
  // The hip joints sit far enough apart that the thighs do not touch.
  // Thighs are oval, narrower side to side than front to back (flatness
  // 0.9 along x); the round-cone radius keeps each girth (ellipse perimeter
  // ≈ π (a + b)).
  constexpr double kLegFlatness = 0.9;
  const double leg_radius = 2.0 / (1.0 + kLegFlatness);
  const double hip_x = kLegFlatness * leg_radius * r_thigh + 0.012;
  for (int side : {1, -1}) {
    auto at = [&](double x_factor, double y, double z) {
      return Vector3d(side * hip_x * x_factor, y, z);
    };
    std::vector<Vector3d> points = {at(1.0, y_crotch + 0.05 * H, -0.005),
                                    at(0.98, y_crotch - 0.025 * H, -0.004),
                                    at(0.93, 0.5 * (y_crotch + y_knee), 0.0),
                                    at(0.88, y_knee, 0.008),
                                    at(0.86, y_calf, -0.012 * s),
                                    at(0.83, 0.075 * H, -0.012 * s),
                                    at(0.82, y_ankle, -0.012 * s)};
    std::vector<double> radii = {1.02 * r_thigh, r_thigh, 1.02 * 0.5 * (r_thigh + r_knee),
                                 r_knee,         r_calf,  r_ankle,
                                 1.15 * r_ankle};
    for (double& r : radii) r *= leg_radius;
    resample_chain(points, radii, 18);
    legs_.push_back(make_limb(points, radii, kLegBlend, Vector3d::UnitX(), kLegFlatness));
    const double ankle_x = side * hip_x * 0.82;
    const double flat = 0.75;
    legs_.push_back(make_limb({Vector3d(ankle_x, 0.75 * 0.036 * s, -0.05 * s),
                               Vector3d(ankle_x + side * 0.012 * s, 0.75 * 0.038 * s, 0.11 * s),
                               Vector3d(ankle_x + side * 0.018 * s, 0.75 * 0.022 * s, 0.175 * s)},
                              {0.036 * s, 0.038 * s, 0.022 * s}, kLegBlend, Vector3d::UnitY(),
                              flat));
  }

  // Arms in an A-pose 40° from vertical; the forearm turns slightly forward.
  const double arm_angle = 40.0 * kPi / 180.0;
  for (int side : {1, -1}) {
    const Vector3d down(side * std::sin(arm_angle), -std::cos(arm_angle), 0.0);
    const Vector3d joint(side * (shoulder_x - 0.7 * r_upper_arm), y_shoulder - r_upper_arm,
                         -0.012 * s);
    const double arm = cm.arm_length / 100;
    const double upper = 0.56 * arm - 0.3 * r_upper_arm, lower = arm - 0.56 * arm;
    const Vector3d elbow = joint + upper * down;
    const Vector3d forearm_dir = (down + Vector3d(0, 0, 0.15)).normalized();
    const Vector3d wrist = elbow + lower * forearm_dir;
    std::vector<Vector3d> points = {joint, joint + 0.35 * upper * down, elbow,
                                    elbow + 0.25 * lower * forearm_dir, wrist};
    std::vector<double> radii = {1.05 * r_upper_arm, r_upper_arm, 0.82 * r_upper_arm,
                                 0.88 * r_upper_arm, r_wrist};
    resample_chain(points, radii, 14);
    arms_.push_back(make_limb(points, radii, kArmBlend));
    // The armpit's fill: a cone from inside the chest's side to the top of
    // the upper arm makes the junction one solid (without it, arm and chest
    // can touch in front and behind and leave a tunnel between them).
    const double chest_side = (female ? 0.40 : 0.355) * cm.shoulder_width / 100;
    arms_.push_back(make_limb({Vector3d(side * 0.8 * chest_side, y_armpit + 0.02 * H, -0.012 * s),
                               joint + 0.3 * upper * down},
                              {r_upper_arm, r_upper_arm}, kArmBlend));
    // A mitt, flat across the palm (the palms face the thighs), and a thumb
    // pointing forward.
    const Vector3d palm_normal(std::cos(arm_angle) * side, std::sin(arm_angle), 0.0);
    arms_.push_back(make_limb({wrist, wrist + 0.045 * s * forearm_dir,
                               wrist + 0.095 * s * forearm_dir, wrist + 0.16 * s * forearm_dir},
                              {r_wrist, 0.042 * s, 0.041 * s, 0.028 * s}, kArmBlend, palm_normal,
                              0.5));
    arms_.push_back(make_limb({wrist + 0.03 * s * forearm_dir + Vector3d(0, 0, 0.012 * s),
                               wrist + 0.085 * s * forearm_dir + Vector3d(0, 0, 0.04 * s)},
                              {0.013 * s, 0.010 * s}, kArmBlend));
  }

  // Match the girths: scale each measured key section by target / measured,
  // a few rounds (neighbouring sections and limbs interact a little).
  set_profiles(keys);
  for (int round = 0; round < 4; ++round) {
    for (KeySection& k : keys)
      if (k.girth > 0) k.half_width *= k.girth / girth_at(k.y);
    set_profiles(keys);
  }

  for (const auto* group : {&breasts_, &core_limbs_, &legs_, &arms_})
    for (const Limb& limb : *group) bounds_.extend(limb.box);
  const double widest =
      std::max({keys[2].half_width * std::max(hip_front, hip_back), keys[5].half_width});
  bounds_.extend(Vector3d(-widest - 0.05, 0, -widest - 0.05));
  bounds_.extend(Vector3d(widest + 0.05, H, widest + 0.05));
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

TriangleMesh make_avatar(const BodyMeasurements& m, const AvatarSettings& settings) {
  validate(m);
  if (!(settings.resolution_m >= 0.003 && settings.resolution_m <= 0.05))
    throw InputError("avatar settings: resolution_m = " + std::to_string(settings.resolution_m) +
                     " m is outside 0.003 to 0.05 m");
  if (settings.smoothing_iterations < 0)
    throw InputError("avatar settings: smoothing_iterations must not be negative");
  const BodyModel body(m);

  ScalarGrid grid;
  grid.cell = settings.resolution_m;
  const Eigen::AlignedBox3d box = body.bounds();
  // Two empty layers around the body, so the surface closes inside the grid.
  grid.origin = box.min() - Vector3d::Constant(2 * grid.cell);
  const Vector3d extent = box.sizes() + Vector3d::Constant(4 * grid.cell);
  grid.nx = static_cast<int>(std::ceil(extent.x() / grid.cell)) + 1;
  grid.ny = static_cast<int>(std::ceil(extent.y() / grid.cell)) + 1;
  grid.nz = static_cast<int>(std::ceil(extent.z() / grid.cell)) + 1;
  // Samples mirrored about x = 0, so the left and right halves are the same.
  grid.origin.x() = -0.5 * (grid.nx - 1) * grid.cell;
  grid.values.resize(static_cast<size_t>(grid.nx) * static_cast<size_t>(grid.ny) *
                     static_cast<size_t>(grid.nz));
  const Vector3d base_origin = grid.origin;
  std::vector<Section> sections(static_cast<size_t>(grid.ny));
  auto polygonize_body = [&](double shift) {
    grid.origin = base_origin + Vector3d(0, shift, shift);
    for (int j = 0; j < grid.ny; ++j)
      sections[static_cast<size_t>(j)] = body.section_at(grid.origin.y() + j * grid.cell);
    // Coarse to fine: the field on a grid 4 cells apart first; a coarse cell
    // whose corners are all farther from the surface than twice its diagonal
    // (a margin for the field being only about a distance) is filled by
    // trilinear interpolation, which keeps the sign; only cells near the
    // surface are sampled finely.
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
        const double y = grid.origin.y() + kStep * j * grid.cell;
        const Section section = body.section_at(y);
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
          for (int c = 0; c < 8 && all_far; ++c) {
            const float v =
                coarse[coarse_index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
            all_far = std::abs(v) > far;
          }
          near[coarse_index(i, j, k)] = all_far ? 0 : 1;
        }
    tbb::parallel_for(0, grid.nz, [&](int k) {
      for (int j = 0; j < grid.ny; ++j)
        for (int i = 0; i < grid.nx; ++i) {
          const bool boundary = i == 0 || j == 0 || k == 0 || i == grid.nx - 1 ||
                                j == grid.ny - 1 || k == grid.nz - 1;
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

    TriangleMesh result = polygonize(grid);
    keep_largest_component(result);
    return result;
  };
  // Where two parts of the body nearly touch (the armpits), the grid can
  // open a tunnel between them; a body is a sphere-like surface (Euler
  // characteristic V − F/2 = 2 for a closed triangle mesh), so a grid
  // shifted by a third of a cell is tried when it is not.
  TriangleMesh mesh;
  for (int attempt = 0; attempt < 3; ++attempt) {
    mesh = polygonize_body(attempt * grid.cell / 3);
    if (2 * mesh.vertex_count() - mesh.triangle_count() == 4) break;
  }
  // Smoothing evens out the triangles; Newton steps along the field's
  // gradient (forward differences) put the vertices back on the surface, so
  // girths and heights are the model's, not the grid's. Alternating the two
  // leaves no trace of the grid's layers.
  auto project = [&](int steps) {
    tbb::parallel_for(size_t{0}, mesh.positions.size(), [&](size_t v) {
      Vector3d& p = mesh.positions[v];
      const double e = 0.05 * grid.cell;
      auto f = [&](const Vector3d& q) { return body.value(q, body.section_at(q.y())); };
      for (int it = 0; it < steps; ++it) {
        const double value = f(p);
        Vector3d gradient;
        for (int a = 0; a < 3; ++a) gradient[a] = (f(p + e * Vector3d::Unit(a)) - value) / e;
        const double g2 = gradient.squaredNorm();
        if (!(g2 > 1e-6)) break;
        const Vector3d move = (value / g2) * gradient;
        if (move.norm() > 0.5 * grid.cell) break;  // far from the surface: leave it as smoothed
        p -= move;
      }
    });
  };
  // Two rounds: the full smoothing and two Newton steps, then a light
  // smoothing (a third) and one step.
  taubin_smooth(mesh, settings.smoothing_iterations);
  project(2);
  taubin_smooth(mesh, (settings.smoothing_iterations + 2) / 3);
  project(1);

  // Feet at y = 0 and the top of the head at the measured height exactly (the
  // grid and the smoothing move them by under a millimetre or two), the box
  // centred on x = z = 0.
  const Eigen::AlignedBox3d b = mesh_bounds(mesh);
  const double H = m.height / 100;
  const double y_scale = H / b.sizes().y();
  const Vector3d centre = b.center();
  for (Vector3d& p : mesh.positions)
    p = Vector3d(p.x() - centre.x(), (p.y() - b.min().y()) * y_scale, p.z() - centre.z());
  mesh.normals = vertex_normals(mesh);
  return mesh;
}

}  // namespace toile
