#include "toile/drape/drape.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>

#include "toile/collide/collider.hpp"
#include "toile/drape/fit_map.hpp"
#include "toile/drape/layers.hpp"
#include "toile/error.hpp"
#include "toile/mesh/self_intersection.hpp"
#include "toile/sim/garment_cloth.hpp"

namespace toile {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double max_speed(const ClothState& state) {
  double v2 = 0.0;
  for (const Eigen::Vector3d& v : state.velocities) v2 = std::max(v2, v.squaredNorm());
  return std::sqrt(v2);
}

// The particle of piece `piece` nearest to its point `point_cm`.
int nearest_particle(const ClothModel& model, int piece, const Vec2& point_cm) {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < model.particle_count(); ++i) {
    if (model.piece[static_cast<std::size_t>(i)] != piece) continue;
    const double d2 = (model.uv_cm[static_cast<std::size_t>(i)] - point_cm).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

// Holds each constraint point at its landmark: at the body triangle nearest
// the landmark, lifted by the distance the collider keeps the cloth at.
void add_constraint_points(ClothModel& model, const Garment& garment, const DrapeBody& body,
                           double offset) {
  for (const ConstraintPoint& c : garment.constraints) {
    const auto piece = std::find_if(garment.pieces.begin(), garment.pieces.end(),
                                    [&](const Piece& p) { return p.name == c.piece; });
    const int particle =
        nearest_particle(model, static_cast<int>(piece - garment.pieces.begin()), c.point_cm);
    if (particle < 0) {
      throw InputError("garment '" + garment.name + "': piece '" + c.piece +
                       "' has no particles for its constraint point");
    }
    const BodyAnchor anchor = anchor_near(body.mesh, body.landmarks.at(c.landmark), offset);
    model.constraints.push_back({particle, anchor_position(body.mesh, anchor)});
  }
}

// Over the structural springs, but those along a gathered seam's line (both
// ends sewn on it), which the gather compresses by design: a real gather
// folds there in pleats far finer than the grid.
void measure_strain(const ClothModel& cloth, const std::vector<char>& on_gathered_seam,
                    DrapeReport& report) {
  std::vector<double> strains;
  const auto gathered = [&](int p) {
    return static_cast<std::size_t>(p) < on_gathered_seam.size() &&
           on_gathered_seam[static_cast<std::size_t>(p)];
  };
  for (const Spring& s : cloth.springs) {
    if (s.kind != SpringKind::kStructural || (gathered(s.a) && gathered(s.b))) continue;
    strains.push_back(std::abs(spring_strain(cloth, s)));
  }
  if (strains.empty()) return;
  report.strain_max = *std::max_element(strains.begin(), strains.end());
  const auto p99 = strains.begin() + static_cast<std::ptrdiff_t>(0.99 * (strains.size() - 1));
  std::nth_element(strains.begin(), p99, strains.end());
  report.strain_p99 = *p99;
}

// The particles sewn on a gathered seam (a pair's or a slider's), per
// particle of `model`.
std::vector<char> gathered_seam_particles(const ClothModel& model, const Garment& garment) {
  std::vector<char> gathered_seam(garment.seams.size(), 0);
  for (std::size_t k = 0; k < garment.seams.size(); ++k) {
    gathered_seam[k] = check_seam(garment, garment.seams[k]).gathered() ? 1 : 0;
  }
  const auto is_gathered = [&](int seam) {
    return seam >= 0 && static_cast<std::size_t>(seam) < gathered_seam.size() &&
           gathered_seam[static_cast<std::size_t>(seam)];
  };
  std::vector<char> on(static_cast<std::size_t>(model.particle_count()), 0);
  for (const SeamPair& s : model.seams) {
    if (is_gathered(s.seam))
      on[static_cast<std::size_t>(s.a)] = on[static_cast<std::size_t>(s.b)] = 1;
  }
  for (const SeamSlider& s : model.sliders) {
    if (!is_gathered(s.seam)) continue;
    for (const int p : {s.particle, s.a, s.b}) on[static_cast<std::size_t>(p)] = 1;
  }
  return on;
}

void measure_penetration(const ClothModel& cloth, const BodyCollider& collider,
                         DrapeReport& report) {
  constexpr double kSearch = 0.05;  // m: deeper than any cloth could be pushed in
  for (const Eigen::Vector3d& p : cloth.positions) {
    const double d = collider.signed_distance(p, kSearch);
    if (d < 0.0) {
      ++report.penetrating_particles;
      report.penetration_max_mm = std::max(report.penetration_max_mm, -1e3 * d);
    }
  }
}

// Names the seams still open after sewing, widest first, for the notes.
void note_open_seams(const ClothModel& model, const Garment& garment, double tolerance,
                     DrapeReport& report) {
  std::map<int, double> widest;  // seam → its largest gap (m)
  for (const SeamPair& s : model.seams) {
    const double gap = (model.positions[static_cast<std::size_t>(s.b)] -
                        model.positions[static_cast<std::size_t>(s.a)])
                           .norm();
    if (gap >= tolerance) widest[s.seam] = std::max(widest[s.seam], gap);
  }
  for (const auto& [seam, gap] : widest) {
    const std::string name = seam >= 0 && seam < static_cast<int>(garment.seams.size())
                                 ? garment.seams[static_cast<std::size_t>(seam)].name
                                 : std::to_string(seam);
    char line[160];
    std::snprintf(line, sizeof line, "seam %s is still open by %.1f mm", name.c_str(), 1e3 * gap);
    report.notes.push_back(line);
  }
}

// Where the cloth passes through itself after sewing, it is let go
// through itself until it has come out: every few steps (a count costs
// about a step), the particles of its crossing triangles and of the two
// rings around them are freed of the self-collision and the others held,
// until none cross.
class Untangling {
 public:
  Untangling(const ClothModel& model, bool on)
      : on_(on), surface_(cloth_surface(model)), around_(surface_.positions.size()) {
    for (const auto& t : surface_.triangles) {
      for (const int a : t) {
        for (const int b : t) {
          if (a != b) around_[static_cast<std::size_t>(a)].push_back(b);
        }
      }
    }
  }

  void check(int step, ClothSolver& solver, DrapeReport& report) {
    constexpr int kEverySteps = 5;
    if (!on_ || report.self_collision_from_step >= 0 || step % kEverySteps != 0) return;
    surface_.positions = solver.state().positions;
    std::vector<char> free = near_crossings();
    const bool none = std::find(free.begin(), free.end(), 1) == free.end();
    solver.set_self_collision_free(std::move(free));
    if (none) report.self_collision_from_step = step;
  }

 private:
  std::vector<char> near_crossings() const {
    std::vector<char> near(surface_.positions.size(), 0);
    std::vector<int> front;
    const auto mark = [&](int v, std::vector<int>& into) {
      if (near[static_cast<std::size_t>(v)]) return;
      near[static_cast<std::size_t>(v)] = 1;
      into.push_back(v);
    };
    for (const auto& pair : self_intersecting_pairs(surface_)) {
      for (const int t : pair) {
        for (const int v : surface_.triangles[static_cast<std::size_t>(t)]) mark(v, front);
      }
    }
    for (int ring = 0; ring < 2; ++ring) {
      std::vector<int> next;
      for (const int v : front) {
        for (const int u : around_[static_cast<std::size_t>(v)]) mark(u, next);
      }
      front.swap(next);
    }
    return near;
  }

  bool on_;
  TriangleMesh surface_;                  // the cloth's triangles, at the last check
  std::vector<std::vector<int>> around_;  // each particle's neighbours over them
};

// Per-particle flags carried onto the merged cloth: a welded particle is
// flagged when any of its members was.
std::vector<char> merged_flags(const std::vector<char>& flags, const MergedCloth& merged) {
  std::vector<char> out(static_cast<std::size_t>(merged.model.particle_count()), 0);
  for (std::size_t p = 0; p < flags.size(); ++p) {
    if (flags[p]) out[static_cast<std::size_t>(merged.new_index[p])] = 1;
  }
  return out;
}

void throw_if_unstable(const StepReport& step, const char* phase) {
  if (step.ok()) return;
  throw InputError(
      std::string("the simulation became unstable while ") + phase + " (step " +
      std::to_string(step.step) + ", particle " + std::to_string(step.particle) +
      (step.status == StepStatus::kNotFinite ? " is not finite" : " moves faster than the limit") +
      "); try a smaller time step, more substeps or a coarser grid");
}

// Particles placed below the floor (a garment longer than the body's legs)
// start on it, 1 cm up, with a note; the collider would otherwise throw
// them up in one substep.
void lay_on_the_floor(ClothModel& model, double floor_y, DrapeReport& report) {
  int lifted = 0;
  for (Eigen::Vector3d& p : model.positions) {
    if (p.y() < floor_y + 0.01) p.y() = floor_y + 0.01, ++lifted;
  }
  if (lifted > 0)
    report.notes.push_back(std::to_string(lifted) +
                           " particle(s) were placed below the floor: they start on it");
}

// What every stage measures of its cloth: strain and penetration.
void measure_cloth(const BodyCollider& collider, DrapeResult& result) {
  DrapeReport& r = result.report;
  measure_strain(result.cloth, result.on_gathered_seam, r);
  r.penetrating_particles = 0;
  r.penetration_max_mm = 0.0;
  measure_penetration(result.cloth, collider, r);
}

// The draped cloth's quality and contact with the layers beneath, and the
// verdict on them and on measure_cloth's.
void judge_draped(const Garment& garment, const DrapeBody& body, double grid_cm,
                  std::span<const TriangleMesh> surfaces_beneath, DrapeResult& result) {
  DrapeReport& r = result.report;
  r.quality = measure_drape_quality(garment, result.cloth, grid_cm, body, r.piece_parts);
  measure_layer_contact(result.cloth, surfaces_beneath, r);
  r.verdict = judge_drape(
      {r.sewn, r.at_rest, r.cancelled, r.seam_gap_max_mm, r.penetrating_particles, r.strain_max,
       r.strain_p99, r.settle_steps, r.crossings_with_layers_below, r.particles_under_layers_below},
      r.quality);
}

}  // namespace

FabricsByPiece fabrics_by_piece(const Garment& garment, const DrapeSettings& settings) {
  if (settings.piece_fabrics.empty()) return settings.fabric;
  for (const auto& [name, fabric] : settings.piece_fabrics) {
    if (!garment.find_piece(name)) {
      throw InputError("garment '" + garment.name + "' has no piece '" + name + "' to wear " +
                       fabric.name);
    }
  }
  std::vector<FabricProperties> by_piece;
  for (const Piece& piece : garment.pieces) {
    const auto own = settings.piece_fabrics.find(piece.name);
    by_piece.push_back(own == settings.piece_fabrics.end() ? settings.fabric : own->second);
  }
  return FabricsByPiece(std::move(by_piece));
}

ClothModel prepare_cloth(const Garment& garment, const DrapeBody& body,
                         const BodyCollider& collider, const DrapeSettings& settings,
                         DrapeReport& report) {
  // Seam sides may differ: a gather or ease sews the longer along the
  // shorter (its particles slide along the shorter side by their share of
  // its length), up to kMaxGatherRatio; beyond that the seam joins the wrong
  // edges.
  validate_garment(garment, std::numeric_limits<double>::infinity());
  for (const Seam& seam : garment.seams) {
    const SeamCheck c = check_seam(garment, seam);
    if (c.beyond_gather()) {
      char line[200];
      std::snprintf(line, sizeof line,
                    "its sides are %.1f and %.1f cm long, a gather of %.1f:1, more than any "
                    "garment gathers (%.0f:1): are these the right edges?",
                    c.length_a_cm, c.length_b_cm, c.gather_ratio(), kMaxGatherRatio);
      throw InputError("garment '" + garment.name + "', seam '" + seam.name + "': " + line);
    }
    if (c.gathered()) {
      report.gathered_seams.push_back({seam.name, c.length_a_cm, c.length_b_cm, c.gather_ratio()});
    }
  }
  BodyPlacement placement = place_on_body(garment, body, collider, settings.placement);
  report.used_pattern_placement = placement.uses_pattern_placement;
  report.notes.insert(report.notes.end(), placement.notes.begin(), placement.notes.end());
  report.notes.insert(report.notes.end(), body.warnings.begin(), body.warnings.end());
  ClothModel model = garment_cloth(garment, settings.grid_cm, placement.place);
  report.piece_parts = assign_body_parts(garment, placement.place, body_skeleton(body.landmarks));
  add_constraint_points(
      model, garment, body,
      0.5 * fabrics_by_piece(garment, settings).thickest() + settings.collider.skin_offset);
  return model;
}

namespace {

// The settling phase: `model` (merged) under gravity until at rest, against
// `colliders`, its positions left at the last step's.
void settle(ClothModel& model, const FabricsByPiece& fabrics, const SolverSettings& solver_settings,
            std::span<Collider* const> colliders, const DrapeSettings& settings,
            DrapeReport& report) {
  ClothSolver solver(model, fabrics, solver_settings);
  for (Collider* c : colliders) solver.add_collider(*c);
  Untangling untangling(model, solver_settings.self_collision_thickness > 0.0);
  untangling.check(0, solver, report);
  for (int step = 1; step <= settings.max_settle_steps; ++step) {
    throw_if_unstable(solver.step(kLoadPhase), "settling");
    untangling.check(step, solver, report);
    report.settle_steps = step;
    report.max_speed = max_speed(solver.state());
    if (settings.on_progress) {
      settings.on_progress(
          {"settling", step, 0.0, report.max_speed, &solver.state().positions, &model.triangles});
    }
    if (step >= settings.min_settle_steps && report.max_speed < settings.rest_speed) {
      report.at_rest = true;
      break;
    }
    if (settings.cancelled && settings.cancelled()) {
      report.cancelled = true;
      break;
    }
  }
  model.positions = solver.state().positions;
}

}  // namespace

DrapeResult drape(const Garment& garment, const DrapeBody& body, const DrapeSettings& settings,
                  std::span<const LayerBeneath> beneath) {
  const Clock::time_point start = Clock::now();
  DrapeResult result;
  DrapeReport& report = result.report;
  BodyCollider collider(body.mesh, settings.collider);
  DrapeSettings placed = settings;
  placed.placement.clearance_cm += layers_standoff_cm(beneath, collider);
  ClothModel model = prepare_cloth(garment, body, collider, placed, report);
  const FabricsByPiece fabrics = fabrics_by_piece(garment, settings);
  // The layers beneath, frozen as they rest, for the sewing: the pieces
  // arranged under them go out through them on the first substep.
  const std::unique_ptr<BodyCollider> layers =
      layers_collider(beneath, layer_surfaces(beneath, collider), settings.collider);
  // The floor the body stands on: a garment longer than the legs (trousers
  // made for a taller body) lies on it, as it would in a fitting room. What
  // was placed through it starts on it.
  const double floor_y = mesh_bounds(body.mesh).min().y();
  PlaneCollider floor(floor_y);
  lay_on_the_floor(model, floor_y, report);
  result.on_gathered_seam = gathered_seam_particles(model, garment);
  const auto finish = [&](ClothModel cloth) {
    result.cloth = std::move(cloth);
    report.particles = result.cloth.particle_count();
    report.springs = static_cast<int>(result.cloth.springs.size());
    report.body_triangles = body.mesh.triangle_count();
    const CollisionCounters counters = collider.counters();
    report.collision_tests = counters.triangle_tests;
    report.collision_queries = counters.particle_queries;
    measure_cloth(collider, result);
    report.seconds_total = seconds_since(start);
    return std::move(result);
  };
  if (settings.stop_after == DrapeStage::kArranged) {
    report.seam_gap_max_mm = 1e3 * max_seam_gap(model.positions, model);
    return finish(std::move(model));
  }

  // Sewing, against the body and the layers beneath, frozen: XPBD's seam
  // springs close a seam within a substep or two, and a layer struck that
  // fast would be thrown off the body.
  SewingSettings sewing = settings.sewing;
  sewing.on_step = [&](int step, double gap, const ClothState& state) {
    if (settings.on_progress)
      settings.on_progress(
          {"sewing", step, gap, max_speed(state), &state.positions, &model.triangles});
  };
  sewing.cancelled = settings.cancelled;
  // Sewn frictionless, as commercial tools sew: the seams draw their pieces
  // across the body (over a shoulder, under an arm), where friction would
  // only slow them.
  std::vector<FabricProperties> frictionless = fabrics.all();
  for (FabricProperties& f : frictionless) f.friction = 0.0;
  const FabricsByPiece sewing_fabrics(std::move(frictionless));
  SolverSettings stepping = settings.solver;
  if (stepping.integrator == Integrator::kExplicit) {
    // The paper's explicit integrator is stable only below its step limit
    // (ClothSolver::explicit_time_step_limit), seam springs included: take
    // the substeps that keep it at half of that.
    const double limit =
        ClothSolver(with_seam_springs(model), fabrics, stepping).explicit_time_step_limit();
    stepping.substeps = std::max(stepping.substeps,
                                 static_cast<int>(std::ceil(stepping.time_step / (0.5 * limit))));
  }
  SolverSettings sewing_solver = stepping;
  sewing_solver.seam_capture = settings.seam_capture;
  // Sewn through itself: XPBD's seam springs close a seam within a substep
  // or two, faster than any contact could follow, and pieces arranged
  // around the body may have to pass one another to meet.
  sewing_solver.self_collision_thickness = 0.0;
  // The body first, then the layers beneath (which keep the cloth further
  // out than the body does), then the floor.
  std::vector<Collider*> sewing_colliders = {&collider};
  if (layers) sewing_colliders.push_back(layers.get());
  sewing_colliders.push_back(&floor);
  const SewingReport sewn = sew(model, sewing_fabrics, sewing_solver, sewing, sewing_colliders);
  throw_if_unstable(sewn.stop, "sewing");
  report.sewn = sewn.sewn;
  report.cancelled = sewn.cancelled;
  report.sewing_steps = sewn.steps;
  report.seam_gap_max_mm = 1e3 * sewn.max_gap.back();
  if (!report.sewn) note_open_seams(model, garment, settings.sewing.gap_tolerance, report);
  report.seconds_sewing = seconds_since(start);
  if (settings.stop_after == DrapeStage::kSewn || report.cancelled) return finish(std::move(model));

  // Merging, then draping until at rest: with the layers beneath, all
  // together as one cloth that keeps from itself, so that this layer's
  // weight presses on them (a skirt's waist gathers the shirt under it).
  const Clock::time_point settle_start = Clock::now();
  MergedCloth merged = merge_sewn_pieces(model);
  result.on_gathered_seam = merged_flags(result.on_gathered_seam, merged);
  SolverSettings settle_settings = stepping;
  settle_settings.drag = settings.settle_drag;
  settle_settings.substeps = std::max(stepping.substeps, settings.settle_substeps);
  settle_settings.self_collision_thickness =
      layered_thickness(beneath, fabrics, settle_settings.self_collision_thickness);
  WornCloths worn(beneath, merged.model);
  // Between layers always; within each only with self-collision asked for.
  if (!beneath.empty()) {
    settle_settings.self_collision_layers =
        worn.layers(collider, settings.solver.self_collision_thickness > 0.0);
  }
  Collider* settle_colliders[] = {&collider, &floor};
  settle(worn.cloth(), joined_fabrics(beneath, garment, fabrics), settle_settings, settle_colliders,
         settings, report);
  worn.split(beneath, merged.model);
  report.seconds_settle = seconds_since(settle_start);
  DrapeResult done = finish(std::move(merged.model));
  const std::vector<TriangleMesh> rested = layer_surfaces(beneath, collider);
  judge_draped(garment, body, settings.grid_cm, rested, done);
  // The layers beneath, moved by this one: measured again where they rest.
  for (std::size_t i = 0; i < beneath.size(); ++i) {
    measure_cloth(collider, *beneath[i].result);
    judge_draped(*beneath[i].garment, body, beneath[i].settings->grid_cm,
                 std::span(rested).first(i), *beneath[i].result);
  }
  return done;
}

}  // namespace toile
