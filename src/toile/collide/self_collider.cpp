#include "toile/collide/self_collider.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

#include "toile/collide/collider.hpp"
#include "toile/collide/point_triangle.hpp"
#include "toile/error.hpp"

namespace toile {
namespace {

// A particle is over a triangle's face while its projection's barycentric
// coordinates are all above −this: a little beyond the edges, so that a
// particle crossing the cloth exactly at an edge is caught by both
// triangles that share it. Over a triangle one step away (a corner shares
// a triangle with the particle), only above 0: where the cloth is flat the
// particle lies on the line of that triangle's edge, beside the face, and
// only a fold brings it over.
constexpr double kFaceTolerance = 0.05;
// Of the thickness: the most a particle on the wrong side of another
// layer is moved back per substep (see resolve).
constexpr double kLayerReturn = 0.25;

// Teschner et al. 2003, "Optimized spatial hashing for collision detection
// of deformable objects": cells hashed into a table of prime-multiplied
// coordinates; a collision of two cells in the table only adds candidates
// that the exact tests reject.
std::uint64_t cell_hash(int i, int j, int k) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) * 73856093u) ^
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(j)) * 19349663u) ^
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(k)) * 83492791u);
}

// The particle's projection onto the plane of abc: its barycentric weights
// and signed distance along the unit normal; nothing for a degenerate
// triangle.
struct Projection {
  Eigen::Vector3d weights;  // of a, b, c
  Eigen::Vector3d normal;   // unit, (b − a) × (c − a)
  double distance;          // m, signed
};

bool project(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
             const Eigen::Vector3d& c, Projection& out) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const Eigen::Vector3d n = ab.cross(ac);
  const double n2 = n.squaredNorm();
  if (!(n2 > 1e-14 * std::max(ab.squaredNorm(), ac.squaredNorm()) *
                 std::max(ab.squaredNorm(), ac.squaredNorm()))) {
    return false;
  }
  const Eigen::Vector3d ap = p - a;
  const double v = ap.cross(ac).dot(n) / n2;
  const double w = ab.cross(ap).dot(n) / n2;
  out.weights = {1.0 - v - w, v, w};
  const double length = std::sqrt(n2);
  out.normal = n / length;
  out.distance = ap.dot(out.normal);
  return true;
}

struct Box {
  Eigen::Vector3d lo, hi;
};

Box triangle_box(std::span<const Eigen::Vector3d> x, const std::array<int, 3>& t, double grow) {
  const Eigen::Vector3d &a = x[t[0]], &b = x[t[1]], &c = x[t[2]];
  const Eigen::Vector3d g = Eigen::Vector3d::Constant(grow);
  return {a.cwiseMin(b).cwiseMin(c) - g, a.cwiseMax(b).cwiseMax(c) + g};
}

bool holds(const Box& box, const Eigen::Vector3d& p) {
  return (p.array() >= box.lo.array()).all() && (p.array() <= box.hi.array()).all();
}

}  // namespace

bool SelfCollider::pair_order(const Pair& l, const Pair& r) {
  return l.particle != r.particle ? l.particle < r.particle : l.triangle < r.triangle;
}

int TriangleHash::coord(double v) const {
  return static_cast<int>(std::floor(v / cell_));
}

void TriangleHash::build(std::span<const Eigen::Vector3d> x,
                         std::span<const std::array<int, 3>> triangles, double grow) {
  // Cells as large as a grown box is on average: each box spans one or two
  // cells along each axis.
  double extent = 0.0;
  boxes_.clear();
  for (const auto& t : triangles) {
    const Box box = triangle_box(x, t, grow);
    extent += (box.hi - box.lo).maxCoeff();
    boxes_.emplace_back(box.lo, box.hi);
  }
  cell_ = triangles.empty() ? 1.0 : extent / static_cast<double>(triangles.size());
  entries_.clear();
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& [lo, hi] = boxes_[t];
    for (int i = coord(lo.x()); i <= coord(hi.x()); ++i)
      for (int j = coord(lo.y()); j <= coord(hi.y()); ++j)
        for (int k = coord(lo.z()); k <= coord(hi.z()); ++k)
          entries_.emplace_back(cell_hash(i, j, k), static_cast<int>(t));
  }
  const std::size_t slots = std::max<std::size_t>(2 * entries_.size(), 1);
  // Counted per slot, summed to each slot's end, then filled from the end
  // down, which leaves start_[s] at the slot's first member.
  start_.assign(slots + 1, 0);
  for (auto& e : entries_) {
    e.first %= slots;
    ++start_[e.first];
  }
  for (std::size_t s = 1; s <= slots; ++s) start_[s] += start_[s - 1];
  members_.resize(entries_.size());
  for (const auto& e : entries_) members_[--start_[e.first]] = e.second;
}

std::span<const int> TriangleHash::near(const Eigen::Vector3d& p) const {
  const std::size_t slots = start_.size() - 1;
  const std::size_t s = cell_hash(coord(p.x()), coord(p.y()), coord(p.z())) % slots;
  return {members_.data() + start_[s], start_[s + 1] - start_[s]};
}

SelfCollider::SelfCollider(std::vector<std::array<int, 3>> triangles, std::vector<int> same_point,
                           double thickness, double friction)
    : triangles_(std::move(triangles)),
      same_point_(std::move(same_point)),
      thickness_(thickness),
      friction_(friction) {
  if (!(std::isfinite(thickness) && thickness > 0.0) || !(friction >= 0.0)) {
    throw InputError("self-collision: the thickness must be positive (m), the friction ≥ 0");
  }
  const int n = static_cast<int>(same_point_.size());
  for (const auto& t : triangles_) {
    for (const int v : t) {
      if (v < 0 || v >= n) {
        throw InputError("self-collision: a triangle's particle " + std::to_string(v) +
                         " is out of range (the cloth has " + std::to_string(n) + ")");
      }
    }
  }
  for (const int label : same_point_) {
    if (label < 0 || label >= n)
      throw InputError("self-collision: a particle's label is out of range");
  }
  // Each point's neighbours: the points it shares a triangle with.
  std::vector<std::vector<int>> around(same_point_.size());
  for (const auto& t : triangles_) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (i != j)
          around[static_cast<std::size_t>(same_point_[t[i]])].push_back(same_point_[t[j]]);
      }
    }
  }
  neighbour_start_.assign(around.size() + 1, 0);
  for (std::size_t i = 0; i < around.size(); ++i) {
    std::sort(around[i].begin(), around[i].end());
    around[i].erase(std::unique(around[i].begin(), around[i].end()), around[i].end());
    neighbour_start_[i + 1] = neighbour_start_[i] + around[i].size();
    neighbours_.insert(neighbours_.end(), around[i].begin(), around[i].end());
  }
  // A list then lasts until some particle has moved the thickness, and a
  // flat cloth's particle meets no triangle of its own sheet: the nearest
  // not around it is 0.7 grid steps away.
  margin_ = 2.0 * thickness_;
}

SelfCollider::Nearness SelfCollider::nearness(int particle, const std::array<int, 3>& t) const {
  const int label = same_point_[static_cast<std::size_t>(particle)];
  const auto first = neighbours_.begin() + static_cast<std::ptrdiff_t>(neighbour_start_[label]);
  const auto last = neighbours_.begin() + static_cast<std::ptrdiff_t>(neighbour_start_[label + 1]);
  Nearness nearness = Nearness::kApart;
  for (const int v : t) {
    const int other = same_point_[static_cast<std::size_t>(v)];
    if (other == label) return Nearness::kCorner;
    if (std::binary_search(first, last, other)) nearness = Nearness::kNeighbour;
  }
  return nearness;
}

void SelfCollider::set_free(std::vector<char> free) {
  if (!free.empty() && free.size() != same_point_.size()) {
    throw InputError("self-collision: the free particles do not match the cloth");
  }
  free_ = std::move(free);
}

void SelfCollider::set_layers(SelfCollisionLayers layers) {
  if (!layers.particle_layer.empty() && (layers.particle_layer.size() != same_point_.size() ||
                                         layers.outward.size() != triangles_.size())) {
    throw InputError("self-collision: the layers do not match the cloth");
  }
  layers_ = std::move(layers);
  listed_at_.clear();  // the list is built again, with the new rule
}

bool SelfCollider::list_is_stale(std::span<const Eigen::Vector3d> x) const {
  if (listed_at_.size() != x.size()) return true;
  const double limit2 = 0.25 * list_margin_ * list_margin_;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if ((x[i] - listed_at_[i]).squaredNorm() >= limit2) return true;
  }
  return false;
}

// From the positions at the start of the substep, which the last substep
// left clear of crossings, so that each pair's side is the side its
// particle comes from; the list reaches as far again as the farthest
// particle moves in this substep, so it holds every pair that can come
// within the thickness by its end.
void SelfCollider::build_pairs(std::span<const Eigen::Vector3d> x,
                               std::span<const Eigen::Vector3d> predicted) {
  double move2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    move2 = std::max(move2, (predicted[i] - x[i]).squaredNorm());
  list_margin_ = margin_ + 2.0 * std::sqrt(move2);
  const double reach = thickness_ + list_margin_;
  hash_.build(x, triangles_, reach);
  // Per particle, in parallel, each pair on the side its particle is now
  // (a pair's side is watched from then on, substep by substep).
  tbb::enumerable_thread_specific<std::vector<Pair>> found;
  tbb::parallel_for(tbb::blocked_range<int>(0, static_cast<int>(x.size()), 512),
                    [&](const tbb::blocked_range<int>& range) {
                      std::vector<Pair>& out = found.local();
                      for (int p = range.begin(); p != range.end(); ++p) find_pairs(x, p, out);
                    });
  pairs_.clear();
  for (const std::vector<Pair>& part : found) pairs_.insert(pairs_.end(), part.begin(), part.end());
  // In particle order, whatever the scheduling (the projection is
  // Gauss–Seidel, so the order is the result); a triangle hashed into
  // several cells of one slot listed a pair twice.
  std::sort(pairs_.begin(), pairs_.end(), pair_order);
  pairs_.erase(std::unique(pairs_.begin(), pairs_.end(),
                           [](const Pair& l, const Pair& r) {
                             return l.particle == r.particle && l.triangle == r.triangle;
                           }),
               pairs_.end());
  listed_at_.assign(x.begin(), x.end());
}

void SelfCollider::find_pairs(std::span<const Eigen::Vector3d> x, int p,
                              std::vector<Pair>& out) const {
  const double reach = thickness_ + list_margin_;
  const Eigen::Vector3d& xp = x[static_cast<std::size_t>(p)];
  for (const int t : hash_.near(xp)) {
    const auto& tri = triangles_[static_cast<std::size_t>(t)];
    // Between layers, the side the order prescribes: out of a lower
    // layer's triangle, into a higher one's.
    signed char prescribed = 0;
    if (!layers_.particle_layer.empty()) {
      const int mine = layers_.particle_layer[static_cast<std::size_t>(p)];
      const int theirs = layers_.particle_layer[tri[0]];
      if (mine == theirs && !layers_.within_layers) continue;
      if (mine != theirs) {
        const signed char out_side = layers_.outward[static_cast<std::size_t>(t)];
        prescribed = static_cast<signed char>(mine > theirs ? out_side : -out_side);
      }
    }
    if (!holds(triangle_box(x, tri, reach), xp)) continue;
    const Nearness near = nearness(p, tri);
    if (near == Nearness::kCorner) continue;
    const Eigen::Vector3d closest = closest_point_on_triangle(xp, x[tri[0]], x[tri[1]], x[tri[2]]);
    Projection proj;
    if ((xp - closest).squaredNorm() > reach * reach ||
        !project(xp, x[tri[0]], x[tri[1]], x[tri[2]], proj))
      continue;
    const auto side = static_cast<signed char>(proj.distance >= 0.0 ? 1 : -1);
    out.push_back(
        {p, t, prescribed != 0 ? prescribed : side, near == Nearness::kNeighbour, prescribed != 0});
  }
}

void SelfCollider::resolve(std::span<const Eigen::Vector3d> previous, std::span<Eigen::Vector3d> x,
                           std::span<const double> w) {
  if (list_is_stale(x)) build_pairs(previous, x);
  for (Pair& pair : pairs_) {
    const auto& t = triangles_[static_cast<std::size_t>(pair.triangle)];
    const std::size_t p = static_cast<std::size_t>(pair.particle);
    if (!pair.prescribed && !free_.empty() &&
        (free_[p] || free_[t[0]] || free_[t[1]] || free_[t[2]]))
      continue;
    Projection proj;
    if (!project(x[p], x[t[0]], x[t[1]], x[t[2]], proj)) continue;
    if (proj.weights.minCoeff() < (pair.neighbour ? 0.0 : -kFaceTolerance)) {
      if (!pair.prescribed) pair.side = static_cast<signed char>(proj.distance >= 0.0 ? 1 : -1);
      continue;
    }
    // A particle on the wrong side of another layer (the layers came
    // through each other before the order was imposed) goes back at most a
    // quarter thickness per substep: a whole hem pulled in at once, or a
    // particle pinched between two layers pushed both ways, would explode
    // (a full thickness did, on a hoody over a shirt).
    const double depth = pair.prescribed ? std::min(thickness_ - pair.side * proj.distance,
                                                    kLayerReturn * thickness_)
                                         : thickness_ - pair.side * proj.distance;
    if (depth <= 0.0) continue;
    const Eigen::Vector3d on_face = proj.weights.cwiseMax(0.0);
    const Eigen::Vector3d b = on_face / on_face.sum();
    const double wp = w[p];
    const double weight =
        wp + b[0] * b[0] * w[t[0]] + b[1] * b[1] * w[t[1]] + b[2] * b[2] * w[t[2]];
    if (weight == 0.0) continue;
    // Along the normal, to the thickness: C = side·(x_p − Σ bᵢ xᵢ)·n − h.
    const Eigen::Vector3d n = pair.side * proj.normal;
    const auto push = [&](const Eigen::Vector3d& delta) {  // δ of the particle against the face
      x[p] += (wp / weight) * delta;
      for (int k = 0; k < 3; ++k) x[t[k]] -= (b[k] * w[t[k]] / weight) * delta;
    };
    push(depth * n);
    // Friction on the two layers' relative sliding over the substep.
    if (friction_ > 0.0) {
      Eigen::Vector3d slide = x[p] - previous[p];
      for (int k = 0; k < 3; ++k) slide -= b[k] * (x[t[k]] - previous[t[k]]);
      slide -= slide.dot(n) * n;
      const double length = slide.norm();
      const double grip = friction_ * depth;
      push(-(length <= grip ? slide : Eigen::Vector3d(slide * (grip / length))));
    }
  }
}

}  // namespace toile
