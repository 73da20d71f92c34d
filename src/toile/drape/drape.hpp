#pragma once
// The draping pipeline (docs/architecture.md, data flow): a garment's pieces are
// discretised, arranged around the body, sewn with the paper's unload/load
// schedule (docs/paper.md §3.3) against the body, merged into one cloth and
// draped under gravity until at rest, with the body's octree collider
// (docs/paper.md §4.1). The result is the cloth and the measurements that say
// how well it went (the `--report` of `toile drape`).

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "toile/collide/body_collider.hpp"
#include "toile/drape/body.hpp"
#include "toile/drape/body_placement.hpp"
#include "toile/drape/drape_quality.hpp"
#include "toile/pattern/garment.hpp"
#include "toile/sim/cloth_model.hpp"
#include "toile/sim/cloth_solver.hpp"
#include "toile/sim/fabric_properties.hpp"
#include "toile/sim/sewing.hpp"

namespace toile {

/// Where the pipeline is, for a progress line.
struct DrapeProgress {
  std::string_view phase;  ///< "sewing" or "settling"
  int step = 0;            ///< steps so far in this phase
  double seam_gap = 0.0;   ///< m, largest seam gap (0 once merged)
  double max_speed = 0.0;  ///< m/s, fastest particle
  /// The cloth now, valid during the callback only: for a live view. The
  /// pieces while sewing, the merged cloth (fewer particles) while settling.
  const std::vector<Eigen::Vector3d>* positions = nullptr;
  const std::vector<Triangle>* triangles = nullptr;
};

/// How far drape() goes: a designer checks the arrangement or the sewing
/// before draping, as in commercial tools.
enum class DrapeStage { kArranged, kSewn, kDraped };

struct DrapeSettings {
  double grid_cm = 2.0;  ///< particle spacing; the draping default of commercial tools
  FabricProperties fabric = fabric_preset("cotton_shirting");
  /// A piece's own fabric, by piece name (a denim front on a chiffon back);
  /// the pieces not named wear `fabric`. drape() refuses a name that is no
  /// piece of the garment.
  std::map<std::string, FabricProperties> piece_fabrics;
  /// The solver for sewing, with one pass of Provot's length correction per
  /// substep: the substeps, not the passes, keep the cloth from stretching
  /// (see settle_substeps), and a pass costs as much as a substep's XPBD
  /// projection (docs/benchmarks.md, "Draping").
  SolverSettings solver = [] {
    SolverSettings s;
    s.length_correction_iterations = 1;
    return s;
  }();
  /// Substeps per step while settling (at least solver.substeps). At rest,
  /// XPBD with one iteration per substep leaves each spring of a hanging
  /// column stretched by about 2 h² g per particle hanging below it (h the
  /// substep): for a dress of 50 rows at 2 cm, 14% at 10 substeps of 1/60 s,
  /// 0.9% at 40 and 0.4% at 60, where its stretch under its own weight is
  /// 0.4%. Where the whole dress hangs from its shoulders, 40 left 1–2% of
  /// the springs past 10%; 60 settle as fast (fewer steps to rest). Sewing
  /// needs no such accuracy, and its seam springs, stiff for the small
  /// particles, would move them faster at small substeps.
  int settle_substeps = 60;
  SewingSettings sewing;
  /// m: while sewing, seam pairs closer than this are held closed
  /// (SolverSettings::seam_capture). On a body, cloth pressed against it
  /// can hold the last centimetres of a seam open against its springs (a
  /// neckline corner over the shoulder); a sewn seam does not stay open.
  double seam_capture = 0.03;
  BodyColliderSettings collider;
  PlacementSettings placement;
  /// Air drag while settling (1/s), replacing the solver settings' drag: it
  /// damps the last swings so the cloth comes to rest sooner; the shape at
  /// rest does not depend on it.
  double settle_drag = 10.0;
  double rest_speed = 0.02;   ///< m/s: at rest once every particle is slower
  int min_settle_steps = 30;  ///< steps of settling before rest is checked
  int max_settle_steps = 600;
  DrapeStage stop_after = DrapeStage::kDraped;
  std::function<void(const DrapeProgress&)> on_progress;  ///< called after every step
  /// Asked after every step; true stops the run there with the cloth as it
  /// is (DrapeReport::cancelled), for an interactive Stop.
  std::function<bool()> cancelled;
};

/// A seam whose sides differ: the longer is gathered (or eased) onto the
/// shorter.
struct GatheredSeam {
  std::string name;
  double length_a_cm = 0.0, length_b_cm = 0.0;
  double ratio = 1.0;  ///< longer over shorter
};

struct DrapeReport {
  int particles = 0;  ///< of the merged cloth
  int springs = 0;
  int body_triangles = 0;
  double seconds_total = 0.0, seconds_sewing = 0.0, seconds_settle = 0.0;
  int sewing_steps = 0, settle_steps = 0;
  bool sewn = false;              ///< every seam closed below the sewing tolerance
  bool at_rest = false;           ///< the cloth came to rest before the cap
  bool cancelled = false;         ///< DrapeSettings::cancelled stopped the run
  double seam_gap_max_mm = 0.0;   ///< largest seam gap when sewing stopped
  int penetrating_particles = 0;  ///< inside the body after the run
  double penetration_max_mm = 0.0;
  double strain_max = 0.0, strain_p99 = 0.0;  ///< |l − l0| / l0 over structural springs
  double max_speed = 0.0;                     ///< m/s at the end
  std::int64_t collision_tests = 0;           ///< point–triangle tests, both phases
  std::int64_t collision_queries = 0;         ///< particle queries of the octree
  /// The settling step from which the whole cloth was kept from passing
  /// through itself (0: from the start; −1: never, as it still crossed
  /// itself at the last check, or self-collision was off). Until then the
  /// particles near its crossings were let through.
  int self_collision_from_step = -1;
  /// Over layers beneath (drape()'s `beneath`; 0 without): pairs of this
  /// cloth's triangles and theirs that pass through each other
  /// (crossings_between), and this cloth's particles under them.
  int crossings_with_layers_below = 0;
  int particles_under_layers_below = 0;
  bool used_pattern_placement = false;
  std::vector<BodyPart> piece_parts;  ///< each piece's body part, in the garment's order
  std::vector<GatheredSeam> gathered_seams;
  std::vector<std::string> notes;  ///< placement notes and warnings
  /// Measured on the draped cloth (not when the run stopped earlier).
  DrapeQuality quality;
  /// The verdict on the draped cloth; none when the run stopped after
  /// arranging or sewing.
  std::optional<DrapeVerdict> verdict;
};

struct DrapeResult {
  /// At the stage the run stopped after: arranged (with its seam pairs),
  /// sewn (seam pairs closed, not yet merged) or draped (merged, at rest).
  ClothModel cloth;
  DrapeReport report;
  /// Per particle of `cloth`: sewn on a gathered seam, where the strain
  /// leaves out the springs along the seam (a gather folds finer than the
  /// grid).
  std::vector<char> on_gathered_seam;
};

/// A garment draped before this one, that this one is worn over
/// (drape_layers).
struct LayerBeneath {
  const Garment* garment = nullptr;
  const DrapeSettings* settings = nullptr;
  /// Its drape, at rest. drape() moves its cloth as the garment over it
  /// settles on it, and measures it again there (report and verdict).
  DrapeResult* result = nullptr;
};

/// Each piece's fabric: its own from settings.piece_fabrics, else the
/// garment's (settings.fabric). Throws InputError for a piece_fabrics name
/// that is no piece of the garment.
FabricsByPiece fabrics_by_piece(const Garment& garment, const DrapeSettings& settings);

/// The cloth of `garment` as it starts on `body` (whose collider is
/// `collider`), before sewing: pieces
/// discretised at the settings' grid and placed, seam pairs, and constraint
/// points held at their landmarks' body anchors. The report gets the
/// placement's notes (and used_pattern_placement). Throws InputError as drape() does.
ClothModel prepare_cloth(const Garment& garment, const DrapeBody& body,
                         const BodyCollider& collider, const DrapeSettings& settings,
                         DrapeReport& report);

/// Drapes `garment` on `body`, over the layers `beneath` (none: on the body
/// alone; inner first). It is sewn outside them, with them frozen as an
/// obstacle it may not enter (placed clear of them, pushed out on the first
/// substep where it was not); then it settles with them as one cloth whose
/// layers keep their order (self-collision between layers of their
/// thicknesses and a millimetre, the side prescribed; within a layer only
/// with solver.self_collision_thickness > 0), so that it presses on them.
/// Throws InputError for a garment whose seams
/// do not match (one side over kMaxGatherRatio times the other: a gather is
/// fine, a wrong edge is not), pieces that cannot be placed, or settings the
/// solver refuses; sewing that does not close and a cloth that does not
/// come to rest are not errors: the report's verdict says so.
DrapeResult drape(const Garment& garment, const DrapeBody& body, const DrapeSettings& settings,
                  std::span<const LayerBeneath> beneath = {});

}  // namespace toile
