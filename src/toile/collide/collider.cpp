#include "toile/collide/collider.hpp"

namespace toile {

void PlaneCollider::resolve(std::span<const Eigen::Vector3d> previous,
                            std::span<Eigen::Vector3d> predicted,
                            std::span<const double> inverse_masses,
                            const ContactParams& contact) const {
  const double floor = height_ + contact.offset;
  for (std::size_t i = 0; i < predicted.size(); ++i) {
    Eigen::Vector3d& p = predicted[i];
    if (inverse_masses[i] == 0.0 || p.y() >= floor) continue;
    const double depth = floor - p.y();
    p.y() = floor;
    Eigen::Vector3d tangential = p - previous[i];
    tangential.y() = 0.0;
    const double slide = tangential.norm();
    const double grip = contact.friction * depth;
    p -= slide <= grip ? tangential : tangential * (grip / slide);
  }
}

}  // namespace toile
