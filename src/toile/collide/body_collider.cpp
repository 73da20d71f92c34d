#include "toile/collide/body_collider.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "toile/collide/point_triangle.hpp"
#include "toile/error.hpp"

namespace toile {

namespace {

// Slack (m) on every box test, far above rounding (1e-15 m at body scale)
// and below anything visible: a hit point the inside test accepts within its
// tolerance still passes the box tests that lead to it.
constexpr double kBoxSlack = 1e-6;
// Below this distance (m) the direction from the closest point is noise and
// the pseudonormal gives the normal instead.
constexpr double kTinyDistance = 1e-12;
// Proximity passes per particle and call: the first, and two more after a
// push that lands nearer than the offset to a neighbouring triangle.
constexpr int kProximityPasses = 3;
// A particle within this fraction of the offset counts as at the offset
// (squared: (1 − 10⁻⁹)²), so the second pass after a push onto a flat
// surface finds nothing to do.
constexpr double kProximityFraction2 = (1.0 - 1e-9) * (1.0 - 1e-9);
// Resting contact (see the header): the largest move per call (m²) and the
// largest drift from the last full test (m²) served by the contact's plane.
constexpr double kRestStep2 = 0.5e-3 * 0.5e-3;
constexpr double kRestDrift2 = 1e-3 * 1e-3;

// A feature's bit in BodyCollider::boundary_ (the face has none).
std::uint8_t feature_bit(TriangleFeature feature) {
  return feature == TriangleFeature::kFace
             ? std::uint8_t{0}
             : static_cast<std::uint8_t>(1u << (static_cast<int>(feature) - 1));
}
constexpr TriangleFeature kEdgeFeatures[] = {TriangleFeature::kEdgeAB, TriangleFeature::kEdgeBC,
                                             TriangleFeature::kEdgeCA};
constexpr TriangleFeature kVertexFeatures[] = {TriangleFeature::kVertexA, TriangleFeature::kVertexB,
                                               TriangleFeature::kVertexC};

Eigen::AlignedBox3d grown(Eigen::AlignedBox3d box, double by) {
  box.min().array() -= by;
  box.max().array() += by;
  return box;
}

Eigen::AlignedBox3d around(const Eigen::Vector3d& p, double radius) {
  return {p - Eigen::Vector3d::Constant(radius), p + Eigen::Vector3d::Constant(radius)};
}

}  // namespace

// Per-chunk counts, added to the atomics once per chunk.
struct BodyCollider::Tally {
  std::int64_t queries = 0, hits = 0, tests = 0, contacts = 0;
  std::vector<int> scratch;  ///< the inside search's candidates, reused along the chunk
};

TriangleMesh BodyCollider::morton_ordered(const TriangleMesh& body) {
  validate_mesh(body, "body collider mesh");
  TriangleMesh sorted;
  sorted.positions = body.positions;
  if (body.triangles.empty()) return sorted;
  const Eigen::AlignedBox3d bounds = mesh_bounds(body);
  const double scale = 1.0 / std::max(bounds.sizes().maxCoeff(), 1e-12);
  // 21 bits per axis, interleaved (Morton 1966; the bit tricks of Baert's "libmorton").
  const auto spread = [](std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  std::vector<std::pair<std::uint64_t, int>> keys;
  keys.reserve(body.triangles.size());
  for (std::size_t t = 0; t < body.triangles.size(); ++t) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k : body.triangles[t]) centroid += body.positions[static_cast<std::size_t>(k)];
    const Eigen::Vector3d unit =
        ((centroid / 3.0 - bounds.min()) * scale).cwiseMax(0.0).cwiseMin(1.0);
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k) {
      code |= spread(static_cast<std::uint64_t>(unit[k] * 2097151.0)) << k;
    }
    keys.emplace_back(code, static_cast<int>(t));
  }
  std::sort(keys.begin(), keys.end());
  sorted.triangles.reserve(keys.size());
  for (const auto& key : keys) {
    sorted.triangles.push_back(body.triangles[static_cast<std::size_t>(key.second)]);
  }
  return sorted;
}

BodyCollider::FloatBox BodyCollider::outward(const Eigen::AlignedBox3d& box) {
  // Rounding to float moves a value by at most half an ulp ≤ |f|·2⁻²⁴;
  // stepping |f|·1.2e-7 (≥ |f|·2⁻²³) further out, plus a hair for values
  // near 0, keeps the float box around the double one (without a libm
  // call: this runs a few times per particle and call).
  const auto widen = [](float f) { return std::abs(f) * 1.2e-7f + 1e-30f; };
  FloatBox f;
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const float lo = static_cast<float>(box.min()[k]), hi = static_cast<float>(box.max()[k]);
    f.lo[i] = lo - widen(lo);
    f.hi[i] = hi + widen(hi);
  }
  return f;
}

BodyCollider::BodyCollider(const TriangleMesh& body, const BodyColliderSettings& settings)
    : settings_(settings), body_(morton_ordered(body)), octree_(body_) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("body collider settings: " + what);
  };
  require(settings.friction >= 0.0, "friction must be ≥ 0");
  require(settings.skin_offset >= 0.0, "skin_offset must be ≥ 0 m");
  require(settings.cache_margin >= 0.0, "cache_margin must be ≥ 0 m");
  require(settings.inside_search > 0.0, "inside_search must be > 0 m");

  vertex_normals_ = vertex_normals(body_);
  const std::size_t n = body_.triangles.size();
  triangles_.resize(n);
  boxes_.resize(n);
  edge_normals_.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    Triangle& tri = triangles_[t];
    const auto& v = body_.triangles[t];
    tri.a = body_.positions[static_cast<std::size_t>(v[0])];
    tri.b = body_.positions[static_cast<std::size_t>(v[1])];
    tri.c = body_.positions[static_cast<std::size_t>(v[2])];
    const Eigen::Vector3d cross = (tri.b - tri.a).cross(tri.c - tri.a);
    const double area2 = cross.norm();
    tri.normal = area2 > 0.0 ? Eigen::Vector3d(cross / area2) : Eigen::Vector3d::Zero();
    boxes_[t] = outward(grown(Eigen::AlignedBox3d(tri.a.cwiseMin(tri.b).cwiseMin(tri.c),
                                                  tri.a.cwiseMax(tri.b).cwiseMax(tri.c)),
                              kBoxSlack));
  }
  // Edge pseudonormals: the sum of the two faces' normals (each face's angle
  // at an edge is π; Bærentzen & Aanæs 2005). Edges found by sorting keys.
  const std::vector<std::pair<std::int64_t, int>> edges = sorted_edges(body_);
  std::vector<char> boundary_vertex(body_.positions.size(), 0);
  boundary_.assign(n, 0);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (; j < edges.size() && edges[j].first == edges[i].first; ++j) {
      sum += triangles_[static_cast<std::size_t>(edges[j].second / 3)].normal;
    }
    for (std::size_t k = i; k < j; ++k) {
      edge_normals_[static_cast<std::size_t>(edges[k].second / 3)]
                   [static_cast<std::size_t>(edges[k].second % 3)] = sum;
    }
    if (j == i + 1) {  // an edge of one triangle: the surface's boundary
      const auto t = static_cast<std::size_t>(edges[i].second / 3);
      const int k = edges[i].second % 3;
      boundary_[t] |= feature_bit(kEdgeFeatures[k]);
      boundary_vertex[static_cast<std::size_t>(body_.triangles[t][static_cast<std::size_t>(k)])] =
          1;
      boundary_vertex[static_cast<std::size_t>(
          body_.triangles[t][static_cast<std::size_t>((k + 1) % 3)])] = 1;
    }
    i = j;
  }
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) {
      if (boundary_vertex[static_cast<std::size_t>(
              body_.triangles[t][static_cast<std::size_t>(k)])])
        boundary_[t] |= feature_bit(kVertexFeatures[k]);
    }
  }
}

bool BodyCollider::on_boundary(int triangle, TriangleFeature feature) const {
  return (boundary_[static_cast<std::size_t>(triangle)] & feature_bit(feature)) != 0;
}

// The octree's candidates `ids` (with their bounding boxes, when copied beside
// them, in `id_boxes`), or every triangle in brute-force mode; in increasing
// index order either way, so that ties resolve alike.
template <class Visit>
void BodyCollider::for_each_candidate(std::span<const int> ids, std::span<const FloatBox> id_boxes,
                                      Visit&& visit, std::int64_t& tests) const {
  if (settings_.use_octree) {
    if (id_boxes.empty()) {
      for (const int t : ids) visit(t, boxes_[static_cast<std::size_t>(t)]);
    } else {
      for (std::size_t i = 0; i < ids.size(); ++i) visit(ids[i], id_boxes[i]);
    }
    tests += static_cast<std::int64_t>(ids.size());
  } else {
    const int n = static_cast<int>(triangles_.size());
    for (int t = 0; t < n; ++t) visit(t, boxes_[static_cast<std::size_t>(t)]);
    tests += n;
  }
}

Eigen::Vector3d BodyCollider::pseudonormal(int triangle, TriangleFeature feature) const {
  const auto t = static_cast<std::size_t>(triangle);
  const auto vertex = [&](int k) {
    return vertex_normals_[static_cast<std::size_t>(
        body_.triangles[t][static_cast<std::size_t>(k)])];
  };
  switch (feature) {
    case TriangleFeature::kFace:
      return triangles_[t].normal;
    case TriangleFeature::kEdgeAB:
      return edge_normals_[t][0];
    case TriangleFeature::kEdgeBC:
      return edge_normals_[t][1];
    case TriangleFeature::kEdgeCA:
      return edge_normals_[t][2];
    case TriangleFeature::kVertexA:
      return vertex(0);
    case TriangleFeature::kVertexB:
      return vertex(1);
    case TriangleFeature::kVertexC:
      return vertex(2);
  }
  return triangles_[t].normal;
}

// One particle's query in one resolve() call: the phases of
// resolve_particle, sharing the particle's position, its cache and the
// contact it accumulates (the outward normal and how far the particle was
// moved along it; friction acts once, at the end).
class BodyCollider::ParticleQuery {
 public:
  ParticleQuery(const BodyCollider& collider, const Eigen::Vector3d& start, Eigen::Vector3d& p,
                double offset, ParticleCache& cache, Tally& tally)
      : c_(collider),
        start_(start),
        p_(p),
        offset_(offset),
        cache_(cache),
        tally_(tally),
        swept_(grown(Eigen::AlignedBox3d(start.cwiseMin(p), start.cwiseMax(p)),
                     offset + 10.0 * kBoxSlack)) {}

  // A particle resting against the body, moved little: held above its
  // contact's plane without a test (see the header).
  bool rest_on_contact(double friction) {
    if ((p_ - start_).squaredNorm() >= kRestStep2 ||
        (p_ - cache_.contact_anchor).squaredNorm() >= kRestDrift2) {
      return false;
    }
    ++tally_.hits;
    const Eigen::Vector3d& n = cache_.contact_normal;
    const double depth = offset_ - (p_ - cache_.contact_point).dot(n);
    if (depth > 0.0) {
      p_ += depth * n;
      apply_contact_friction(p_, start_, n, depth, friction);
    }
    cache_.left_at = p_;
    return true;
  }

  // The cached candidates made to cover the swept box (a hit when they did).
  void cover_swept() {
    if (c_.settings_.use_octree && !cache_.box.isEmpty() && cache_.box.contains(swept_)) {
      ++tally_.hits;
    }
    cover(swept_);
  }

  // A particle inside the body, within inside_search of the surface, goes
  // out through its nearest surface point. The search, rare after the first
  // call, looks wider than the cache covers: its own query, not cached.
  bool push_out_from_inside() {
    const double radius = c_.settings_.inside_search;
    const Eigen::AlignedBox3d box = around(p_, radius + 10.0 * kBoxSlack);
    if (c_.settings_.use_octree) {
      tally_.scratch.clear();
      c_.octree_.query(box, tally_.scratch);
    }
    const Nearest near = nearest_among(tally_.scratch, {}, box, radius);
    if (near.triangle < 0 || !c_.behind(p_, near.point, near.triangle, near.feature)) return false;
    push_out(near, false);
    return true;
  }

  // One pass over the candidates: Provot's test, the earliest crossing from
  // outside of a triangle's plane at a point inside it, which puts the
  // particle `offset` above that plane; without one, the nearest surface
  // point within the offset, in case the particle is too near it.
  bool first_crossing_or_too_near() {
    const Eigen::Vector3d motion = p_ - start_;
    const FloatBox swept_test = outward(swept_);
    const FloatBox near_test = outward(around(p_, offset_ + 10.0 * kBoxSlack));  // ⊆ swept
    Nearest near = start_search(offset_);
    double first_time = std::numeric_limits<double>::infinity();
    int first = -1;
    c_.for_each_candidate(
        cache_.candidates, cache_.boxes,
        [&](int t, const FloatBox& bounds) {
          if (!overlap(bounds, swept_test)) return;
          if (offset_ > 0.0 && overlap(bounds, near_test)) consider(t, near);
          const Triangle& tri = c_.triangles_[static_cast<std::size_t>(t)];
          if ((start_ - tri.a).dot(tri.normal) < 0.0) return;  // starts behind the plane
          if ((p_ - tri.a).dot(tri.normal) > 0.0) return;      // ends in front of it
          const std::optional<double> time = plane_crossing_time(start_, motion, tri.a, tri.normal);
          if (!time || *time >= first_time) return;
          if (inside_triangle(start_ + *time * motion, tri.a, tri.b, tri.c)) {
            first_time = *time;
            first = t;
          }
        },
        tally_.tests);
    if (first >= 0) {
      const Triangle& tri = c_.triangles_[static_cast<std::size_t>(first)];
      const double height = (p_ - tri.a).dot(tri.normal);  // ≤ 0: at or behind the plane
      respond(p_ + (offset_ - height) * tri.normal, tri.normal, offset_ - height);
      return true;
    }
    if (!too_near(near)) return false;
    proximity_response(near);
    return true;
  }

  void apply_friction(double friction) {
    apply_contact_friction(p_, start_, contact_normal_, depth_, friction);
  }

  // A proximity pass, without friction: offset above one triangle's plane,
  // or moved back along it by friction, the particle can be nearer than the
  // offset to its neighbours where the body curves.
  bool proximity() {
    if (!(offset_ > 0.0)) return false;
    const Nearest near = nearest_within(offset_);
    if (!too_near(near)) return false;
    proximity_response(near);
    return true;
  }

  bool still_too_near() { return too_near(nearest_within(offset_)); }

  // The contact the next call may rest on.
  void remember_contact() {
    cache_.resting = true;
    cache_.contact_normal = contact_normal_;
    cache_.contact_point = p_ - offset_ * contact_normal_;
    cache_.contact_anchor = p_;
    cache_.left_at = p_;
  }

 private:
  // Makes the cached candidates cover `box`: every triangle that may reach it.
  void cover(const Eigen::AlignedBox3d& box) {
    if (!c_.settings_.use_octree) return;
    if (!cache_.box.isEmpty() && cache_.box.contains(box)) return;
    cache_.box = grown(box, c_.settings_.cache_margin);
    cache_.candidates.clear();
    c_.octree_.query(cache_.box, cache_.candidates);
    tally_.tests += static_cast<std::int64_t>(cache_.candidates.size());
    const FloatBox cached = outward(cache_.box);
    std::erase_if(cache_.candidates,
                  [&](int t) { return !overlap(c_.boxes_[static_cast<std::size_t>(t)], cached); });
    cache_.boxes.clear();
    for (int t : cache_.candidates) cache_.boxes.push_back(c_.boxes_[static_cast<std::size_t>(t)]);
  }

  static Nearest start_search(double radius) {
    Nearest best;
    best.distance2 = radius * radius;
    return best;
  }

  // Keeps in `best` the nearer of it and triangle t's closest point to p
  // (lowest triangle index on ties, as candidates come in increasing order).
  void consider(int t, Nearest& best) const {
    const Triangle& tri = c_.triangles_[static_cast<std::size_t>(t)];
    const double height = (p_ - tri.a).dot(tri.normal);  // a lower bound on the distance
    if (height * height > best.distance2) return;
    const ClosestPoint c = closest_point_and_feature(p_, tri.a, tri.b, tri.c);
    const double d2 = (p_ - c.point).squaredNorm();
    if (d2 < best.distance2 || (best.triangle < 0 && d2 <= best.distance2)) {
      best = {t, c.point, d2, c.feature};
    }
  }

  // The nearest surface point to p within `radius` among the candidates
  // whose boxes meet `box`.
  Nearest nearest_among(std::span<const int> ids, std::span<const FloatBox> id_boxes,
                        const Eigen::AlignedBox3d& box, double radius) {
    const FloatBox test = outward(box);
    Nearest best = start_search(radius);
    c_.for_each_candidate(
        ids, id_boxes,
        [&](int t, const FloatBox& bounds) {
          if (overlap(bounds, test)) consider(t, best);
        },
        tally_.tests);
    return best;
  }

  // The nearest surface point to p within `radius`, from the cache.
  Nearest nearest_within(double radius) {
    const Eigen::AlignedBox3d box = around(p_, radius + 10.0 * kBoxSlack);
    cover(box);
    return nearest_among(cache_.candidates, cache_.boxes, box, radius);
  }

  Eigen::Vector3d normal_at(const Nearest& near) const {
    return c_.pseudonormal(near.triangle, near.feature);
  }

  // Nearer than the offset (less a hair, so that a particle just put at the
  // offset is not moved again by rounding).
  bool too_near(const Nearest& near) const {
    return near.triangle >= 0 && near.distance2 < offset_ * offset_ * kProximityFraction2;
  }

  // Moves p to `target` on the surface with outward normal n, `moved` along n.
  void respond(const Eigen::Vector3d& target, const Eigen::Vector3d& n, double moved) {
    p_ = target;
    contact_normal_ = n;
    depth_ += moved;
  }

  // Onto the closest surface point + offset, from either side.
  void push_out(const Nearest& near, bool outside) {
    const double distance = std::sqrt(near.distance2);
    const Eigen::Vector3d n =
        distance > kTinyDistance
            ? Eigen::Vector3d((outside ? p_ - near.point : near.point - p_) / distance)
            : normal_at(near).normalized();
    respond(near.point + offset_ * n, n, outside ? offset_ - distance : offset_ + distance);
  }

  void proximity_response(const Nearest& near) {
    push_out(near, !c_.behind(p_, near.point, near.triangle, near.feature));
  }

  const BodyCollider& c_;
  const Eigen::Vector3d& start_;
  Eigen::Vector3d& p_;
  const double offset_;
  ParticleCache& cache_;
  Tally& tally_;
  const Eigen::AlignedBox3d swept_;
  Eigen::Vector3d contact_normal_ = Eigen::Vector3d::Zero();
  double depth_ = 0.0;
};

// The phases of resolve() for one particle (the header's steps 1-3).
void BodyCollider::resolve_particle(const Eigen::Vector3d& start, Eigen::Vector3d& p, double offset,
                                    double friction, ParticleCache& cache, Tally& tally) const {
  ++tally.queries;
  // Side known: this collider left the particle outside at `start`, so a
  // move inside must cross the surface, which the continuous test sees.
  const bool side_known = cache.left_at == start;
  ParticleQuery query(*this, start, p, offset, cache, tally);
  if (side_known && cache.resting && query.rest_on_contact(friction)) return;
  query.cover_swept();
  const bool moved =
      (!side_known && query.push_out_from_inside()) || query.first_crossing_or_too_near();
  if (!moved) {
    cache.resting = false;
    cache.left_at = p;
    return;
  }
  query.apply_friction(friction);
  ++tally.contacts;
  int pass = 1;
  while (pass < kProximityPasses && query.proximity()) ++pass;
  // Still too near after every pass: squeezed in a crease narrower than two
  // offsets (under an arm), where each push lands too near the other side.
  // The particle stays where this collider left it, outside, rather than
  // shuttle between the two sides from call to call.
  if (pass == kProximityPasses && side_known && query.still_too_near()) {
    p = start;
    cache.resting = false;
    cache.left_at = p;
    return;
  }
  query.remember_contact();
}

void BodyCollider::resolve(std::span<const Eigen::Vector3d> previous,
                           std::span<Eigen::Vector3d> predicted,
                           std::span<const double> inverse_masses, const ContactParams& contact) {
  calls_.fetch_add(1, std::memory_order_relaxed);
  if (caches_.size() != predicted.size()) caches_.assign(predicted.size(), ParticleCache{});
  if (triangles_.empty()) return;
  const double offset = contact.offset + settings_.skin_offset;
  const double friction = std::sqrt(settings_.friction * std::max(contact.friction, 0.0));
  const auto chunk = [&](const tbb::blocked_range<std::size_t>& range) {
    Tally tally;
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      if (inverse_masses[i] == 0.0) continue;
      resolve_particle(previous[i], predicted[i], offset, friction, caches_[i], tally);
    }
    queries_.fetch_add(tally.queries, std::memory_order_relaxed);
    hits_.fetch_add(tally.hits, std::memory_order_relaxed);
    tests_.fetch_add(tally.tests, std::memory_order_relaxed);
    contacts_.fetch_add(tally.contacts, std::memory_order_relaxed);
  };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, predicted.size(), 64), chunk);
}

CollisionCounters BodyCollider::counters() const {
  return {calls_.load(), queries_.load(), hits_.load(), tests_.load(), contacts_.load()};
}

void BodyCollider::reset_counters() {
  for (std::atomic<std::int64_t>* c : {&calls_, &queries_, &hits_, &tests_, &contacts_})
    c->store(0);
}

double BodyCollider::signed_distance(const Eigen::Vector3d& p, double max_distance) const {
  const Eigen::AlignedBox3d box = around(p, max_distance + kBoxSlack);
  const FloatBox test = outward(box);
  std::vector<int> candidates;
  if (settings_.use_octree) octree_.query(box, candidates);
  const int n = static_cast<int>(triangles_.size());
  const std::size_t count = settings_.use_octree ? candidates.size() : static_cast<std::size_t>(n);
  double best2 = max_distance * max_distance;
  int best = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  TriangleFeature feature = TriangleFeature::kFace;
  for (std::size_t i = 0; i < count; ++i) {
    const int t = settings_.use_octree ? candidates[i] : static_cast<int>(i);
    if (!overlap(boxes_[static_cast<std::size_t>(t)], test)) continue;
    const Triangle& tri = triangles_[static_cast<std::size_t>(t)];
    const ClosestPoint c = closest_point_and_feature(p, tri.a, tri.b, tri.c);
    const double d2 = (p - c.point).squaredNorm();
    if (d2 < best2 || (best < 0 && d2 <= best2)) {
      best2 = d2, best = t, point = c.point, feature = c.feature;
    }
  }
  if (best < 0) return max_distance;
  const double distance = std::sqrt(best2);
  return behind(p, point, best, feature) ? -distance : distance;
}

}  // namespace toile
