// The shapes the avatar's body is made of (body_model.hpp): limbs, torso
// sections and the curves through them.

#include <array>
#include <cmath>

#include "toile/avatar/body_model.hpp"

namespace toile::avatar_model {

Limb make_limb(const std::vector<Vector3d>& world_points, const std::vector<double>& radii,
               double margin, const Vector3d& flat_axis, double flatness) {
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

}  // namespace toile::avatar_model
