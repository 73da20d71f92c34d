#pragma once
// Simulation state as flat arrays (Ten Minute Physics; Bender's PBD library):
// one entry per particle in each array, no particle objects.

#include <vector>

#include <Eigen/Core>

#include "toile/sim/cloth_model.hpp"
#include "toile/sim/fabric_properties.hpp"

namespace toile {

struct ClothState {
  std::vector<Eigen::Vector3d> positions;           ///< m
  std::vector<Eigen::Vector3d> previous_positions;  ///< m, at the start of the last substep
  std::vector<Eigen::Vector3d> velocities;          ///< m/s
  std::vector<double> inverse_masses;               ///< 1/kg; 0 for fixed particles
};

/// Each particle's mass (kg): a third of each adjacent triangle's rest area
/// (as particle_areas()) times the areal density (g/m²) of the triangle's
/// piece's fabric.
std::vector<double> particle_masses(const ClothModel& model, const FabricsByPiece& fabrics);

/// The state a simulation of `model` starts from: the model's positions, at
/// rest, with the masses of its pieces' fabrics; fixed particles get inverse
/// mass 0. The model must be valid (validate_cloth_model()).
ClothState make_cloth_state(const ClothModel& model, const FabricsByPiece& fabrics);

}  // namespace toile
