#include "toile/drape/fit_map.hpp"

#include <algorithm>
#include <cmath>

namespace toile {

double spring_strain(const ClothModel& cloth, const Spring& spring) {
  const Eigen::Vector3d& a = cloth.positions[static_cast<std::size_t>(spring.a)];
  const Eigen::Vector3d& b = cloth.positions[static_cast<std::size_t>(spring.b)];
  return (b - a).norm() / spring.rest_length - 1.0;
}

std::vector<double> particle_strain(const ClothModel& cloth) {
  std::vector<double> strain(cloth.positions.size(), 0.0);
  for (const Spring& s : cloth.springs) {
    if (s.kind != SpringKind::kStructural) continue;
    const double e = spring_strain(cloth, s);
    for (const auto p : {static_cast<std::size_t>(s.a), static_cast<std::size_t>(s.b)}) {
      if (std::abs(e) > std::abs(strain[p])) strain[p] = e;
    }
  }
  return strain;
}

Eigen::Vector3f fit_map_colour(double strain, double full_scale) {
  if (std::isnan(strain)) return {1.0f, 0.0f, 1.0f};
  // Within a percent of the rest length a fabric looks as cut: no colour.
  constexpr double kNeutral = 0.01;
  const double t = std::clamp((std::abs(strain) - kNeutral) / (full_scale - kNeutral), 0.0, 1.0);
  const auto fade = static_cast<float>(1.0 - 0.92 * t);  // the other channels, toward 8%
  const Eigen::Vector3f white(0.85f, 0.85f, 0.85f);
  if (t == 0.0) return white;
  return strain > 0 ? Eigen::Vector3f(0.9f, 0.85f * fade, 0.85f * fade)
                    : Eigen::Vector3f(0.85f * fade, 0.85f * fade, 0.9f);
}

void paint_fit_map(render::SceneMesh& garment, const std::vector<double>& strain,
                   const std::vector<int>& particle_of_vertex) {
  garment.base_color = Eigen::Vector3f::Ones();
  garment.colors.clear();
  for (const int p : particle_of_vertex) {
    const Eigen::Vector3f c = fit_map_colour(strain[static_cast<std::size_t>(p)], kFitMapFullScale);
    garment.colors.insert(garment.colors.end(), {c.x(), c.y(), c.z()});
  }
}

}  // namespace toile
