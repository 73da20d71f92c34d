#pragma once
// The cloth solver: the paper's explicit mass-spring integrator with Provot's
// length correction, and an XPBD solver that stays stable at large steps, over
// the same model, fabric, springs and constraint points. One step() reads on
// one screen (cloth_solver.cpp): predict → hold constraint points → solve
// constraints → correct lengths → collide → update velocities.

#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "toile/collide/collider.hpp"
#include "toile/collide/self_collider.hpp"
#include "toile/sim/cloth_model.hpp"
#include "toile/sim/cloth_state.hpp"
#include "toile/sim/fabric_properties.hpp"

namespace toile {

enum class Integrator {
  /// The paper's (docs/paper.md §3): spring forces and symplectic Euler
  /// (v += h·F/m, then x += h·v), with Provot's length correction.
  kExplicit,
  /// XPBD distance constraints, one iteration per substep (Macklin et al.
  /// 2016, 2019), compliance 1/stiffness of the same springs.
  kXpbd,
};

struct SolverSettings {
  Integrator integrator = Integrator::kXpbd;
  double time_step = 1.0 / 60.0;  ///< s advanced by one step()
  /// Substeps per step. The explicit integrator is stable only while
  /// time_step / substeps stays below explicit_time_step_limit().
  int substeps = 10;
  Eigen::Vector3d gravity{0.0, -9.81, 0.0};  ///< m/s²
  double drag = 0.0;            ///< air drag (1/s): each substep scales velocities by 1 − drag·h
  double stretch_limit = 0.10;  ///< Provot's critical deformation rate τc
  int length_correction_iterations = 100;  ///< cap on Provot's passes per substep
  double seam_stiffness = 50.0;            ///< N/m of each seam spring
  /// m: a seam pair closer than this is held closed, as a sewn seam does
  /// not stretch: after the length correction of each substep its two
  /// particles go to their mass-weighted middle. The seam springs pull the
  /// pairs this close; the cloth around them then gives, not the seam.
  /// 0: seams are springs only, as in the paper.
  double seam_capture = 0.0;
  double max_speed = 50.0;  ///< m/s; a faster or non-finite particle stops the run
  /// m: the distance the cloth keeps from itself (SelfCollider), each
  /// particle from every triangle it is not a corner of; 0: the cloth may
  /// pass through itself.
  double self_collision_thickness = 0.0;
  /// With self-collision: garments worn one over another as one cloth
  /// (SelfCollisionLayers; empty: one garment).
  SelfCollisionLayers self_collision_layers;
};

/// What a step applies. The paper's sewing alternates the two phases below
/// (docs/paper.md §3.3); draping is a load phase.
struct StepMode {
  bool gravity = true;
  bool hold_constraints = true;   ///< hold constraint points at their targets
  bool length_correction = true;  ///< Provot's correction after each substep
};
inline constexpr StepMode kLoadPhase{true, true, true};
inline constexpr StepMode kUnloadPhase{false, false, false};

enum class StepStatus { kOk, kNotFinite, kTooFast };

/// The stability guard's verdict on a step.
struct StepReport {
  StepStatus status = StepStatus::kOk;
  int step = 0;        ///< which step, counting the solver's first as 1
  int particle = -1;   ///< the lowest-index particle that failed; −1 when ok
  double speed = 0.0;  ///< its speed (m/s; NaN when not finite)
  bool ok() const { return status == StepStatus::kOk; }
};

/// The stiffness (N/m) the solvers give a spring. The fabric's stiffnesses
/// are membrane values and the model's springs come from a square grid
/// (docs/paper.md §3.1), so:
///  - structural: a spring carries a strip as wide as it is long, so its
///    stiffness is the membrane's, warp_share · warp + (1 − warp_share) · weft;
///  - shear: the two diagonal springs of a square cell, each of stiffness G,
///    store ½ G γ² per unit area under a shear strain γ, so G is the shear
///    stiffness;
///  - bending: bending rigidity / rest length² (dimensional analysis; an
///    engineering choice, since a spring two particles long resists bending
///    only to second order);
///  - seam: `seam_stiffness`.
double spring_stiffness(const Spring& spring, const FabricProperties& fabric,
                        double seam_stiffness);

class ClothSolver {
 public:
  /// Checks model, fabrics and settings (InputError naming the problem) and
  /// starts from make_cloth_state(model, fabrics). The model's seam sliders
  /// pull like seam springs while the model still has seam pairs to sew
  /// (held exactly once closer than the seam capture distance), and hold
  /// exactly once it has none (sewn and merged). Each spring takes its
  /// piece's stiffness and damping, each particle its pieces' mass; the
  /// colliders see one contact for the cloth: the thickest piece's
  /// thickness (no piece comes nearer the body than its own) and the mean
  /// friction of the particles' pieces.
  ClothSolver(const ClothModel& model, const FabricsByPiece& fabrics,
              const SolverSettings& settings);

  /// Adds an obstacle; it must outlive the solver.
  void add_collider(Collider& collider);

  /// Advances settings.time_step in settings.substeps substeps. After the
  /// step, the stability guard checks every particle: a non-finite position
  /// or velocity, or a speed above settings.max_speed, puts the state back to
  /// where it was before the step and returns the failure; from then on
  /// step() returns that failure again without moving.
  StepReport step(const StepMode& mode = kLoadPhase);

  const ClothState& state() const { return state_; }
  /// Positions and velocities may be changed between steps.
  ClothState& state() { return state_; }

  /// Moves constraint point `constraint` (an index into the model's
  /// constraints) to `position` (m), as the paper adjusts constraint points
  /// between load phases. Throws InputError for an index out of range or a
  /// non-finite position.
  void set_constraint_target(int constraint, const Eigen::Vector3d& position);

  double kinetic_energy() const;  ///< J
  double spring_energy() const;   ///< ½ k (l − l0)² over all springs (J)

  /// The explicit integrator's largest stable substep (s), estimated from the
  /// highest spring frequency ω² ≈ max over particles of 2 w Σ k (exact for
  /// a uniform chain) with the Rayleigh damping ζ = damping · ω / 2:
  /// h < (2/ω)(√(1 + ζ²) − ζ), the limit of central differences with
  /// damping (Belytschko, Liu & Moran, "Nonlinear Finite Elements for
  /// Continua and Structures", ch. 6). Take a safety factor.
  double explicit_time_step_limit() const;

  int steps() const { return steps_; }

  /// Leaves particles free of the self-collision (SelfCollider::set_free):
  /// it keeps a cloth from passing through itself, and so would keep one
  /// that is through itself so; the caller frees the particles around the
  /// crossings until the cloth has come out of them. Nothing without a
  /// self-collision thickness.
  void set_self_collision_free(std::vector<char> free);

 private:
  struct SolverSpring {
    int a, b;
    double rest_length;  // m
    double stiffness;    // N/m
    double alpha_tilde;  // XPBD: compliance / h² = 1 / (stiffness · h²) (1/kg)
    double damping;      // s (Rayleigh), its piece's fabric's
    bool limited;        // structural: subject to Provot's correction
  };
  // The particles of a chain of seam pairs, which all become one point: two
  // for most, three or four where pieces meet at a corner (an underarm).
  struct SeamKnot {
    std::vector<int> particles;
    std::vector<std::pair<int, int>> links;  // its seam pairs
  };

  void accumulate_spring_forces();
  void predict(double h, const StepMode& mode);
  void hold_constraint_points();
  void project_springs(double h);
  void correct_lengths();
  void close_captured_seams();
  void project_sliders();
  void collide();
  void update_velocities(double h);
  StepReport check_state() const;

  template <class Body>
  void for_each_spring_by_color(const Body& body);

  SolverSettings settings_;
  ContactParams contact_;
  std::vector<SolverSpring> springs_;  // sorted by colour
  std::vector<std::size_t>
      color_begin_;  // springs_ of colour c: [color_begin_[c], color_begin_[c + 1])
  std::vector<SeamKnot> seam_knots_;  // the seam springs' particles
  std::vector<SeamSlider> sliders_;
  bool sliders_hold_ = false;        // the model is merged: sliders hold exactly
  double slider_alpha_tilde_ = 0.0;  // while sewing: a seam spring's compliance / h²
  std::vector<ConstraintTarget> constraints_;
  std::vector<Collider*> colliders_;
  std::optional<SelfCollider> self_collider_;
  ClothState state_, last_good_;
  std::vector<double> weights_;          // inverse masses in this step: held points get 0
  std::vector<Eigen::Vector3d> forces_;  // explicit integrator: spring forces (N)
  int steps_ = 0;
  std::optional<StepReport> failure_;
};

}  // namespace toile
