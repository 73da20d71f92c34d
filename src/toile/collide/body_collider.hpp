#pragma once
// The body collider (docs/paper.md §4.1): the cloth's particles against a
// closed, outward-wound triangle mesh of the body. Candidate triangles come
// from the octree (Octree); each is tested with Provot's continuous
// point–plane test (Eq. 7–9) and the inside test at the crossing time, then,
// without a crossing, by proximity to the closest point. The response is
// positional, like PlaneCollider's: the particle goes onto the surface plus
// the offset, its inward motion is removed, and Coulomb friction acts on its
// tangential displacement (Macklin et al. 2014). Inside/outside comes from
// angle-weighted pseudonormals (Bærentzen & Aanæs 2005, "Signed distance
// computation using the angle weighted pseudonormal").
//
// Open surfaces: the layer a garment rests on (a draped shirt under a
// hoody) is an open sheet wound to face away from the body. A point whose
// nearest surface point lies on the sheet's boundary (an edge of one
// triangle, or a vertex on one) is outside, whichever side it is on: below
// a shirt's hem and nearer the legs is not under the shirt. A closed body
// has no boundary, so nothing changes for it.
//
// Speed: each particle keeps the candidate list of a box grown by
// cache_margin around its swept box, and reuses it while later swept boxes
// stay inside; a particle proved outside at the end of one call (its next
// `previous` is the position this collider left it at) needs no inside
// search in the next. A particle resting against the body (it moved less
// than 0.5 mm since, and drifted less than 1 mm from where the last full
// test put it against the surface) is held above that contact's plane
// without a test: within 0.03 mm of the surface where it curves with a
// radius of 2 cm or more. Results do not depend on the cache or on the threads:
// the brute-force mode (every triangle tested) gives the same positions.

#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "toile/collide/collider.hpp"
#include "toile/collide/octree.hpp"
#include "toile/collide/point_triangle.hpp"
#include "toile/mesh/triangle_mesh.hpp"

namespace toile {

struct BodyColliderSettings {
  bool use_octree = true;  ///< false: the brute-force reference, every triangle tested
  /// The body's (skin's) Coulomb coefficient. A contact uses the geometric
  /// mean sqrt(friction · contact.friction) with the fabric's: symmetric,
  /// and zero when either surface is frictionless.
  double friction = 0.5;
  /// m kept between cloth and body in addition to contact.offset
  /// (commercial tools keep ~3 mm).
  double skin_offset = 0.003;
  /// m around a particle's swept box that its cached candidate list covers.
  double cache_margin = 0.003;
  /// m around a particle whose inside/outside is not known (first call, or
  /// moved by someone else since this collider's last call) searched for the
  /// nearest surface; a particle deeper inside than this is not recovered.
  double inside_search = 0.02;
};

struct CollisionCounters {
  std::int64_t calls = 0;             ///< resolve() calls
  std::int64_t particle_queries = 0;  ///< particles examined (inverse mass > 0)
  std::int64_t cache_hits = 0;        ///< of those, served by their cached candidate list
  std::int64_t triangle_tests = 0;    ///< candidate triangles examined (bounding box test included)
  std::int64_t contacts = 0;          ///< particles moved
};

class BodyCollider final : public Collider {
 public:
  /// `body`: closed, outward-wound (counter-clockwise seen from outside),
  /// or an open sheet wound to face outward (see the header), in metres; the collider keeps its own
  /// copy, its triangles reordered (Morton order) for memory locality. Throws InputError for an
  /// invalid mesh or negative settings.
  BodyCollider(const TriangleMesh& body, const BodyColliderSettings& settings = {});

  /// Per particle with inverse mass > 0, in parallel (TBB; each particle on
  /// its own, so the result does not depend on scheduling), with
  /// offset = contact.offset + skin_offset:
  ///  1. a particle whose side is not known and lies inside the body (within
  ///     inside_search of the surface) goes out along its nearest surface;
  ///  2. else the earliest crossing, from outside, of a triangle's plane at
  ///     a point inside that triangle (Provot's Eq. 9) puts it `offset` above
  ///     that triangle's plane;
  ///  3. else a predicted point nearer than `offset` to the surface (either
  ///     side) goes to the closest surface point + offset along the normal.
  /// Friction then cancels a tangential displacement (from `previous`)
  /// shorter than μ·depth and shortens a longer one by μ·depth, depth being
  /// how far the particle was moved along the normal. Not to be called from
  /// two threads at once (the per-particle caches are shared).
  void resolve(std::span<const Eigen::Vector3d> previous, std::span<Eigen::Vector3d> predicted,
               std::span<const double> inverse_masses, const ContactParams& contact) override;

  /// Totals since construction or the last reset_counters().
  CollisionCounters counters() const;
  void reset_counters();

  /// Signed distance (m) from p to the body surface, negative inside (the
  /// sign of (p − closest point) · the angle-weighted pseudonormal of the
  /// face, edge or vertex the closest point lies on), searched within
  /// `max_distance` (m): +max_distance when no surface is nearer.
  double signed_distance(const Eigen::Vector3d& p, double max_distance) const;

  /// The octree, over the collider's copy of the body (triangles reordered).
  const Octree& octree() const { return octree_; }
  const BodyColliderSettings& settings() const { return settings_; }

 private:
  // What the tests read for every candidate, 96 bytes; the pseudonormals,
  // needed only for the nearest one, live apart.
  struct Triangle {
    Eigen::Vector3d a, b, c;
    Eigen::Vector3d normal;  ///< unit (zero for a degenerate triangle)
  };
  /// A bounding box in floats, rounded outward: one cache line holds 2.7.
  struct FloatBox {
    std::array<float, 3> lo, hi;
  };
  struct Nearest {
    int triangle = -1;
    Eigen::Vector3d point;
    double distance2 = 0.0;
    TriangleFeature feature = TriangleFeature::kFace;  ///< where on the triangle the point lies
  };
  struct ParticleCache {
    Eigen::AlignedBox3d box;  ///< empty: nothing cached
    std::vector<int> candidates;
    std::vector<FloatBox> boxes;  ///< the candidates' bounding boxes, copied: read in sequence
    Eigen::Vector3d left_at = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    /// Resting contact: the surface point and outward normal the last full
    /// test put the particle against, and where it left the particle then.
    bool resting = false;
    Eigen::Vector3d contact_point, contact_normal, contact_anchor;
  };
  struct Tally;

  static FloatBox outward(const Eigen::AlignedBox3d& box);
  // Branch-free (& on ints rather than && on bools): the outcome is hard
  // to predict.
  static bool overlap(const FloatBox& t, const FloatBox& box) {
    const auto test = [](bool b) { return static_cast<int>(b); };
    return (test(t.lo[0] <= box.hi[0]) & test(t.hi[0] >= box.lo[0]) & test(t.lo[1] <= box.hi[1]) &
            test(t.hi[1] >= box.lo[1]) & test(t.lo[2] <= box.hi[2]) & test(t.hi[2] >= box.lo[2])) !=
           0;
  }
  static TriangleMesh morton_ordered(const TriangleMesh& body);
  class ParticleQuery;
  template <class Visit>
  void for_each_candidate(std::span<const int> ids, std::span<const FloatBox> id_boxes,
                          Visit&& visit, std::int64_t& tests) const;
  Eigen::Vector3d pseudonormal(int triangle, TriangleFeature feature) const;
  /// The feature lies on the surface's boundary (an open sheet's): never inside.
  bool on_boundary(int triangle, TriangleFeature feature) const;
  /// Inside: behind the surface at its nearest point `point` on `feature`.
  bool behind(const Eigen::Vector3d& p, const Eigen::Vector3d& point, int triangle,
              TriangleFeature feature) const {
    return !on_boundary(triangle, feature) &&
           (p - point).dot(pseudonormal(triangle, feature)) < 0.0;
  }
  void resolve_particle(const Eigen::Vector3d& start, Eigen::Vector3d& p, double offset,
                        double friction, ParticleCache& cache, Tally& tally) const;

  BodyColliderSettings settings_;
  // The body with its triangles in Morton order of their centroids, so that
  // a particle's candidates lie close together in memory; the octree and
  // every index below refer to this order.
  TriangleMesh body_;
  Octree octree_;
  std::vector<Triangle> triangles_;
  std::vector<FloatBox> boxes_;                               ///< each triangle's, grown by 1 µm
  std::vector<std::array<Eigen::Vector3d, 3>> edge_normals_;  ///< pseudonormals of ab, bc, ca
  std::vector<Eigen::Vector3d> vertex_normals_;
  /// Per triangle, the features on the boundary, a bit each (feature_bit:
  /// TriangleFeature's order). All zero on a closed body.
  std::vector<std::uint8_t> boundary_;
  std::vector<ParticleCache> caches_;  ///< per particle of the cloth being resolved
  std::atomic<std::int64_t> calls_{0}, queries_{0}, hits_{0}, tests_{0}, contacts_{0};
};

}  // namespace toile
