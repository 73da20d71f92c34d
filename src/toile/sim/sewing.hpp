#pragma once
// Sewing and merging (docs/paper.md §3.3): seam springs of rest length 0 pull the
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
#include "toile/disjoint_sets.hpp"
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

/// Largest distance (m) between the particles of a seam pair, or between a
/// slider's particle and its place on the other side; 0 without seams.
double max_seam_gap(const std::vector<Eigen::Vector3d>& positions, const ClothModel& model);

/// Sews `model`'s seam pairs: simulates the model plus one seam spring per
/// pair with `settings` (drag from `sewing`), unload phase first, alternating
/// with load phases, stopping after the step where every gap is below the
/// tolerance, at a cap, or when the stability guard stops the solver.
/// `model.positions` become the sewn positions (the last good state); the
/// seam pairs stay, for merge_sewn_pieces(). Colliders must outlive the call.
/// Throws InputError for an invalid model, fabrics or settings.
SewingReport sew(ClothModel& model, const FabricsByPiece& fabrics, const SolverSettings& settings,
                 const SewingSettings& sewing, std::span<Collider* const> colliders = {});

struct MergedCloth {
  ClothModel model;
  std::vector<int> new_index;  ///< for every old particle, its particle in `model`
};

/// Bending springs across the seams of `model` (`welds` joins each seam
/// pair): for two particles of different pieces welded into one, a spring
/// from one's step into its piece, across the seam, to the other's, of the
/// length the two steps have in line — the seam lies flat at rest and
/// resists folding as the fabric does; for a slider, the same from its
/// particle's step to that of the nearer of its two, offset along the seam
/// by the distance between them. Without them a seam is a hinge, and the
/// pieces fold flat onto each other along it.
std::vector<Spring> bending_across_seams(const ClothModel& model, DisjointSets& welds);

/// Welds each seam pair into one particle (pairs that share a particle weld
/// together, e.g. at a corner where three pieces meet) at the mean of their
/// positions; renumbers the rest in order; remaps springs, triangles, fixed
/// particles and constraint points; zips each slider into the other side
/// (its particle becomes a corner of the other piece's triangle along its
/// two, split into a fan, and the structural spring between its two a chain
/// through it, no nearer either end than 2% of the way), keeping
/// as a slider only one whose two are no edge of a single triangle; adds
/// bending_across_seams(); drops seam springs, springs and
/// triangles that collapse onto one particle, and repeated springs (same two
/// particles; the first is kept) and triangles (same three particles). A
/// welded particle keeps the uv and piece of its lowest-index member; the
/// triangles keep every piece's uv at their corners. The result has no seam
/// pairs. The model's indices must be valid.
MergedCloth merge_sewn_pieces(const ClothModel& model);

}  // namespace toile
