#pragma once
// Whether a drape is good: measured quality against fixed limits, so that a
// broken drape is reported as failed and never as a success
// (docs/formats/drape-report.md, "verdict"). Each measure is taken on the
// draped cloth itself against the flat pattern, sharing no code with the
// sewing and merging it checks:
// - holes: the cloth's boundary loops (counted from its triangles alone)
//   against the openings the pattern's outlines and seams leave; the
//   pieces' insides (sampled from their outlines) that no triangle covers;
//   the cloth's free edges, measured on the flat pieces, against the length
//   of the outlines no seam sews (a torn edge is longer);
// - collapsed triangles;
// - every seam after the merge: each side's particles (the corners of its
//   piece's boundary edges along the seam's span) must lie on the other
//   side's draped line;
// - pieces off their body part: each limb's pieces whose names say that
//   limb (sleeves, trouser legs of a side) must go round it, and no particle
//   may lie below the floor.
// Folded edges (two triangles turned more than 150° onto each other) are
// reported, not judged: cloth creases that sharply under an arm.

#include <string>
#include <vector>

#include "toile/drape/body.hpp"
#include "toile/drape/body_parts.hpp"
#include "toile/pattern/garment.hpp"
#include "toile/sim/cloth_model.hpp"

namespace toile {

/// The limits of the verdict. Fixed: the defaults are the product's promise.
struct QualityLimits {
  double strain_p99 = 0.10;
  double strain_max = 0.50;
  double seam_gap_mm = 1.0;  ///< before the merge (sewing) and after it
  int penetrating_particles = 0;
  /// Over the layers beneath: crossing triangle pairs, and particles under them.
  int layer_crossings = 0;
  int particles_under_layers = 0;
  /// Share of a limb's circumference its pieces must go round (median over
  /// slices along the limb).
  double limb_coverage = 0.75;
};

/// How well one limb is dressed by the pieces assigned to it.
struct LimbCoverage {
  BodyPart part = BodyPart::kLeftArm;
  std::vector<std::string> pieces;
  double coverage = 0.0;  ///< 0–1; median over slices along the limb
  int slices = 0;         ///< slices with enough particles to measure
};

struct DrapeQuality {
  bool measured = false;      ///< false when the run stopped before draping
  double grid_cm = 0.0;       ///< the particle spacing it was measured at
  int boundary_loops = 0;     ///< of the draped cloth, from its triangles alone
  int pattern_openings = 0;   ///< boundary loops the flat pattern and its seams leave
  int uncovered_patches = 0;  ///< pieces' insides that no triangle covers
  double uncovered_area_cm2 = 0.0;
  double free_edge_cm = 0.0;          ///< the cloth's boundary, measured on the flat pieces
  double pattern_free_edge_cm = 0.0;  ///< the outlines' edges no seam sews
  int non_manifold_edges = 0;         ///< edges of three or more triangles (reported, not judged)
  int degenerate_triangles = 0;       ///< 3D area under 1% of the rest area
  int folded_edges = 0;  ///< neighbours turned more than 150° onto each other (reported)
  /// Pairs of the cloth's triangles that pass through each other
  /// (self_intersecting_pairs): reported, not yet judged, as the
  /// self-collision is off by default and has no edge–edge test yet.
  int self_intersections = 0;
  double seam_gap_after_merge_mm = 0.0;
  std::string widest_seam_after_merge;  ///< the seam of that gap
  int particles_below_floor = 0;        ///< more than 1 cm below the body's lowest point
  std::vector<LimbCoverage> limbs;
  /// Holes: boundary loops beyond the pattern's openings, or uncovered
  /// patches, whichever counts more (an inner hole is both).
  int holes() const;
  /// Whether the free edges are longer than the pattern's openings by more
  /// than 1% and half a grid spacing: triangles lost along an edge (one lost
  /// triangle adds about a grid spacing and a half).
  bool torn_edges() const;
};

/// Measures a draped (merged) cloth of `garment` at `grid_cm` on `body`;
/// `parts` gives each piece's body part (assign_body_parts).
DrapeQuality measure_drape_quality(const Garment& garment, const ClothModel& cloth, double grid_cm,
                                   const DrapeBody& body, const std::vector<BodyPart>& parts);

/// What the run itself measured, for the verdict.
struct RunMeasures {
  bool sewn = false, at_rest = false, cancelled = false;
  double seam_gap_mm = 0.0;  ///< when sewing stopped
  int penetrating_particles = 0;
  double strain_max = 0.0, strain_p99 = 0.0;
  int settle_steps = 0;
  int crossings_with_layers_below = 0, particles_under_layers_below = 0;
};

struct DrapeVerdict {
  bool ok = false;
  std::vector<std::string> reasons;  ///< why it failed, one line each; empty when ok
};

/// The verdict: ok when every measure is within its limit.
DrapeVerdict judge_drape(const RunMeasures& run, const DrapeQuality& quality,
                         const QualityLimits& limits = {});

}  // namespace toile
