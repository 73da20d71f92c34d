#pragma once
// Obstacles the cloth must not enter. The solver calls every collider once per
// substep, after the constraints and before the velocities are updated, with
// where each particle was at the start of the substep and where it is about
// to go; a collider moves the predicted positions out of its obstacle and
// applies friction there. Velocities follow from the corrected positions, so
// a contact that stops a particle also stops its velocity (Müller et al. 2007,
// "Position based dynamics"). The body collider (octree over the body's
// triangles, continuous point–triangle test, docs/paper.md §4.1) is one.

#include <span>

#include <Eigen/Core>

namespace toile {

/// What the cloth brings to a contact: from its fabric.
struct ContactParams {
  double offset = 0.0;    ///< distance the cloth keeps from the surface (m): half its thickness
  double friction = 0.0;  ///< Coulomb coefficient
};

/// The positional Coulomb friction of every collider (Macklin et al. 2014,
/// "Unified particle physics for real-time applications"): with `depth` the
/// distance (m) the contact pushed p out along the unit normal n, a
/// tangential displacement since `start` shorter than friction · depth is
/// cancelled (static friction), a longer one shortened by friction · depth
/// (kinetic friction).
inline void apply_contact_friction(Eigen::Vector3d& p, const Eigen::Vector3d& start,
                                   const Eigen::Vector3d& n, double depth, double friction) {
  Eigen::Vector3d tangential = p - start;
  tangential -= tangential.dot(n) * n;
  const double slide = tangential.norm();
  const double grip = friction * depth;
  p -= slide <= grip ? tangential : Eigen::Vector3d(tangential * (grip / slide));
}

class Collider {
 public:
  virtual ~Collider() = default;
  /// Corrects `predicted` (m) in place for particles that would end inside
  /// the obstacle or closer than contact.offset to it; `previous` (m) are the
  /// positions at the start of the substep. Particles with inverse mass 0 are
  /// left alone. The solver calls it from one thread; an implementation may
  /// parallelize inside, as long as its result does not depend on the
  /// scheduling, and may keep state from call to call (BodyCollider's
  /// per-particle caches), so a collider serves one cloth at a time.
  virtual void resolve(std::span<const Eigen::Vector3d> previous,
                       std::span<Eigen::Vector3d> predicted, std::span<const double> inverse_masses,
                       const ContactParams& contact) = 0;
};

/// The floor y = height (m), solid below.
class PlaneCollider final : public Collider {
 public:
  explicit PlaneCollider(double height) : height_(height) {}

  /// Lifts every particle below height + offset onto it, then applies
  /// friction to its tangential motion over the substep
  /// (apply_contact_friction).
  void resolve(std::span<const Eigen::Vector3d> previous, std::span<Eigen::Vector3d> predicted,
               std::span<const double> inverse_masses, const ContactParams& contact) override;

 private:
  double height_;
};

}  // namespace toile
