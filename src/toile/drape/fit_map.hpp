#pragma once
// The fit map: how much each part of a draped garment is stretched, as
// CLO3D's and Marvelous Designer's strain maps show it, for renders and the
// studio's 3D view.

#include <vector>

#include <Eigen/Core>

#include "toile/render/scene_renderer.hpp"
#include "toile/sim/cloth_model.hpp"

namespace toile {

/// A spring's strain (l − l0) / l0 where the cloth is now.
double spring_strain(const ClothModel& cloth, const Spring& spring);

/// Each particle's strain: of the structural springs at it, the strain
/// (l − l0) / l0 of largest magnitude, positive stretched, negative
/// compressed; 0 for a particle without structural springs.
std::vector<double> particle_strain(const ClothModel& cloth);

/// The strain at which the fit map's colours saturate: the 10% Provot's
/// correction allows.
inline constexpr double kFitMapFullScale = 0.10;

/// The colour (linear RGB, 0..1) of `strain` on the fit map: white within
/// ±1%, then toward red for stretch and blue for compression, saturated at
/// ±full_scale (> 0). NaN: magenta, so a fault shows.
Eigen::Vector3f fit_map_colour(double strain, double full_scale);

/// Paints a garment's scene mesh as the fit map: white base colour, each
/// vertex the colour of its particle's strain (particle_of_vertex from
/// garment_mesh), saturated at kFitMapFullScale.
void paint_fit_map(render::SceneMesh& garment, const std::vector<double>& strain,
                   const std::vector<int>& particle_of_vertex);

}  // namespace toile
