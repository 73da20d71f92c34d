#include "toile/sim/cloth_state.hpp"

#include <algorithm>

namespace toile {

std::vector<double> particle_masses(const ClothModel& model, const FabricsByPiece& fabrics) {
  std::vector<double> masses(model.positions.size(), 0.0);
  for (const Triangle& t : model.triangles) {
    const int piece = std::max({model.piece[static_cast<std::size_t>(t.v[0])],
                                model.piece[static_cast<std::size_t>(t.v[1])],
                                model.piece[static_cast<std::size_t>(t.v[2])]});
    const double third = rest_area(t) / 3.0 * fabrics.of_piece(piece).areal_density * 1e-3;
    for (int v : t.v) masses[static_cast<std::size_t>(v)] += third;
  }
  return masses;
}

ClothState make_cloth_state(const ClothModel& model, const FabricsByPiece& fabrics) {
  ClothState state;
  state.positions = model.positions;
  state.previous_positions = model.positions;
  state.velocities.assign(model.positions.size(), Eigen::Vector3d::Zero());
  const std::vector<double> masses = particle_masses(model, fabrics);
  state.inverse_masses.resize(masses.size());
  for (std::size_t i = 0; i < masses.size(); ++i) {
    state.inverse_masses[i] = masses[i] > 0.0 ? 1.0 / masses[i] : 0.0;
  }
  for (int f : model.fixed) state.inverse_masses[f] = 0.0;
  return state;
}

}  // namespace toile
