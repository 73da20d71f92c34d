#include "toile/sim/sewing.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <tuple>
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

double max_seam_gap(const std::vector<Eigen::Vector3d>& positions, const ClothModel& model) {
  double gap = 0.0;
  for (const SeamPair& s : model.seams) {
    gap = std::max(
        gap, (positions[static_cast<std::size_t>(s.b)] - positions[static_cast<std::size_t>(s.a)])
                 .norm());
  }
  for (const SeamSlider& s : model.sliders) {
    if (!s.pulls) continue;
    gap = std::max(
        gap,
        (positions[static_cast<std::size_t>(s.particle)] - slider_target(positions, s)).norm());
  }
  return gap;
}

SewingReport sew(ClothModel& model, const FabricsByPiece& fabrics, const SolverSettings& settings,
                 const SewingSettings& sewing, std::span<Collider* const> colliders) {
  if (sewing.unload_steps < 1 || sewing.load_steps < 1 || sewing.max_phases < 1 ||
      sewing.max_steps < 1 || !(sewing.gap_tolerance > 0.0)) {
    throw InputError(
        "sewing settings: steps per phase and the caps must be at least 1, the gap tolerance "
        "positive");
  }
  SolverSettings sewing_settings = settings;
  sewing_settings.drag = sewing.drag;
  ClothSolver solver(with_seam_springs(model), fabrics, sewing_settings);
  for (Collider* c : colliders) solver.add_collider(*c);

  SewingReport report;
  const auto gap = [&] { return max_seam_gap(solver.state().positions, model); };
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

namespace {

// The step from a welded seam particle into its own piece, across the seam:
// its structural neighbour that is not on the seam and runs most nearly
// perpendicular to it (the seam's direction there from its neighbours on
// the seam). None at a corner, where no neighbour runs across.
std::optional<int> step_across(const ClothModel& model,
                               const std::vector<std::vector<int>>& structural,
                               const std::vector<char>& on_seam, int particle) {
  const Eigen::Vector2d& at = model.uv_cm[static_cast<std::size_t>(particle)];
  Eigen::Vector2d tangent = Eigen::Vector2d::Zero();
  for (const int u : structural[static_cast<std::size_t>(particle)]) {
    if (!on_seam[static_cast<std::size_t>(u)]) continue;
    Eigen::Vector2d d = model.uv_cm[static_cast<std::size_t>(u)] - at;
    if (d.dot(tangent) < 0) d = -d;
    tangent += d;
  }
  if (tangent.squaredNorm() == 0.0) return std::nullopt;
  tangent.normalize();
  std::optional<int> best;
  double best_sine = 0.7;  // within 45° of the perpendicular
  for (const int u : structural[static_cast<std::size_t>(particle)]) {
    if (on_seam[static_cast<std::size_t>(u)]) continue;
    const Eigen::Vector2d d = (model.uv_cm[static_cast<std::size_t>(u)] - at).normalized();
    const double sine = std::abs(tangent.x() * d.y() - tangent.y() * d.x());
    if (sine > best_sine) best_sine = sine, best = u;
  }
  return best;
}

}  // namespace

std::vector<Spring> bending_across_seams(const ClothModel& model, DisjointSets& welds) {
  const std::size_t n = model.positions.size();
  std::vector<std::vector<int>> structural(n);
  for (const Spring& s : model.springs) {
    if (s.kind != SpringKind::kStructural) continue;
    structural[static_cast<std::size_t>(s.a)].push_back(s.b);
    structural[static_cast<std::size_t>(s.b)].push_back(s.a);
  }
  std::vector<char> on_seam(n, 0);
  std::map<int, std::vector<int>> members;  // weld root → its particles
  for (const SeamPair& s : model.seams) {
    on_seam[static_cast<std::size_t>(s.a)] = on_seam[static_cast<std::size_t>(s.b)] = 1;
  }
  for (int i = 0; i < static_cast<int>(n); ++i) {
    if (on_seam[static_cast<std::size_t>(i)]) members[welds.find(i)].push_back(i);
  }
  for (const SeamSlider& s : model.sliders) {
    for (const int p : {s.particle, s.a, s.b}) on_seam[static_cast<std::size_t>(p)] = 1;
  }
  const auto uv = [&](int p) -> const Eigen::Vector2d& {
    return model.uv_cm[static_cast<std::size_t>(p)];
  };
  std::vector<Spring> springs;
  // A slider's particle lies at (1 − t) a + t b on the other piece: the
  // spring goes to the step across from the nearer of a and b, offset from
  // the slider's place along the seam.
  for (const SeamSlider& s : model.sliders) {
    const int q = s.t < 0.5 ? s.a : s.b;
    const auto in_p = step_across(model, structural, on_seam, s.particle);
    const auto in_q = step_across(model, structural, on_seam, q);
    if (!in_p || !in_q) continue;
    const double along = (uv(q) - ((1.0 - s.t) * uv(s.a) + s.t * uv(s.b))).norm();
    const double across = (uv(*in_p) - uv(s.particle)).norm() + (uv(*in_q) - uv(q)).norm();
    springs.push_back({*in_p, *in_q, 0.01 * std::hypot(across, along), 0.5, SpringKind::kBending});
  }
  for (const auto& [root, group] : members) {
    for (std::size_t i = 0; i < group.size(); ++i)
      for (std::size_t j = i + 1; j < group.size(); ++j) {
        const int a = group[i], b = group[j];
        if (model.piece[static_cast<std::size_t>(a)] == model.piece[static_cast<std::size_t>(b)]) {
          continue;
        }
        const auto in_a = step_across(model, structural, on_seam, a);
        const auto in_b = step_across(model, structural, on_seam, b);
        if (!in_a || !in_b) continue;
        // At rest the seam lies flat: the two steps in line.
        const double rest_cm = (uv(*in_a) - uv(a)).norm() + (uv(*in_b) - uv(b)).norm();
        springs.push_back({*in_a, *in_b, 0.01 * rest_cm, 0.5, SpringKind::kBending});
      }
  }
  return springs;
}

namespace {

// A slider zips no nearer an end of its two than this share of the way
// (its place moved by at most that much): a triangle the zip makes there
// must keep some area.
constexpr double kZipEnd = 0.02;

// Merged, two springs can join the same two particles: along a seam both
// pieces' edges now run through the same particles, and along an eased or
// gathered one each piece gives the link its own rest length (the longer
// side's longer by the ease; on a 2:1 gather one side's skip-one bending
// spring joins what the other side's structural spring does). Two springs
// on one pair with different rest lengths fight every substep, and the
// cloth there never comes to rest; one is kept, the shorter: the seam is as
// long as its shorter side, and the longer side is eased (compressed) into
// it, as sewn.
void keep_one_spring_per_pair(std::vector<Spring>& springs) {
  std::map<std::pair<int, int>, std::size_t> kept;
  std::vector<char> drop(springs.size(), 0);
  for (std::size_t k = 0; k < springs.size(); ++k) {
    const auto [it, fresh] = kept.try_emplace(std::minmax(springs[k].a, springs[k].b), k);
    if (fresh) continue;
    std::size_t& first = it->second;
    if (springs[k].rest_length < springs[first].rest_length) {
      drop[first] = 1;
      first = k;
    } else {
      drop[k] = 1;
    }
  }
  std::size_t next = 0;
  for (std::size_t k = 0; k < springs.size(); ++k)
    if (!drop[k]) springs[next++] = springs[k];
  springs.resize(next);
}

// The sliders zipped into the other side: each slider's particle becomes a
// corner of the other piece's triangle along its two, which is split into a
// fan, and the structural spring between its two into a chain through it.
// The seam is then closed in the mesh itself, as a welded pair is: no
// constraint holds it, so nothing fights the collisions there. Returns the
// sliders it could not zip (their two are no edge of one triangle).
std::vector<SeamSlider> zip_sliders(const ClothModel& model, const std::vector<int>& new_index,
                                    ClothModel& out) {
  struct Zip {
    double t;  // from the edge's lower particle to its higher
    int particle;
    SeamSlider slider;
  };
  std::map<std::tuple<int, int, int>, std::vector<Zip>> by_edge;  // (low, high, piece)
  for (const SeamSlider& s : model.sliders) {
    const double t = std::clamp(s.t, kZipEnd, 1.0 - kZipEnd);
    const int a = new_index[static_cast<std::size_t>(s.a)];
    const int b = new_index[static_cast<std::size_t>(s.b)];
    const int p = new_index[static_cast<std::size_t>(s.particle)];
    if (p == a || p == b || a == b) continue;
    const int piece = model.piece[static_cast<std::size_t>(s.a)];
    by_edge[{std::min(a, b), std::max(a, b), piece}].push_back({a < b ? t : 1.0 - t, p, s});
  }
  std::map<std::tuple<int, int, int>, std::vector<std::size_t>> triangles_of_edge;
  for (std::size_t t = 0; t < out.triangles.size(); ++t) {
    const Triangle& tri = out.triangles[t];
    for (std::size_t k = 0; k < 3; ++k) {
      const int a = tri.v[k], b = tri.v[(k + 1) % 3];
      triangles_of_edge[{std::min(a, b), std::max(a, b), tri.piece}].push_back(t);
    }
  }
  std::map<std::pair<int, int>, std::size_t> spring_of;
  for (std::size_t k = 0; k < out.springs.size(); ++k) {
    if (out.springs[k].kind == SpringKind::kStructural) {
      spring_of[std::minmax(out.springs[k].a, out.springs[k].b)] = k;
    }
  }
  // How many triangles of any piece use each edge: a zip must not make an
  // edge of three (where the other piece's mesh does not run along the
  // seam, as beside a corner its discretisation cut).
  std::map<std::pair<int, int>, int> uses;
  for (const Triangle& tri : out.triangles) {
    for (std::size_t k = 0; k < 3; ++k) ++uses[std::minmax(tri.v[k], tri.v[(k + 1) % 3])];
  }
  std::vector<SeamSlider> unzipped;
  std::vector<std::size_t> dropped_springs;
  for (auto& [edge, zips] : by_edge) {
    const auto found = triangles_of_edge.find(edge);
    if (found == triangles_of_edge.end() || found->second.size() != 1) {
      for (const Zip& z : zips) unzipped.push_back(z.slider);
      continue;
    }
    std::sort(zips.begin(), zips.end(), [](const Zip& x, const Zip& y) { return x.t < y.t; });
    const std::size_t index = found->second.front();
    Triangle& tri = out.triangles[index];
    std::size_t k = 0;
    const std::pair<int, int> wanted{std::get<0>(edge), std::get<1>(edge)};
    while (std::pair<int, int>(std::minmax(tri.v[k], tri.v[(k + 1) % 3])) != wanted) ++k;
    const int from = tri.v[k], to = tri.v[(k + 1) % 3], corner = tri.v[(k + 2) % 3];
    const Eigen::Vector2d uv_from = tri.uv_cm[k], uv_to = tri.uv_cm[(k + 1) % 3];
    const Eigen::Vector2d uv_corner = tri.uv_cm[(k + 2) % 3];
    // The edge from `from` to `to` through the zipped particles, in order.
    std::vector<int> chain{from};
    std::vector<Eigen::Vector2d> uvs{uv_from};
    const bool ascending = from < to;
    for (std::size_t z = 0; z < zips.size(); ++z) {
      const Zip& zip = zips[ascending ? z : zips.size() - 1 - z];
      const double share = ascending ? zip.t : 1.0 - zip.t;
      chain.push_back(zip.particle);
      uvs.push_back((1.0 - share) * uv_from + share * uv_to);
    }
    chain.push_back(to);
    uvs.push_back(uv_to);
    // The fan's edges along the seam may exist once (the other side's), its
    // inner edges to the corner not at all.
    bool fits = true;
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
      fits = fits && uses[std::minmax(chain[i], chain[i + 1])] < 2;
      if (i > 0) fits = fits && uses[std::minmax(chain[i], corner)] == 0;
    }
    if (!fits) {
      for (const Zip& z : zips) unzipped.push_back(z.slider);
      continue;
    }
    --uses[std::minmax(from, to)];
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
      ++uses[std::minmax(chain[i], chain[i + 1])];
      if (i > 0) uses[std::minmax(chain[i], corner)] = 2;
    }
    const int piece = tri.piece;
    // The fan keeps the triangle's other two edges (to and from its
    // corner), which a later zip may split: they move to the fan's ends.
    const auto moved = [&](int a, int b, std::size_t to_index) {
      auto& list = triangles_of_edge[{std::min(a, b), std::max(a, b), piece}];
      std::replace(list.begin(), list.end(), index, to_index);
    };
    moved(to, corner, chain.size() > 2 ? out.triangles.size() + chain.size() - 3 : index);
    tri = Triangle{{chain[0], chain[1], corner}, {uvs[0], uvs[1], uv_corner}, piece};
    for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
      out.triangles.push_back(
          Triangle{{chain[i], chain[i + 1], corner}, {uvs[i], uvs[i + 1], uv_corner}, piece});
    }
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
      const int a = chain[i], b = chain[i + 1];
      triangles_of_edge[{std::min(a, b), std::max(a, b), piece}] = {
          i == 0 ? index : out.triangles.size() - (chain.size() - 1) + i};
    }
    if (const auto spring = spring_of.find(std::minmax(from, to)); spring != spring_of.end()) {
      const Spring original = out.springs[spring->second];
      dropped_springs.push_back(spring->second);
      for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
        // A later zip may split this link again (a fan's corner edge).
        spring_of[std::minmax(chain[i], chain[i + 1])] = out.springs.size();
        out.springs.push_back({chain[i], chain[i + 1], 0.01 * (uvs[i + 1] - uvs[i]).norm(),
                               original.warp_share, SpringKind::kStructural});
      }
    }
  }
  std::sort(dropped_springs.rbegin(), dropped_springs.rend());
  for (const std::size_t k : dropped_springs)
    out.springs.erase(out.springs.begin() + static_cast<std::ptrdiff_t>(k));
  return unzipped;
}

}  // namespace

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

  for (Spring s : bending_across_seams(model, welds)) {
    s.a = merged.new_index[s.a];
    s.b = merged.new_index[s.b];
    if (s.a != s.b) out.springs.push_back(s);
  }
  for (Spring s : model.springs) {
    s.a = merged.new_index[s.a];
    s.b = merged.new_index[s.b];
    if (s.kind != SpringKind::kSeam && s.a != s.b) out.springs.push_back(s);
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
  for (SeamSlider s : zip_sliders(model, merged.new_index, out)) {
    for (int* p : {&s.particle, &s.a, &s.b}) *p = merged.new_index[*p];
    out.sliders.push_back(s);
  }
  keep_one_spring_per_pair(out.springs);
  return merged;
}

}  // namespace toile
