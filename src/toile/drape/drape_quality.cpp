#include "toile/drape/drape_quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <optional>

#include "toile/disjoint_sets.hpp"
#include "toile/geometry/polygon.hpp"
#include "toile/mesh/self_intersection.hpp"

namespace toile {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// "1 hole", "3 holes".
std::string count(int n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string format(const char* pattern, double a, double b = 0.0) {
  char line[200];
  std::snprintf(line, sizeof line, pattern, a, b);
  return line;
}

// ---- the draped surface, found by a place on a piece ----------------------

// Each piece's triangles, bucketed by their uv, so that a point of the
// piece can be found on the draped surface (or found uncovered).
class PieceSurfaces {
 public:
  PieceSurfaces(const ClothModel& cloth, int pieces, double cell_cm)
      : cloth_(cloth), cell_(cell_cm), buckets_(static_cast<std::size_t>(pieces)) {
    for (std::size_t t = 0; t < cloth.triangles.size(); ++t) {
      const Triangle& tri = cloth.triangles[t];
      if (tri.piece < 0 || tri.piece >= pieces) continue;
      Vector2d lo = tri.uv_cm[0], hi = tri.uv_cm[0];
      for (const Vector2d& uv : tri.uv_cm) lo = lo.cwiseMin(uv), hi = hi.cwiseMax(uv);
      auto& cells = buckets_[static_cast<std::size_t>(tri.piece)];
      for (int i = cell_of(lo.x()); i <= cell_of(hi.x()); ++i)
        for (int j = cell_of(lo.y()); j <= cell_of(hi.y()); ++j)
          cells[{i, j}].push_back(static_cast<int>(t));
    }
  }

  // The draped point at `uv` of the piece when a triangle of it covers uv.
  std::optional<Vector3d> inside(int piece, const Vector2d& uv) const {
    const auto& cells = buckets_[static_cast<std::size_t>(piece)];
    const auto it = cells.find({cell_of(uv.x()), cell_of(uv.y())});
    if (it == cells.end()) return std::nullopt;
    for (int t : it->second) {
      const Vector3d w = barycentric(cloth_.triangles[static_cast<std::size_t>(t)], uv);
      if (w.minCoeff() >= -1e-9) return position(cloth_.triangles[static_cast<std::size_t>(t)], w);
    }
    return std::nullopt;
  }

 private:
  int cell_of(double cm) const { return static_cast<int>(std::floor(cm / cell_)); }

  static Vector3d barycentric(const Triangle& t, const Vector2d& p) {
    const Vector2d e1 = t.uv_cm[1] - t.uv_cm[0], e2 = t.uv_cm[2] - t.uv_cm[0], d = p - t.uv_cm[0];
    const double det = e1.x() * e2.y() - e1.y() * e2.x();
    if (std::abs(det) < 1e-12) return Vector3d(-1, -1, -1);
    const double b1 = (d.x() * e2.y() - d.y() * e2.x()) / det;
    const double b2 = (e1.x() * d.y() - e1.y() * d.x()) / det;
    return {1.0 - b1 - b2, b1, b2};
  }

  Vector3d position(const Triangle& t, const Vector3d& w) const {
    Vector3d p = Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
      p += w[k] * cloth_.positions[static_cast<std::size_t>(t.v[static_cast<std::size_t>(k)])];
    return p;
  }

  const ClothModel& cloth_;
  double cell_;
  std::vector<std::map<std::pair<int, int>, std::vector<int>>> buckets_;
};

// ---- boundary loops ------------------------------------------------------

struct Openings {
  int loops = 0;
  double length_cm = 0.0;
};

// The openings of the flat pattern: its outlines' edges that no seam sews,
// joined where seams join their ends, counted as loops, and their length.
Openings pattern_openings(const Garment& garment) {
  std::map<std::string, int> first;  // each piece's first vertex in one numbering
  int total = 0;
  for (const Piece& p : garment.pieces) {
    first[p.name] = total;
    total += static_cast<int>(p.outline.size());
  }
  std::vector<char> sewn(static_cast<std::size_t>(total), 0);  // edge k → k+1 of its piece
  DisjointSets same_point(total);
  const auto vertex = [&](const std::string& piece, int k) { return first.at(piece) + k; };
  const auto mark = [&](const Piece& piece, OutlineSpan span) {
    const int n = static_cast<int>(piece.outline.size());
    int k = span.from;
    do {
      sewn[static_cast<std::size_t>(vertex(piece.name, k))] = 1;
      k = (k + 1) % n;
    } while (k != span.to);
  };
  for (const Seam& seam : garment.seams) {
    const Piece* a = garment.find_piece(seam.a.piece);
    const Piece* b = garment.find_piece(seam.b.piece);
    if (!a || !b) continue;
    mark(*a, seam.a.span);
    mark(*b, seam.b.span);
    const int b_meets_a_from = seam.same_direction ? seam.b.span.from : seam.b.span.to;
    const int b_meets_a_to = seam.same_direction ? seam.b.span.to : seam.b.span.from;
    same_point.join(vertex(a->name, seam.a.span.from), vertex(b->name, b_meets_a_from));
    same_point.join(vertex(a->name, seam.a.span.to), vertex(b->name, b_meets_a_to));
  }
  // Free edges between joined points; their connected groups are the loops.
  DisjointSets loops(total);
  std::vector<char> on_free_edge(static_cast<std::size_t>(total), 0);
  Openings openings;
  for (const Piece& p : garment.pieces) {
    const int n = static_cast<int>(p.outline.size());
    for (int k = 0; k < n; ++k) {
      if (sewn[static_cast<std::size_t>(vertex(p.name, k))]) continue;
      openings.length_cm += (p.outline[static_cast<std::size_t>((k + 1) % n)] -
                             p.outline[static_cast<std::size_t>(k)])
                                .norm();
      const int u = same_point.find(vertex(p.name, k));
      const int v = same_point.find(vertex(p.name, (k + 1) % n));
      loops.join(u, v);
      on_free_edge[static_cast<std::size_t>(u)] = on_free_edge[static_cast<std::size_t>(v)] = 1;
    }
  }
  for (int v = 0; v < total; ++v) {
    if (on_free_edge[static_cast<std::size_t>(v)] && loops.find(v) == v) ++openings.loops;
  }
  return openings;
}

struct EdgeUse {
  int triangles = 0;
  std::array<int, 2> triangle{-1, -1};
  std::array<bool, 2> forward{};  // the edge runs low → high index in that triangle
};

std::map<std::pair<int, int>, EdgeUse> edge_uses(const ClothModel& cloth) {
  std::map<std::pair<int, int>, EdgeUse> edges;
  for (std::size_t t = 0; t < cloth.triangles.size(); ++t) {
    const auto& v = cloth.triangles[t].v;
    for (int k = 0; k < 3; ++k) {
      const int a = v[static_cast<std::size_t>(k)], b = v[static_cast<std::size_t>((k + 1) % 3)];
      EdgeUse& e = edges[std::minmax(a, b)];
      if (e.triangles < 2) {
        e.triangle[static_cast<std::size_t>(e.triangles)] = static_cast<int>(t);
        e.forward[static_cast<std::size_t>(e.triangles)] = a < b;
      }
      ++e.triangles;
    }
  }
  return edges;
}

Vector3d triangle_normal(const ClothModel& cloth, const Triangle& t) {
  const Vector3d& a = cloth.positions[static_cast<std::size_t>(t.v[0])];
  return (cloth.positions[static_cast<std::size_t>(t.v[1])] - a)
      .cross(cloth.positions[static_cast<std::size_t>(t.v[2])] - a);
}

double point_segment_distance(const Vector3d& q, const Vector3d& a, const Vector3d& b) {
  const Vector3d d = b - a;
  const double t = std::clamp((q - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * d - q).norm();
}

void measure_topology(const ClothModel& cloth, DrapeQuality& q) {
  const auto edges = edge_uses(cloth);
  DisjointSets loops(cloth.particle_count());
  std::vector<int> degree(static_cast<std::size_t>(cloth.particle_count()), 0);
  const double folded = std::cos(150.0 * std::numbers::pi / 180.0);
  for (const auto& [key, use] : edges) {
    if (use.triangles == 1) {
      // Its length on the flat piece, from the one triangle's corner uvs.
      const Triangle& t = cloth.triangles[static_cast<std::size_t>(use.triangle[0])];
      const auto corner = [&](int particle) {
        return t.uv_cm[static_cast<std::size_t>(std::find(t.v.begin(), t.v.end(), particle) -
                                                t.v.begin())];
      };
      q.free_edge_cm += (corner(key.first) - corner(key.second)).norm();
      loops.join(key.first, key.second);
      ++degree[static_cast<std::size_t>(key.first)];
      ++degree[static_cast<std::size_t>(key.second)];
    } else if (use.triangles > 2) {
      ++q.non_manifold_edges;
    } else {
      // Two triangles that run the edge the same way face opposite ways.
      const Vector3d n0 =
          triangle_normal(cloth, cloth.triangles[static_cast<std::size_t>(use.triangle[0])])
              .normalized();
      Vector3d n1 =
          triangle_normal(cloth, cloth.triangles[static_cast<std::size_t>(use.triangle[1])])
              .normalized();
      if (use.forward[0] == use.forward[1]) n1 = -n1;
      if (n0.allFinite() && n1.allFinite() && n0.dot(n1) < folded) ++q.folded_edges;
    }
  }
  // The loops: per group of connected boundary edges, its independent
  // cycles, edges − vertices + 1 (two loops that touch at a particle are two).
  std::vector<int> edges_in(degree.size(), 0), vertices_in(degree.size(), 0);
  for (const auto& [key, use] : edges) {
    if (use.triangles == 1) ++edges_in[static_cast<std::size_t>(loops.find(key.first))];
  }
  for (int v = 0; v < cloth.particle_count(); ++v) {
    if (degree[static_cast<std::size_t>(v)] > 0)
      ++vertices_in[static_cast<std::size_t>(loops.find(v))];
  }
  for (std::size_t r = 0; r < degree.size(); ++r) {
    if (vertices_in[r] > 0) q.boundary_loops += std::max(0, edges_in[r] - vertices_in[r] + 1);
  }
  for (const Triangle& t : cloth.triangles) {
    const double area_m2 = 0.5 * triangle_normal(cloth, t).norm();
    if (!(area_m2 >= 0.01 * rest_area(t))) ++q.degenerate_triangles;
  }
}

// ---- pieces' insides that no triangle covers ---------------------------

void measure_coverage(const Garment& garment, const PieceSurfaces& surfaces, double grid_cm,
                      DrapeQuality& q) {
  const double step = 0.5 * grid_cm;
  for (std::size_t k = 0; k < garment.pieces.size(); ++k) {
    const std::vector<Vec2>& outline = garment.pieces[k].outline;
    Vec2 lo = outline[0], hi = outline[0];
    for (const Vec2& v : outline) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / step)) + 1;
    const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / step)) + 1;
    // Samples a grid spacing or more inside the outline, where the
    // discretisation's triangles cover everything.
    std::vector<char> uncovered(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0);
    const auto at = [&](int i, int j) { return static_cast<std::size_t>(j) * nx + i; };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        // Off the grid's lines and diagonals, so a sample lies inside one
        // triangle, not on the edge of two.
        const Vec2 p = lo + step * Vec2(i + 0.31, j + 0.43);
        if (!geometry::polygon_contains(outline, p) ||
            geometry::polygon_outline_distance(outline, p) < grid_cm) {
          continue;
        }
        if (!surfaces.inside(static_cast<int>(k), p)) {
          uncovered[at(i, j)] = 1;
          q.uncovered_area_cm2 += step * step;
        }
      }
    DisjointSets patches(nx * ny);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (!uncovered[at(i, j)]) continue;
        if (i + 1 < nx && uncovered[at(i + 1, j)])
          patches.join(static_cast<int>(at(i, j)), static_cast<int>(at(i + 1, j)));
        if (j + 1 < ny && uncovered[at(i, j + 1)])
          patches.join(static_cast<int>(at(i, j)), static_cast<int>(at(i, j + 1)));
      }
    for (int s = 0; s < nx * ny; ++s) {
      if (uncovered[static_cast<std::size_t>(s)] && patches.find(s) == s) ++q.uncovered_patches;
    }
  }
}

// ---- seams after the merge -----------------------------------------------

// The particles of one side of a seam on the draped cloth, in order along
// the seam: the corners of the piece's boundary edges (edges of one of its
// triangles only) whose flat place lies on the side's span; for a dart,
// every corner there (a dart narrower than the grid is bridged by the mesh,
// its legs inside it).
std::vector<int> side_particles(const ClothModel& cloth, int piece, const std::vector<Vec2>& span,
                                double tolerance_cm, bool boundary_only) {
  std::map<std::pair<int, int>, std::pair<int, std::array<Vec2, 2>>> edges;  // uses, uvs
  for (const Triangle& t : cloth.triangles) {
    if (t.piece != piece) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      const int a = t.v[k], b = t.v[(k + 1) % 3];
      auto& e = edges[std::minmax(a, b)];
      ++e.first;
      e.second = a < b ? std::array<Vec2, 2>{t.uv_cm[k], t.uv_cm[(k + 1) % 3]}
                       : std::array<Vec2, 2>{t.uv_cm[(k + 1) % 3], t.uv_cm[k]};
    }
  }
  // Each particle's share along the span: the arc length to its nearest point.
  std::vector<double> arc = {0.0};
  for (std::size_t k = 0; k + 1 < span.size(); ++k)
    arc.push_back(arc.back() + (span[k + 1] - span[k]).norm());
  // Past the span's ends the next edge begins: a point there is on the
  // span only at its very end.
  const auto along = [&](const Vec2& p, double& distance) {
    double best = std::numeric_limits<double>::infinity(), at = 0.0;
    for (std::size_t k = 0; k + 1 < span.size(); ++k) {
      const Vec2 d = span[k + 1] - span[k];
      const double raw = (p - span[k]).dot(d) / std::max(d.squaredNorm(), 1e-300);
      const double t = std::clamp(raw, 0.0, 1.0);
      double dist = (span[k] + t * d - p).norm();
      const bool beyond = (k == 0 && raw < 0.0) || (k + 2 == span.size() && raw > 1.0);
      if (beyond && dist > 0.1 * tolerance_cm) dist = std::numeric_limits<double>::infinity();
      if (dist < best) best = dist, at = arc[k] + t * d.norm();
    }
    distance = best;
    return at;
  };
  std::map<int, double> share;
  for (const auto& [key, use] : edges) {
    if (boundary_only && use.first != 1) continue;
    for (int end = 0; end < 2; ++end) {
      double distance = 0.0;
      const double at = along(use.second[static_cast<std::size_t>(end)], distance);
      if (distance <= tolerance_cm) share[end == 0 ? key.first : key.second] = at;
    }
  }
  std::vector<std::pair<double, int>> ordered;
  for (const auto& [particle, at] : share) ordered.emplace_back(at, particle);
  std::sort(ordered.begin(), ordered.end());
  std::vector<int> side;
  for (const auto& [at, particle] : ordered) side.push_back(particle);
  return side;
}

double distance_to_line(const ClothModel& cloth, int particle, const std::vector<int>& line) {
  const Vector3d& p = cloth.positions[static_cast<std::size_t>(particle)];
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    best = std::min(best,
                    point_segment_distance(p, cloth.positions[static_cast<std::size_t>(line[k])],
                                           cloth.positions[static_cast<std::size_t>(line[k + 1])]));
  }
  if (line.size() == 1) best = (p - cloth.positions[static_cast<std::size_t>(line[0])]).norm();
  return best;
}

// A seam is closed when its sides' particles lie on each other's draped
// lines. One side's particles may lie between the other's (they slide
// along it, a gather), and a line of straight edges between them cuts the
// other's corners by a fraction of the grid: so at each particle the gap is
// the smaller of its own distance to the other line and that of the other
// side's particle nearest it. An open seam is far on both.
void measure_seams(const Garment& garment, const ClothModel& cloth, double grid_cm,
                   DrapeQuality& q) {
  std::map<std::string, int> index;
  for (std::size_t k = 0; k < garment.pieces.size(); ++k)
    index[garment.pieces[k].name] = static_cast<int>(k);
  for (const Seam& seam : garment.seams) {
    const Piece& a = *garment.find_piece(seam.a.piece);
    const Piece& b = *garment.find_piece(seam.b.piece);
    const bool boundary_only = !dart_of(a, seam);
    const std::vector<int> side_a = side_particles(
        cloth, index.at(a.name), span_points(a, seam.a.span), 0.25 * grid_cm, boundary_only);
    const std::vector<int> side_b = side_particles(
        cloth, index.at(b.name), span_points(b, seam.b.span), 0.25 * grid_cm, boundary_only);
    if (side_a.empty() || side_b.empty()) continue;  // an uncovered piece: a hole
    std::map<int, double> own;  // each particle's distance to the other side's line
    for (const int p : side_a) own[p] = distance_to_line(cloth, p, side_b);
    for (const int p : side_b)
      own[p] = std::min(own.count(p) ? own[p] : 1e300, distance_to_line(cloth, p, side_a));
    const auto nearest_other = [&](int p, const std::vector<int>& other) {
      int best = other.front();
      for (const int o : other) {
        if ((cloth.positions[static_cast<std::size_t>(o)] -
             cloth.positions[static_cast<std::size_t>(p)])
                .squaredNorm() < (cloth.positions[static_cast<std::size_t>(best)] -
                                  cloth.positions[static_cast<std::size_t>(p)])
                                     .squaredNorm()) {
          best = o;
        }
      }
      return best;
    };
    double worst = 0.0;
    for (const int p : side_a)
      worst = std::max(worst, std::min(own[p], own[nearest_other(p, side_b)]));
    for (const int p : side_b)
      worst = std::max(worst, std::min(own[p], own[nearest_other(p, side_a)]));
    if (1e3 * worst > q.seam_gap_after_merge_mm) {
      q.seam_gap_after_merge_mm = 1e3 * worst;
      q.widest_seam_after_merge = seam.name;
    }
  }
}

// ---- limbs and the floor ---------------------------------------------

// The median share of the limb's circumference its pieces cover, over
// slices along the limb.
LimbCoverage limb_coverage(const ClothModel& cloth, const BodyChain& chain,
                           const std::vector<char>& on_limb, double grid_cm) {
  constexpr int kBins = 12;
  constexpr double kReach = 0.25;  // m from the limb's axis
  const double slice = std::max(0.04, 0.02 * grid_cm);
  std::map<int, std::array<int, kBins>> slices;
  for (int i = 0; i < cloth.particle_count(); ++i) {
    if (!on_limb[static_cast<std::size_t>(cloth.piece[static_cast<std::size_t>(i)])]) continue;
    const Vector3d& p = cloth.positions[static_cast<std::size_t>(i)];
    const ChainPoint c = nearest_on_chain(chain, p);
    if (c.distance > kReach) continue;
    const Vector3d axis = (chain.joints[static_cast<std::size_t>(c.segment) + 1] -
                           chain.joints[static_cast<std::size_t>(c.segment)])
                              .normalized();
    // A frame round the axis: "up" the part of the vertical (or, for a
    // vertical limb, of the forward direction) across it.
    Vector3d up = std::abs(axis.y()) < 0.9 ? Vector3d::UnitY() : Vector3d::UnitZ();
    up = (up - up.dot(axis) * axis).normalized();
    const Vector3d side = axis.cross(up);
    const Vector3d r = p - c.closest;
    const double angle = std::atan2(r.dot(side), r.dot(up));
    const int bin =
        std::clamp(static_cast<int>((angle + std::numbers::pi) / (2 * std::numbers::pi) * kBins), 0,
                   kBins - 1);
    ++slices[static_cast<int>(std::floor(c.along / slice))][static_cast<std::size_t>(bin)];
  }
  LimbCoverage result;
  std::vector<double> shares;
  for (const auto& [k, bins] : slices) {
    int particles = 0, hit = 0;
    for (int n : bins) particles += n, hit += n > 0 ? 1 : 0;
    if (particles < kBins) continue;  // too few to tell
    shares.push_back(static_cast<double>(hit) / kBins);
  }
  result.slices = static_cast<int>(shares.size());
  if (!shares.empty()) {
    std::nth_element(shares.begin(),
                     shares.begin() + static_cast<std::ptrdiff_t>(shares.size() / 2), shares.end());
    result.coverage = shares[shares.size() / 2];
  }
  return result;
}

void measure_limbs(const Garment& garment, const ClothModel& cloth, double grid_cm,
                   const DrapeBody& body, const std::vector<BodyPart>& parts, DrapeQuality& q) {
  const BodySkeleton skeleton = body_skeleton(body.landmarks);
  for (const BodyPart part :
       {BodyPart::kLeftArm, BodyPart::kRightArm, BodyPart::kLeftLeg, BodyPart::kRightLeg}) {
    std::vector<char> on_limb(garment.pieces.size(), 0);
    std::vector<std::string> names;
    // Only pieces whose names say the limb (a sleeve, a trouser leg of a
    // side): a piece put there by where it starts may be a skirt's side
    // panel that a dataset laid out by the hand.
    for (std::size_t k = 0; k < parts.size(); ++k) {
      if (parts[k] == part && piece_role(garment.pieces[k].name).part == part)
        on_limb[k] = 1, names.push_back(garment.pieces[k].name);
    }
    if (names.empty()) continue;
    LimbCoverage c = limb_coverage(cloth, skeleton.chain(part), on_limb, grid_cm);
    c.part = part;
    c.pieces = std::move(names);
    q.limbs.push_back(std::move(c));
  }
  const double floor = mesh_bounds(body.mesh).min().y() - 0.01;
  for (const Vector3d& p : cloth.positions) {
    if (p.y() < floor) ++q.particles_below_floor;
  }
}

}  // namespace

int DrapeQuality::holes() const {
  return std::max(boundary_loops - pattern_openings, uncovered_patches);
}

bool DrapeQuality::torn_edges() const {
  return free_edge_cm > 1.01 * pattern_free_edge_cm + 0.5 * grid_cm;
}

DrapeQuality measure_drape_quality(const Garment& garment, const ClothModel& cloth, double grid_cm,
                                   const DrapeBody& body, const std::vector<BodyPart>& parts) {
  DrapeQuality q;
  q.measured = true;
  q.grid_cm = grid_cm;
  const Openings openings = pattern_openings(garment);
  q.pattern_openings = openings.loops;
  q.pattern_free_edge_cm = openings.length_cm;
  measure_topology(cloth, q);
  q.self_intersections = static_cast<int>(self_intersecting_pairs(cloth_surface(cloth)).size());
  const PieceSurfaces surfaces(cloth, static_cast<int>(garment.pieces.size()), grid_cm);
  measure_coverage(garment, surfaces, grid_cm, q);
  measure_seams(garment, cloth, grid_cm, q);
  measure_limbs(garment, cloth, grid_cm, body, parts, q);
  return q;
}

DrapeVerdict judge_drape(const RunMeasures& run, const DrapeQuality& q,
                         const QualityLimits& limits) {
  DrapeVerdict v;
  auto& why = v.reasons;
  if (run.cancelled) why.push_back("the run was stopped before it came to rest");
  if (!run.sewn || run.seam_gap_mm >= limits.seam_gap_mm) {
    why.push_back(
        format("the seams did not close: a gap of %.2f mm when sewing stopped (limit %.1f mm)",
               run.seam_gap_mm, limits.seam_gap_mm));
  }
  if (!run.at_rest && !run.cancelled) {
    why.push_back("the cloth did not come to rest within " + std::to_string(run.settle_steps) +
                  " steps");
  }
  if (run.penetrating_particles > limits.penetrating_particles) {
    why.push_back(count(run.penetrating_particles, "particle is", "particles are") +
                  " inside the body");
  }
  if (run.crossings_with_layers_below > limits.layer_crossings) {
    why.push_back(count(run.crossings_with_layers_below, "pair", "pairs") +
                  " of triangles cross the layers beneath");
  }
  if (run.particles_under_layers_below > limits.particles_under_layers) {
    why.push_back(count(run.particles_under_layers_below, "particle is", "particles are") +
                  " under the layers beneath");
  }
  if (run.strain_p99 >= limits.strain_p99) {
    why.push_back(
        format("strain p99 %.3f is over the limit %.2f", run.strain_p99, limits.strain_p99));
  }
  if (run.strain_max >= limits.strain_max) {
    why.push_back(
        format("strain max %.2f is over the limit %.2f", run.strain_max, limits.strain_max));
  }
  if (q.measured) {
    if (q.boundary_loops > q.pattern_openings) {
      why.push_back(count(q.boundary_loops - q.pattern_openings, "hole", "holes") +
                    ": the cloth has " + std::to_string(q.boundary_loops) +
                    " boundary loops where the pattern leaves " +
                    std::to_string(q.pattern_openings) + " openings");
    } else if (q.boundary_loops < q.pattern_openings) {
      why.push_back("openings closed: the cloth has " + std::to_string(q.boundary_loops) +
                    " boundary loops where the pattern leaves " +
                    std::to_string(q.pattern_openings));
    }
    if (q.uncovered_patches > 0) {
      why.push_back(
          count(q.uncovered_patches, "hole", "holes") +
          format(" inside the pieces (%.0f cm² that no triangle covers)", q.uncovered_area_cm2));
    }
    if (q.degenerate_triangles > 0) {
      why.push_back(count(q.degenerate_triangles, "triangle", "triangles") + " collapsed");
    }
    if (q.torn_edges()) {
      why.push_back(
          format("torn edges: the cloth's free edges are %.0f cm long where the pattern's "
                 "openings are %.0f cm",
                 q.free_edge_cm, q.pattern_free_edge_cm));
    }
    if (q.seam_gap_after_merge_mm >= limits.seam_gap_mm) {
      why.push_back("seam " + q.widest_seam_after_merge +
                    format(" is open by %.1f mm after the merge (limit %.1f mm)",
                           q.seam_gap_after_merge_mm, limits.seam_gap_mm));
    }
    for (const LimbCoverage& limb : q.limbs) {
      if (limb.slices == 0 || limb.coverage < limits.limb_coverage) {
        std::string pieces;
        for (const std::string& p : limb.pieces) pieces += (pieces.empty() ? "" : ", ") + p;
        why.push_back("the " + std::string(body_part_name(limb.part)) + "'s pieces (" + pieces +
                      ") " +
                      (limb.slices == 0 ? std::string("are not on it")
                                        : format("go round %.0f%% of it (limit %.0f%%)",
                                                 100 * limb.coverage, 100 * limits.limb_coverage)));
      }
    }
    if (q.particles_below_floor > 0) {
      why.push_back(count(q.particles_below_floor, "particle is", "particles are") +
                    " below the floor");
    }
  }
  v.ok = why.empty();
  return v;
}

}  // namespace toile
