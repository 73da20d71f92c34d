#pragma once
// Sewing and merging (paper-notes §3.3): seam springs of rest length 0 pull the
// seam pairs together while the solver alternates unload phases (no gravity,
// no constraint points, no length correction; many steps, the cloth relaxes)
// and load phases (gravity, constraint points, length correction; fewer steps,
// as in animation), until every seam has closed. Then the seam springs go and
// each sewn pair is welded into one particle, so the pieces become one cloth.

#include <functional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "toile/collide/collider.hpp"
#include "toile/sim/cloth_model.hpp"
#include "toile/sim/cloth_solver.hpp"
#include "toile/sim/fabric_properties.hpp"

namespace toile {

struct SewingSettings {
  int unload_steps = 60;        ///< steps per unload phase
  int load_steps = 20;          ///< steps per load phase
  int max_phases = 40;          ///< cap on phases (unload and load counted apart)
  int max_steps = 2400;         ///< cap on steps
  double gap_tolerance = 1e-3;  ///< m; sewn when every seam gap is below it
  /// Air drag while sewing (1/s), replacing the solver settings' drag: the
  /// seams must close without the pieces swinging through each other.
  double drag = 20.0;
  /// Called after every step with the steps so far, the largest seam gap
  /// (m) and the solver's state, for progress lines.
  std::function<void(int step, double gap, const ClothState& state)> on_step;
  /// Asked after every step; true stops the sewing there (an interactive
  /// user pressed Stop), with SewingReport::cancelled set.
  std::function<bool()> cancelled;
};

struct SewingReport {
  bool sewn = false;            ///< every seam gap fell below the tolerance
  bool cancelled = false;       ///< SewingSettings::cancelled stopped it
  int steps = 0;                ///< steps run
  int phases = 0;               ///< phases begun
  std::vector<double> max_gap;  ///< largest seam gap (m) before the first step and after each step
  StepReport stop;              ///< the stability guard's report of the last step
};

/// `model` plus one seam spring (rest length 0) per seam pair: what the
/// solver sews.
ClothModel with_seam_springs(const ClothModel& model);

/// Largest distance (m) between the particles of a seam pair; 0 without seams.
double max_seam_gap(std::span<const Eigen::Vector3d> positions, std::span<const SeamPair> seams);

/// Sews `model`'s seam pairs: simulates the model plus one seam spring per
/// pair with `settings` (drag from `sewing`), unload phase first, alternating
/// with load phases, stopping after the step where every gap is below the
/// tolerance, at a cap, or when the stability guard stops the solver.
/// `model.positions` become the sewn positions (the last good state); the
/// seam pairs stay, for merge_sewn_pieces(). Colliders must outlive the call.
/// Throws InputError for an invalid model, fabrics or settings.
SewingReport sew(ClothModel& model, const FabricsByPiece& fabrics, const SolverSettings& settings,
                 const SewingSettings& sewing, std::span<const Collider* const> colliders = {});

struct MergedCloth {
  ClothModel model;
  std::vector<int> new_index;  ///< for every old particle, its particle in `model`
};

/// Welds each seam pair into one particle (pairs that share a particle weld
/// together, e.g. at a corner where three pieces meet) at the mean of their
/// positions; renumbers the rest in order; remaps springs, triangles, fixed
/// particles and constraint points; drops seam springs, springs and
/// triangles that collapse onto one particle, and repeated springs (same two
/// particles; the first is kept) and triangles (same three particles). A
/// welded particle keeps the uv and piece of its lowest-index member; the
/// triangles keep every piece's uv at their corners. The result has no seam
/// pairs. The model's indices must be valid.
MergedCloth merge_sewn_pieces(const ClothModel& model);

}  // namespace toile
