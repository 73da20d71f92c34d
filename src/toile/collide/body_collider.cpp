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
};

BodyCollider::BodyCollider(const TriangleMesh& body, const BodyColliderSettings& settings)
    : body_(&body), settings_(settings), octree_(body) {
  validate_mesh(body, "body collider mesh");
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("body collider settings: " + what);
  };
  require(settings.friction >= 0.0, "friction must be ≥ 0");
  require(settings.skin_offset >= 0.0, "skin_offset must be ≥ 0 m");
  require(settings.cache_margin >= 0.0, "cache_margin must be ≥ 0 m");
  require(settings.inside_search > 0.0, "inside_search must be > 0 m");

  vertex_normals_ = vertex_normals(body);
  const std::size_t n = body.triangles.size();
  triangles_.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    Triangle& tri = triangles_[t];
    for (int k = 0; k < 3; ++k)
      tri.vertex[static_cast<std::size_t>(k)] = body.triangles[t][static_cast<std::size_t>(k)];
    tri.a = body.positions[static_cast<std::size_t>(tri.vertex[0])];
    tri.b = body.positions[static_cast<std::size_t>(tri.vertex[1])];
    tri.c = body.positions[static_cast<std::size_t>(tri.vertex[2])];
    const Eigen::Vector3d cross = (tri.b - tri.a).cross(tri.c - tri.a);
    const double area2 = cross.norm();
    tri.normal = area2 > 0.0 ? Eigen::Vector3d(cross / area2) : Eigen::Vector3d::Zero();
  }
  // Edge pseudonormals: the sum of the two faces' normals (each face's angle
  // at an edge is π; Bærentzen & Aanæs 2005). Edges found by sorting keys.
  std::vector<std::pair<std::int64_t, int>> edges;  // (key, triangle · 3 + local edge)
  edges.reserve(3 * n);
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::int64_t u = triangles_[t].vertex[static_cast<std::size_t>(k)];
      const std::int64_t v = triangles_[t].vertex[static_cast<std::size_t>((k + 1) % 3)];
      edges.emplace_back(std::min(u, v) * (std::int64_t{1} << 32) + std::max(u, v),
                         static_cast<int>(3 * t) + k);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (; j < edges.size() && edges[j].first == edges[i].first; ++j) {
      sum += triangles_[static_cast<std::size_t>(edges[j].second / 3)].normal;
    }
    for (std::size_t k = i; k < j; ++k) {
      triangles_[static_cast<std::size_t>(edges[k].second / 3)]
          .edge_normal[static_cast<std::size_t>(edges[k].second % 3)] = sum;
    }
    i = j;
  }
  for (std::vector<double>* v : {&lo_x_, &lo_y_, &lo_z_, &hi_x_, &hi_y_, &hi_z_}) v->resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    const Triangle& tri = triangles_[t];
    const Eigen::Vector3d lo = tri.a.cwiseMin(tri.b).cwiseMin(tri.c).array() - kBoxSlack;
    const Eigen::Vector3d hi = tri.a.cwiseMax(tri.b).cwiseMax(tri.c).array() + kBoxSlack;
    lo_x_[t] = lo.x(), lo_y_[t] = lo.y(), lo_z_[t] = lo.z();
    hi_x_[t] = hi.x(), hi_y_[t] = hi.y(), hi_z_[t] = hi.z();
  }
}

bool BodyCollider::box_overlaps(int triangle, const Eigen::AlignedBox3d& box) const {
  const auto t = static_cast<std::size_t>(triangle);
  return lo_x_[t] <= box.max().x() && hi_x_[t] >= box.min().x() && lo_y_[t] <= box.max().y() &&
         hi_y_[t] >= box.min().y() && lo_z_[t] <= box.max().z() && hi_z_[t] >= box.min().z();
}

// The octree's candidates for the cached box, or every triangle (brute force),
// in increasing index order either way, so that ties resolve alike.
template <class Visit>
void BodyCollider::for_each_candidate(const ParticleCache& cache, Visit&& visit) const {
  if (settings_.use_octree) {
    for (int t : cache.candidates) visit(t);
  } else {
    const int n = static_cast<int>(triangles_.size());
    for (int t = 0; t < n; ++t) visit(t);
  }
}

Eigen::Vector3d BodyCollider::pseudonormal(int triangle, TriangleFeature feature) const {
  const Triangle& tri = triangles_[static_cast<std::size_t>(triangle)];
  switch (feature) {
    case TriangleFeature::kFace:
      return tri.normal;
    case TriangleFeature::kEdgeAB:
      return tri.edge_normal[0];
    case TriangleFeature::kEdgeBC:
      return tri.edge_normal[1];
    case TriangleFeature::kEdgeCA:
      return tri.edge_normal[2];
    case TriangleFeature::kVertexA:
      return vertex_normals_[static_cast<std::size_t>(tri.vertex[0])];
    case TriangleFeature::kVertexB:
      return vertex_normals_[static_cast<std::size_t>(tri.vertex[1])];
    case TriangleFeature::kVertexC:
      return vertex_normals_[static_cast<std::size_t>(tri.vertex[2])];
  }
  return tri.normal;
}

void BodyCollider::resolve_particle(const Eigen::Vector3d& start, Eigen::Vector3d& p, double offset,
                                    double friction, ParticleCache& cache, Tally& tally) const {
  ++tally.queries;
  // Side known: this collider left the particle outside at `start`, so a
  // move inside must cross the surface, which the continuous test sees.
  const bool side_known = cache.left_at == start;
  const Eigen::AlignedBox3d swept =
      grown(Eigen::AlignedBox3d(start.cwiseMin(p), start.cwiseMax(p)), offset + 10.0 * kBoxSlack);
  const Eigen::AlignedBox3d inside_box = around(p, settings_.inside_search);
  Eigen::AlignedBox3d needed = swept;
  if (!side_known) needed.extend(inside_box);
  // Makes the cached candidates cover `box`: every triangle that may reach it.
  const auto cover = [&](const Eigen::AlignedBox3d& box) {
    if (!settings_.use_octree) return;
    if (!cache.box.isEmpty() && cache.box.contains(box)) return;
    cache.box = grown(box, settings_.cache_margin);
    cache.candidates.clear();
    octree_.query(cache.box, cache.candidates);
    tally.tests += static_cast<std::int64_t>(cache.candidates.size());
    std::erase_if(cache.candidates, [&](int t) { return !box_overlaps(t, cache.box); });
  };
  if (settings_.use_octree && !cache.box.isEmpty() && cache.box.contains(needed)) ++tally.hits;
  cover(needed);

  // Moves p to `target` on the surface with outward normal n, the depth
  // being how far along n it moved; friction follows once, at the end.
  Eigen::Vector3d contact_normal = Eigen::Vector3d::Zero();
  double depth = 0.0;
  const auto respond = [&](const Eigen::Vector3d& target, const Eigen::Vector3d& n, double moved) {
    p = target;
    contact_normal = n;
    depth += moved;
  };
  // Onto the closest surface point + offset, from either side.
  const auto push_out = [&](const Nearest& near, bool outside) {
    const double distance = std::sqrt(near.distance2);
    const Eigen::Vector3d n =
        distance > kTinyDistance
            ? Eigen::Vector3d((outside ? p - near.point : near.point - p) / distance)
            : near.pseudonormal.normalized();
    respond(near.point + offset * n, n, outside ? offset - distance : offset + distance);
  };
  // The nearest surface point to p within `radius`, lowest triangle index on ties.
  const auto nearest_within = [&](double radius) {
    cover(around(p, radius + 10.0 * kBoxSlack));
    Nearest best;
    best.distance2 = radius * radius;
    const Eigen::AlignedBox3d box = around(p, radius + kBoxSlack);
    for_each_candidate(cache, [&](int t) {
      ++tally.tests;
      if (!box_overlaps(t, box)) return;
      const Triangle& tri = triangles_[static_cast<std::size_t>(t)];
      const ClosestPoint c = closest_point_and_feature(p, tri.a, tri.b, tri.c);
      const double d2 = (p - c.point).squaredNorm();
      if (d2 < best.distance2 || (best.triangle < 0 && d2 <= best.distance2)) {
        best = {t, c.point, d2, pseudonormal(t, c.feature)};
      }
    });
    return best;
  };

  bool moved = false;
  if (!side_known) {
    const Nearest near = nearest_within(settings_.inside_search);
    if (near.triangle >= 0 && (p - near.point).dot(near.pseudonormal) < 0.0) {
      push_out(near, false);
      moved = true;
    }
  }
  if (!moved) {
    // Provot's test: the earliest crossing, from outside, of a triangle's
    // plane at a point inside it.
    const Eigen::Vector3d motion = p - start;
    double first_time = std::numeric_limits<double>::infinity();
    int first = -1;
    for_each_candidate(cache, [&](int t) {
      ++tally.tests;
      if (!box_overlaps(t, swept)) return;
      const Triangle& tri = triangles_[static_cast<std::size_t>(t)];
      if ((start - tri.a).dot(tri.normal) < 0.0) return;  // starts behind the plane
      const std::optional<double> time = plane_crossing_time(start, motion, tri.a, tri.normal);
      if (!time || *time >= first_time) return;
      if (inside_triangle(start + *time * motion, tri.a, tri.b, tri.c)) {
        first_time = *time;
        first = t;
      }
    });
    if (first >= 0) {
      const Triangle& tri = triangles_[static_cast<std::size_t>(first)];
      const double height = (p - tri.a).dot(tri.normal);  // ≤ 0: at or behind the plane
      respond(p + (offset - height) * tri.normal, tri.normal, offset - height);
      moved = true;
    }
  }
  // Proximity: nearer than the offset to the surface, on either side.
  const auto proximity = [&] {
    if (!(offset > 0.0)) return false;
    const Nearest near = nearest_within(offset);
    if (near.triangle < 0 || !(near.distance2 < offset * offset * kProximityFraction2)) {
      return false;
    }
    push_out(near, (p - near.point).dot(near.pseudonormal) >= 0.0);
    return true;
  };
  if (!moved) moved = proximity();
  if (!moved) {
    cache.left_at = p;
    return;
  }
  // Coulomb friction on the tangential displacement over the substep.
  Eigen::Vector3d tangential = p - start;
  tangential -= tangential.dot(contact_normal) * contact_normal;
  const double slide = tangential.norm();
  const double grip = friction * depth;
  p -= slide <= grip ? tangential : Eigen::Vector3d(tangential * (grip / slide));
  ++tally.contacts;
  // Offset above one triangle's plane, or moved back along it by friction,
  // can be nearer than offset to its neighbours where the body curves:
  // a few more proximity passes, without friction.
  for (int pass = 1; pass < kProximityPasses && proximity(); ++pass) {
  }
  cache.left_at = p;
}

void BodyCollider::resolve(std::span<const Eigen::Vector3d> previous,
                           std::span<Eigen::Vector3d> predicted,
                           std::span<const double> inverse_masses,
                           const ContactParams& contact) const {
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

void BodyCollider::reset_counters() const {
  for (std::atomic<std::int64_t>* c : {&calls_, &queries_, &hits_, &tests_, &contacts_})
    c->store(0);
}

double BodyCollider::signed_distance(const Eigen::Vector3d& p, double max_distance) const {
  const Eigen::AlignedBox3d box = around(p, max_distance + kBoxSlack);
  std::vector<int> candidates;
  if (settings_.use_octree) octree_.query(box, candidates);
  const int n = static_cast<int>(triangles_.size());
  const std::size_t count = settings_.use_octree ? candidates.size() : static_cast<std::size_t>(n);
  double best2 = max_distance * max_distance;
  int best = -1;
  Eigen::Vector3d point, normal;
  for (std::size_t i = 0; i < count; ++i) {
    const int t = settings_.use_octree ? candidates[i] : static_cast<int>(i);
    if (!box_overlaps(t, box)) continue;
    const Triangle& tri = triangles_[static_cast<std::size_t>(t)];
    const ClosestPoint c = closest_point_and_feature(p, tri.a, tri.b, tri.c);
    const double d2 = (p - c.point).squaredNorm();
    if (d2 < best2 || (best < 0 && d2 <= best2)) {
      best2 = d2, best = t, point = c.point, normal = pseudonormal(t, c.feature);
    }
  }
  if (best < 0) return max_distance;
  const double distance = std::sqrt(best2);
  return (p - point).dot(normal) < 0.0 ? -distance : distance;
}

}  // namespace toile
