#include "toile/collide/collider.hpp"

namespace toile {

void PlaneCollider::resolve(std::span<const Eigen::Vector3d> previous,
                            std::span<Eigen::Vector3d> predicted,
                            std::span<const double> inverse_masses, const ContactParams& contact) {
  const double floor = height_ + contact.offset;
  for (std::size_t i = 0; i < predicted.size(); ++i) {
    Eigen::Vector3d& p = predicted[i];
    if (inverse_masses[i] == 0.0 || p.y() >= floor) continue;
    const double depth = floor - p.y();
    p.y() = floor;
    apply_contact_friction(p, previous[i], Eigen::Vector3d::UnitY(), depth, contact.friction);
  }
}

}  // namespace toile
