#include "toile/sim/sewing.hpp"

#include <algorithm>
#include <set>
#include <utility>

#include "toile/disjoint_sets.hpp"
#include "toile/error.hpp"

namespace toile {

ClothModel with_seam_springs(const ClothModel& model) {
  ClothModel with_seams = model;
  for (const SeamPair& s : model.seams) {
    with_seams.springs.push_back(make_spring(model, s.a, s.b, SpringKind::kSeam));
  }
  return with_seams;
}

double max_seam_gap(std::span<const Eigen::Vector3d> positions, std::span<const SeamPair> seams) {
  double gap = 0.0;
  for (const SeamPair& s : seams) gap = std::max(gap, (positions[s.b] - positions[s.a]).norm());
  return gap;
}

SewingReport sew(ClothModel& model, const FabricsByPiece& fabrics, const SolverSettings& settings,
                 const SewingSettings& sewing, std::span<const Collider* const> colliders) {
  if (sewing.unload_steps < 1 || sewing.load_steps < 1 || sewing.max_phases < 1 ||
      sewing.max_steps < 1 || !(sewing.gap_tolerance > 0.0)) {
    throw InputError(
        "sewing settings: steps per phase and the caps must be at least 1, the gap tolerance "
        "positive");
  }
  SolverSettings sewing_settings = settings;
  sewing_settings.drag = sewing.drag;
  ClothSolver solver(with_seam_springs(model), fabrics, sewing_settings);
  for (const Collider* c : colliders) solver.add_collider(*c);

  SewingReport report;
  const auto gap = [&] { return max_seam_gap(solver.state().positions, model.seams); };
  report.max_gap.push_back(gap());
  report.sewn = report.max_gap.back() < sewing.gap_tolerance;
  for (bool unload = true; !report.sewn && !report.cancelled && report.stop.ok() &&
                           report.phases < sewing.max_phases && report.steps < sewing.max_steps;
       unload = !unload) {
    ++report.phases;
    const int phase_steps = unload ? sewing.unload_steps : sewing.load_steps;
    for (int i = 0; i < phase_steps && report.steps < sewing.max_steps; ++i) {
      report.stop = solver.step(unload ? kUnloadPhase : kLoadPhase);
      if (!report.stop.ok()) break;
      ++report.steps;
      report.max_gap.push_back(gap());
      report.sewn = report.max_gap.back() < sewing.gap_tolerance;
      if (sewing.on_step) sewing.on_step(report.steps, report.max_gap.back(), solver.state());
      if (report.sewn) break;
      if (sewing.cancelled && sewing.cancelled()) {
        report.cancelled = true;
        break;
      }
    }
  }
  model.positions = solver.state().positions;
  return report;
}

MergedCloth merge_sewn_pieces(const ClothModel& model) {
  const int n = model.particle_count();
  DisjointSets welds(n);
  for (const SeamPair& s : model.seams) welds.join(s.a, s.b);

  MergedCloth merged;
  ClothModel& out = merged.model;
  merged.new_index.assign(n, -1);
  std::vector<int> members;  // particles welded into each new one
  for (int i = 0; i < n; ++i) {
    const int root = welds.find(i);
    if (root == i) {
      merged.new_index[i] = out.particle_count();
      out.positions.push_back(model.positions[i]);
      out.uv_cm.push_back(model.uv_cm[i]);
      out.piece.push_back(model.piece[i]);
      members.push_back(1);
    } else {  // roots come first (lowest index), so root's new index is set
      const int j = merged.new_index[i] = merged.new_index[root];
      out.positions[j] += model.positions[i];
      ++members[j];
    }
  }
  for (std::size_t j = 0; j < members.size(); ++j) out.positions[j] /= members[j];

  std::set<std::pair<int, int>> spring_pairs;
  for (Spring s : model.springs) {
    s.a = merged.new_index[s.a];
    s.b = merged.new_index[s.b];
    if (s.kind == SpringKind::kSeam || s.a == s.b) continue;
    if (spring_pairs.insert(std::minmax(s.a, s.b)).second) out.springs.push_back(s);
  }
  std::set<std::array<int, 3>> triangle_sets;
  for (Triangle t : model.triangles) {
    for (int& v : t.v) v = merged.new_index[v];
    std::array<int, 3> sorted = t.v;
    std::sort(sorted.begin(), sorted.end());
    if (sorted[0] == sorted[1] || sorted[1] == sorted[2]) continue;
    if (triangle_sets.insert(sorted).second) out.triangles.push_back(t);
  }
  std::set<int> fixed;
  for (int f : model.fixed) {
    if (fixed.insert(merged.new_index[f]).second) out.fixed.push_back(merged.new_index[f]);
  }
  for (ConstraintTarget c : model.constraints) {
    c.particle = merged.new_index[c.particle];
    out.constraints.push_back(c);
  }
  return merged;
}

}  // namespace toile
