#include "toile/sim/cloth_solver.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "toile/disjoint_sets.hpp"
#include "toile/error.hpp"
#include "toile/sim/constraints.hpp"
#include "toile/sim/spring_coloring.hpp"

namespace toile {

namespace {

// Indices per task: large enough that a task outweighs TBB's scheduling,
// small enough that 10k-particle cloths use both cores.
constexpr std::size_t kGrain = 1024;

template <class Body>
void parallel_for_index(std::size_t begin, std::size_t end, const Body& body) {
  if (end - begin <= kGrain) {  // one task's worth: skip the scheduler's cost (~1 µs)
    for (std::size_t i = begin; i != end; ++i) body(i);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, kGrain),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
                    });
}

void validate_settings(const SolverSettings& s) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("solver settings: " + what);
  };
  require(std::isfinite(s.time_step) && s.time_step > 0.0, "time step must be positive (s)");
  require(s.substeps >= 1, "substeps must be at least 1");
  require(s.gravity.allFinite(), "gravity must be finite");
  require(std::isfinite(s.drag) && s.drag >= 0.0 && s.drag * s.time_step / s.substeps < 1.0,
          "drag must be ≥ 0 and below 1 per substep (1/s)");
  require(std::isfinite(s.stretch_limit) && s.stretch_limit > 0.0,
          "stretch limit τc must be positive");
  require(s.length_correction_iterations >= 1, "length correction needs at least 1 iteration");
  require(std::isfinite(s.seam_stiffness) && s.seam_stiffness > 0.0,
          "seam stiffness must be positive (N/m)");
  require(std::isfinite(s.seam_capture) && s.seam_capture >= 0.0,
          "seam capture distance must be ≥ 0 (m)");
  require(std::isfinite(s.max_speed) && s.max_speed > 0.0, "max speed must be positive (m/s)");
  require(std::isfinite(s.self_collision_thickness) && s.self_collision_thickness >= 0.0,
          "self-collision thickness must be ≥ 0 (m)");
}

}  // namespace

double spring_stiffness(const Spring& spring, const FabricProperties& fabric,
                        double seam_stiffness) {
  switch (spring.kind) {
    case SpringKind::kStructural:
      return spring.warp_share * fabric.stretch_warp +
             (1.0 - spring.warp_share) * fabric.stretch_weft;
    case SpringKind::kShear:
      return fabric.shear;
    case SpringKind::kBending:
      return fabric.bending / (spring.rest_length * spring.rest_length);
    case SpringKind::kSeam:
      return seam_stiffness;
  }
  return 0.0;
}

namespace {

// The piece an element joining particles of two pieces belongs to: the
// higher (a particle welded at a seam keeps the lower piece's index).
int piece_of(const ClothModel& model, int a, int b) {
  return std::max(model.piece[static_cast<std::size_t>(a)],
                  model.piece[static_cast<std::size_t>(b)]);
}

// One contact for the whole cloth: the thickest piece's half thickness and
// the mean friction over the particles' pieces.
ContactParams cloth_contact(const ClothModel& model, const FabricsByPiece& fabrics) {
  double friction = 0.0;
  for (const int piece : model.piece) friction += fabrics.of_piece(piece).friction;
  return {fabrics.thickest() / 2.0,
          model.piece.empty() ? 0.0 : friction / static_cast<double>(model.piece.size())};
}

// The self-collider over the model's triangles; the particles of a seam
// knot (`one_point` joins them), its seam pairs, and a slider's particle
// with its two, count as one point (they are sewn into one, so their
// triangles meet there).
SelfCollider make_self_collider(const ClothModel& model, DisjointSets& one_point, double thickness,
                                double friction) {
  for (const SeamPair& s : model.seams) one_point.join(s.a, s.b);
  for (const SeamSlider& s : model.sliders) {
    one_point.join(s.particle, s.a);
    one_point.join(s.particle, s.b);
  }
  std::vector<int> labels(static_cast<std::size_t>(model.particle_count()));
  for (int i = 0; i < model.particle_count(); ++i)
    labels[static_cast<std::size_t>(i)] = one_point.find(i);
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(model.triangles.size());
  for (const Triangle& t : model.triangles) triangles.push_back(t.v);
  return SelfCollider(std::move(triangles), std::move(labels), thickness, friction);
}

}  // namespace

ClothSolver::ClothSolver(const ClothModel& model, const FabricsByPiece& fabrics,
                         const SolverSettings& settings)
    : settings_(settings), constraints_(model.constraints) {
  validate_cloth_model(model);
  fabrics.validate(*std::max_element(model.piece.begin(), model.piece.end()) + 1);
  validate_settings(settings);
  contact_ = cloth_contact(model, fabrics);

  // Springs without stiffness (a fabric without bending rigidity) are left out.
  std::vector<Spring> active;
  DisjointSets knots(model.particle_count());
  for (const Spring& s : model.springs) {
    const FabricProperties& fabric = fabrics.of_piece(piece_of(model, s.a, s.b));
    if (spring_stiffness(s, fabric, settings.seam_stiffness) > 0.0) active.push_back(s);
    if (s.kind == SpringKind::kSeam) knots.join(s.a, s.b);
  }
  {
    std::map<int, std::size_t> knot_of_root;
    for (const Spring& s : model.springs) {
      if (s.kind != SpringKind::kSeam) continue;
      const auto [it, added] = knot_of_root.try_emplace(knots.find(s.a), seam_knots_.size());
      if (added) seam_knots_.emplace_back();
      SeamKnot& knot = seam_knots_[it->second];
      knot.links.emplace_back(s.a, s.b);
      for (const int p : {s.a, s.b}) {
        if (std::find(knot.particles.begin(), knot.particles.end(), p) == knot.particles.end())
          knot.particles.push_back(p);
      }
    }
  }
  const std::vector<int> colors = color_springs(active, model.particle_count());
  const int color_count = colors.empty() ? 0 : *std::max_element(colors.begin(), colors.end()) + 1;
  color_begin_.assign(color_count + 1, 0);
  for (int c : colors) ++color_begin_[c + 1];
  for (int c = 0; c < color_count; ++c) color_begin_[c + 1] += color_begin_[c];
  springs_.resize(active.size());
  std::vector<std::size_t> next(color_begin_.begin(), color_begin_.end() - 1);
  const double h = settings.time_step / settings.substeps;
  for (std::size_t i = 0; i < active.size(); ++i) {
    const Spring& s = active[i];
    const FabricProperties& fabric = fabrics.of_piece(piece_of(model, s.a, s.b));
    const double k = spring_stiffness(s, fabric, settings.seam_stiffness);
    // Provot limits the structural springs only. A woven fabric drapes over
    // a doubly curved body by shearing (its yarns scissor, to 30° and more,
    // at little force); a shear spring capped at τc would cap the shear
    // angle near 11° and leave the stretch to the structural springs.
    const bool limited = s.kind == SpringKind::kStructural;
    springs_[next[colors[i]]++] = {s.a,    s.b, s.rest_length, k, 1.0 / (k * h * h), fabric.damping,
                                   limited};
  }

  for (const SeamSlider& s : model.sliders) {
    if (s.pulls) sliders_.push_back(s);
  }
  sliders_hold_ = model.seams.empty();
  slider_alpha_tilde_ = 1.0 / (settings.seam_stiffness * h * h);
  if (settings.self_collision_thickness > 0.0) {
    self_collider_.emplace(
        make_self_collider(model, knots, settings.self_collision_thickness, contact_.friction));
    self_collider_->set_layers(settings.self_collision_layers);
  }
  state_ = make_cloth_state(model, fabrics);
  last_good_ = state_;
  forces_.assign(state_.positions.size(), Eigen::Vector3d::Zero());
}

void ClothSolver::add_collider(Collider& collider) {
  colliders_.push_back(&collider);
}

void ClothSolver::set_constraint_target(int constraint, const Eigen::Vector3d& position) {
  if (constraint < 0 || constraint >= static_cast<int>(constraints_.size()) ||
      !position.allFinite()) {
    throw InputError("constraint point " + std::to_string(constraint) +
                     ": no such point (the model has " + std::to_string(constraints_.size()) +
                     ") or a non-finite target");
  }
  constraints_[constraint].position = position;
}

StepReport ClothSolver::step(const StepMode& mode) {
  if (failure_) return *failure_;
  ++steps_;
  last_good_ = state_;
  weights_ = state_.inverse_masses;
  if (mode.hold_constraints) {
    for (const ConstraintTarget& c : constraints_) weights_[c.particle] = 0.0;
  }
  const bool xpbd = settings_.integrator == Integrator::kXpbd;
  const double h = settings_.time_step / settings_.substeps;
  for (int substep = 0; substep < settings_.substeps; ++substep) {
    if (!xpbd) accumulate_spring_forces();
    predict(h, mode);
    if (mode.hold_constraints) hold_constraint_points();
    if (xpbd) project_springs(h);
    if (mode.length_correction) correct_lengths();
    close_captured_seams();
    project_sliders();
    collide();
    // Again: the two particles of a closed seam pair, collided apart (each
    // pushed from its own side of a crease, as under an arm), meet again,
    // and so do the sliders while sewing. Not once sewn (the few sliders a
    // merge cannot zip): over a convex body the straight line between a
    // slider's two cuts inside it, and a particle pulled back onto that line
    // would be pushed out again every substep, never coming to rest.
    close_captured_seams();
    if (!sliders_hold_) project_sliders();
    update_velocities(h);
  }
  const StepReport report = check_state();
  if (!report.ok()) {
    state_ = last_good_;
    failure_ = report;
  }
  return report;
}

template <class Body>
void ClothSolver::for_each_spring_by_color(const Body& body) {
  for (std::size_t c = 0; c + 1 < color_begin_.size(); ++c) {
    parallel_for_index(color_begin_[c], color_begin_[c + 1],
                       [&](std::size_t i) { body(springs_[i]); });
  }
}

void ClothSolver::accumulate_spring_forces() {
  std::fill(forces_.begin(), forces_.end(), Eigen::Vector3d::Zero());
  const auto& x = state_.positions;
  const auto& v = state_.velocities;
  for_each_spring_by_color([&](const SolverSpring& s) {
    const Eigen::Vector3d f = spring_force(x[s.a], x[s.b], v[s.a], v[s.b], s.rest_length,
                                           s.stiffness, s.damping * s.stiffness);
    forces_[s.a] += f;
    forces_[s.b] -= f;
  });
}

// Explicit: symplectic Euler's v += h·F/m, x += h·v (F = springs + gravity).
// XPBD: the same with gravity alone; the springs act as constraints next.
void ClothSolver::predict(double h, const StepMode& mode) {
  const bool explicit_forces = settings_.integrator == Integrator::kExplicit;
  const Eigen::Vector3d gravity = mode.gravity ? settings_.gravity : Eigen::Vector3d::Zero();
  const double keep = 1.0 - settings_.drag * h;
  parallel_for_index(0, state_.positions.size(), [&](std::size_t i) {
    Eigen::Vector3d& x = state_.positions[i];
    Eigen::Vector3d& v = state_.velocities[i];
    state_.previous_positions[i] = x;
    const double w = weights_[i];
    if (w == 0.0) return;
    const Eigen::Vector3d acceleration = explicit_forces ? gravity + w * forces_[i] : gravity;
    v = keep * v + h * acceleration;
    x += h * v;
  });
}

void ClothSolver::hold_constraint_points() {
  for (const ConstraintTarget& c : constraints_) state_.positions[c.particle] = c.position;
}

void ClothSolver::project_springs(double h) {
  auto& x = state_.positions;
  const auto& x_prev = state_.previous_positions;
  for_each_spring_by_color([&](const SolverSpring& s) {
    project_distance(x[s.a], x[s.b], x_prev[s.a], x_prev[s.b], weights_[s.a], weights_[s.b],
                     s.rest_length, s.alpha_tilde, s.damping / h);
  });
}

// Provot 1995: passes over the structural springs until none is
// longer than (1 + τc)·l0, or the iteration cap.
void ClothSolver::correct_lengths() {
  auto& x = state_.positions;
  const double stretch = 1.0 + settings_.stretch_limit;
  for (int pass = 0; pass < settings_.length_correction_iterations; ++pass) {
    std::atomic<bool> moved{false};
    for_each_spring_by_color([&](const SolverSpring& s) {
      if (s.limited &&
          limit_stretch(x[s.a], x[s.b], weights_[s.a], weights_[s.b], stretch * s.rest_length)) {
        moved.store(true, std::memory_order_relaxed);
      }
    });
    if (!moved.load()) return;
  }
}

void ClothSolver::close_captured_seams() {
  if (settings_.seam_capture == 0.0) return;
  const double capture2 = settings_.seam_capture * settings_.seam_capture;
  auto& x = state_.positions;
  for (const SeamKnot& knot : seam_knots_) {
    bool captured = true;
    for (const auto& [a, b] : knot.links)
      captured = captured && (x[b] - x[a]).squaredNorm() < capture2;
    if (!captured) continue;
    // All of a knot at once, at its centre of mass (a held particle's place
    // when one is held): closed pair by pair, a corner where four pieces
    // meet was left a few millimetres open, each pair's closing opening the
    // next (docs/benchmarks.md, "Draping").
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), held = Eigen::Vector3d::Zero();
    double mass = 0.0;
    int held_count = 0;
    for (const int p : knot.particles) {
      if (weights_[p] == 0.0) {
        held += x[p];
        ++held_count;
      } else {
        sum += x[p] / weights_[p];
        mass += 1.0 / weights_[p];
      }
    }
    if (held_count > 1) continue;  // two held points: nothing may move them together
    const Eigen::Vector3d centre = held_count == 1 ? held : Eigen::Vector3d(sum / mass);
    for (const int p : knot.particles) x[p] = centre;
  }
}

// Each slider's particle toward its place between its two (Gauss–Seidel, in
// order: sliders share particles). The constraint C = x_p − ((1 − t) x_a +
// t x_b) has the generalised inverse mass w_p + (1 − t)² w_a + t² w_b
// (Müller et al. 2007, "Position based dynamics", §3.3), and XPBD's
// compliance (Macklin et al. 2016) of a seam spring while sewing.
void ClothSolver::project_sliders() {
  auto& x = state_.positions;
  const double capture2 = settings_.seam_capture * settings_.seam_capture;
  for (const SeamSlider& s : sliders_) {
    const double wp = weights_[s.particle], wa = weights_[s.a], wb = weights_[s.b];
    const double u = 1.0 - s.t;
    const double w = wp + u * u * wa + s.t * s.t * wb;
    if (w == 0.0) continue;
    const Eigen::Vector3d c = x[s.particle] - (u * x[s.a] + s.t * x[s.b]);
    const bool exact = sliders_hold_ || c.squaredNorm() < capture2;
    const Eigen::Vector3d d = c / (w + (exact ? 0.0 : slider_alpha_tilde_));
    x[s.particle] -= wp * d;
    x[s.a] += (u * wa) * d;
    x[s.b] += (s.t * wb) * d;
  }
}

// The cloth against itself first, then against the obstacles: no particle
// ends a substep inside the body for the sake of the cloth's layers.
void ClothSolver::collide() {
  if (self_collider_)
    self_collider_->resolve(state_.previous_positions, state_.positions, weights_);
  for (Collider* collider : colliders_) {
    collider->resolve(state_.previous_positions, state_.positions, weights_, contact_);
  }
}

void ClothSolver::update_velocities(double h) {
  parallel_for_index(0, state_.positions.size(), [&](std::size_t i) {
    state_.velocities[i] =
        weights_[i] == 0.0
            ? Eigen::Vector3d::Zero()
            : Eigen::Vector3d((state_.positions[i] - state_.previous_positions[i]) / h);
  });
}

StepReport ClothSolver::check_state() const {
  const double max_speed2 = settings_.max_speed * settings_.max_speed;
  for (std::size_t i = 0; i < state_.positions.size(); ++i) {
    const Eigen::Vector3d& v = state_.velocities[i];
    const double speed2 = v.squaredNorm();
    if (state_.positions[i].allFinite() && speed2 <= max_speed2) continue;  // false for NaN
    const bool finite = state_.positions[i].allFinite() && std::isfinite(speed2);
    return {finite ? StepStatus::kTooFast : StepStatus::kNotFinite, steps_, static_cast<int>(i),
            finite ? std::sqrt(speed2) : std::numeric_limits<double>::quiet_NaN()};
  }
  return {StepStatus::kOk, steps_, -1, 0.0};
}

void ClothSolver::set_self_collision_free(std::vector<char> free) {
  if (self_collider_) self_collider_->set_free(std::move(free));
}

double ClothSolver::kinetic_energy() const {
  double energy = 0.0;
  for (std::size_t i = 0; i < state_.positions.size(); ++i) {
    const double w = state_.inverse_masses[i];
    if (w > 0.0) energy += 0.5 * state_.velocities[i].squaredNorm() / w;
  }
  return energy;
}

double ClothSolver::spring_energy() const {
  double energy = 0.0;
  for (const SolverSpring& s : springs_) {
    const double stretch = (state_.positions[s.b] - state_.positions[s.a]).norm() - s.rest_length;
    energy += 0.5 * s.stiffness * stretch * stretch;
  }
  return energy;
}

double ClothSolver::explicit_time_step_limit() const {
  std::vector<double> stiffness_sum(state_.positions.size(), 0.0);
  double damping = 0.0;  // the most damped spring's: more damping lowers the limit
  for (const SolverSpring& s : springs_) {
    stiffness_sum[s.a] += s.stiffness;
    stiffness_sum[s.b] += s.stiffness;
    damping = std::max(damping, s.damping);
  }
  double omega2 = 0.0;
  for (std::size_t i = 0; i < stiffness_sum.size(); ++i) {
    omega2 = std::max(omega2, 2.0 * state_.inverse_masses[i] * stiffness_sum[i]);
  }
  if (omega2 == 0.0) return std::numeric_limits<double>::infinity();
  const double omega = std::sqrt(omega2);
  const double zeta = damping * omega / 2.0;
  return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

}  // namespace toile
