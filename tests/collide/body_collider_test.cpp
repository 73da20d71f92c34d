#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "collide/collide_test_util.hpp"
#include "toile/collide/body_collider.hpp"
#include "toile/error.hpp"

namespace toile {
namespace {

using V = Eigen::Vector3d;

const TriangleMesh& unit_box() {
  static const TriangleMesh box = test::box_mesh(V::Constant(-0.5), V::Constant(0.5));
  return box;
}

// One particle through resolve(); returns its corrected position.
V resolve_one(BodyCollider& collider, const V& previous, const V& predicted,
              const ContactParams& contact) {
  std::vector<V> p = {predicted};
  collider.resolve(std::vector<V>{previous}, p, std::vector<double>{1.0}, contact);
  return p[0];
}

BodyColliderSettings frictionless() {
  BodyColliderSettings s;
  s.friction = 0.0;
  s.skin_offset = 0.0;
  return s;
}

TEST(BodyCollider, ParticleThroughAFaceStopsAtTheOffset) {
  BodyCollider box(unit_box(), frictionless());
  // Down through the top face (y = 0.5) at t = 0.5, to 0.2 below it.
  EXPECT_TRUE(resolve_one(box, V(0.1, 0.7, 0.2), V(0.1, 0.3, 0.2), {0.01, 0.0})
                  .isApprox(V(0.1, 0.51, 0.2), 1e-14));
  // Slanted: the tangential motion is kept without friction.
  EXPECT_TRUE(resolve_one(box, V(0.1, 0.7, 0.2), V(0.3, 0.4, 0.0), {0.01, 0.0})
                  .isApprox(V(0.3, 0.51, 0.0), 1e-14));
  // The earliest hit: through the side face x = 0.5 first (t = 0.25), not the top.
  const V side = resolve_one(box, V(0.6, 0.45, 0.0), V(0.2, 0.55, 0.0), {0.01, 0.0});
  EXPECT_TRUE(side.isApprox(V(0.51, 0.55, 0.0), 1e-14)) << side.transpose();
  EXPECT_EQ(box.counters().contacts, 3);
}

TEST(BodyCollider, ParallelMotionNearTheFace) {
  BodyCollider box(unit_box(), frictionless());
  // Sliding along the top face 2 mm above it with a 5 mm offset: lifted to 5 mm.
  EXPECT_TRUE(resolve_one(box, V(-0.2, 0.502, 0.1), V(0.2, 0.502, 0.1), {0.005, 0.0})
                  .isApprox(V(0.2, 0.505, 0.1), 1e-14));
  // Sliding exactly in the face's plane: no division by zero, lifted too.
  EXPECT_TRUE(resolve_one(box, V(-0.2, 0.5, 0.1), V(0.2, 0.5, 0.1), {0.005, 0.0})
                  .isApprox(V(0.2, 0.505, 0.1), 1e-14));
  // 1 cm above with a 5 mm offset: untouched.
  EXPECT_EQ(resolve_one(box, V(-0.2, 0.51, 0.1), V(0.2, 0.51, 0.1), {0.005, 0.0}),
            V(0.2, 0.51, 0.1));
}

TEST(BodyCollider, GrazingEdgesAreHit) {
  BodyCollider box(unit_box(), frictionless());
  // Exactly through the diagonal shared by the top face's two triangles
  // (corners (−.5, .5, −.5) and (.5, .5, .5)).
  EXPECT_TRUE(resolve_one(box, V(0.2, 0.6, 0.2), V(0.2, 0.4, 0.2), {0.01, 0.0})
                  .isApprox(V(0.2, 0.51, 0.2), 1e-14));
  // Diagonally through the box's edge x = y = 0.5: out on one of its faces.
  const V out = resolve_one(box, V(0.6, 0.6, 0.0), V(0.4, 0.4, 0.0), {0.01, 0.0});
  EXPECT_TRUE(out.isApprox(V(0.4, 0.51, 0.0), 1e-14) || out.isApprox(V(0.51, 0.4, 0.0), 1e-14))
      << out.transpose();
}

TEST(BodyCollider, ParticleRestingAtTheOffsetStays) {
  BodyColliderSettings settings;
  settings.skin_offset = 0.125;
  BodyCollider box(unit_box(), settings);
  std::vector<V> previous = {V(0.1, 0.75, 0.1), V(0.75, 0.0, 0.2)};  // 0.125 + 0.125 off
  std::vector<V> p = previous;
  const std::vector<double> w = {1.0, 1.0};
  for (int call = 0; call < 3; ++call) {
    box.resolve(previous, p, w, {0.125, 0.5});
    EXPECT_EQ(p, previous);
  }
  EXPECT_EQ(box.counters().contacts, 0);
  EXPECT_EQ(box.counters().calls, 3);
  EXPECT_EQ(box.counters().particle_queries, 6);
  EXPECT_EQ(box.counters().cache_hits, 4);  // the first call fills the caches
}

// A unit cube rotated by `degrees` about z: its top face is a slope.
TriangleMesh inclined_box(double degrees) {
  TriangleMesh mesh = test::box_mesh(V::Constant(-0.5), V::Constant(0.5));
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, V::UnitZ()).toRotationMatrix();
  for (V& p : mesh.positions) p = r * p;
  return mesh;
}

TEST(BodyCollider, StaticFrictionOnAGentleSlope) {
  const double angle = 20.0;  // tan 20° = 0.36 < μ = sqrt(0.5 · 0.5)
  const TriangleMesh mesh = inclined_box(angle);
  BodyCollider slope(mesh, BodyColliderSettings{true, 0.5, 0.0});
  const V up = Eigen::AngleAxisd(angle * std::numbers::pi / 180.0, V::UnitZ()) * V::UnitY();
  const V rest = 0.5 * up + 0.01 * up;      // on the top face's centre, at the 1 cm offset
  const V fallen = rest + V(0, -0.004, 0);  // gravity over a substep
  EXPECT_TRUE(resolve_one(slope, rest, fallen, {0.01, 0.5}).isApprox(rest, 1e-12));
}

TEST(BodyCollider, KineticFrictionOnASteepSlope) {
  const double angle = 40.0, radians = angle * std::numbers::pi / 180.0;  // tan 40° = 0.84 > 0.5
  const TriangleMesh mesh = inclined_box(angle);
  BodyCollider slope(mesh, BodyColliderSettings{true, 0.5, 0.0});
  const V up = Eigen::AngleAxisd(radians, V::UnitZ()) * V::UnitY();
  const V rest = 0.51 * up;
  const double drop = 0.004;
  const V got = resolve_one(slope, rest, rest + V(0, -drop, 0), {0.01, 0.5});
  // The drop splits into drop·cos into the slope (the depth) and drop·sin
  // down it; friction takes μ·depth off the slide.
  const V downhill = (V(0, -1, 0) - V(0, -1, 0).dot(up) * up).normalized();
  const double slide = drop * std::sin(radians) - 0.5 * drop * std::cos(radians);
  EXPECT_TRUE(got.isApprox(rest + slide * downhill, 1e-12)) << got.transpose();
}

TEST(BodyCollider, ParticleStartingInsideIsPushedOut) {
  BodyCollider box(unit_box(), frictionless());
  // 1 cm under the top face, not moving: out through the top.
  EXPECT_TRUE(resolve_one(box, V(0.1, 0.49, 0.0), V(0.1, 0.49, 0.0), {0.005, 0.0})
                  .isApprox(V(0.1, 0.505, 0.0), 1e-14));
  // Deeper than the inside search (2 cm by default): given up on.
  EXPECT_EQ(resolve_one(box, V(0.1, 0.4, 0.0), V(0.1, 0.4, 0.0), {0.005, 0.0}), V(0.1, 0.4, 0.0));
  BodyColliderSettings deep = frictionless();
  deep.inside_search = 0.2;
  BodyCollider searching(unit_box(), deep);
  EXPECT_TRUE(resolve_one(searching, V(0.1, 0.4, 0.0), V(0.1, 0.4, 0.0), {0.005, 0.0})
                  .isApprox(V(0.1, 0.505, 0.0), 1e-14));
}

TEST(BodyCollider, FixedParticlesAndBadSettings) {
  BodyCollider box(unit_box(), frictionless());
  std::vector<V> p = {V(0, 0.4, 0)};
  box.resolve(std::vector<V>{V(0, 0.6, 0)}, p, std::vector<double>{0.0}, {0.01, 0.0});
  EXPECT_EQ(p[0], V(0, 0.4, 0));
  EXPECT_EQ(box.counters().particle_queries, 0);
  EXPECT_THROW(BodyCollider(unit_box(), BodyColliderSettings{true, -1.0, 0.0}), InputError);
  TriangleMesh broken = unit_box();
  broken.triangles[3] = {0, 0, 1};
  EXPECT_THROW(BodyCollider{broken}, InputError);
}

// An open sheet facing +y: the square |x|, |z| ≤ 0.5 at y = 0, of 3×3
// quads, so it has inner edges and vertices as well as a boundary.
TriangleMesh open_sheet() {
  TriangleMesh sheet;
  for (int j = 0; j <= 3; ++j) {
    for (int i = 0; i <= 3; ++i) sheet.positions.emplace_back(-0.5 + i / 3.0, 0.0, -0.5 + j / 3.0);
  }
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      const int a = 4 * j + i, b = a + 1, c = a + 4, d = a + 5;
      sheet.triangles.push_back({a, c, d});  // counter-clockwise seen from +y
      sheet.triangles.push_back({a, d, b});
    }
  }
  return sheet;
}

TEST(BodyCollider, OpenSheetIsInsideOnlyUnderItsFaces) {
  BodyColliderSettings deep = frictionless();
  deep.inside_search = 0.1;
  BodyCollider sheet(open_sheet(), deep);
  // Under the sheet, nearest an inner face, edge or vertex: inside.
  EXPECT_NEAR(sheet.signed_distance(V(0.1, -0.03, 0.05), 0.2), -0.03, 1e-12);
  EXPECT_NEAR(sheet.signed_distance(V(1.0 / 6.0, -0.02, 1.0 / 6.0), 0.2), -0.02, 1e-12);
  EXPECT_NEAR(sheet.signed_distance(V(0.0, 0.04, 0.0), 0.2), 0.04, 1e-12);
  // Past the edge, below it (a leg under a shirt's hem): outside, although
  // the edge's pseudonormal points away from it.
  EXPECT_NEAR(sheet.signed_distance(V(0.6, -0.05, 0.0), 0.2), std::hypot(0.1, 0.05), 1e-12);
  EXPECT_NEAR(sheet.signed_distance(V(0.5, -0.05, 0.0), 0.2), 0.05, 1e-12);
  EXPECT_NEAR(sheet.signed_distance(V(0.55, -0.05, 0.55), 0.2), std::sqrt(3 * 0.05 * 0.05), 1e-12);
  // A particle under the sheet goes out through its nearest face; one below
  // the boundary stays where it is.
  EXPECT_TRUE(resolve_one(sheet, V(0.1, -0.03, 0.05), V(0.1, -0.03, 0.05), {0.005, 0.0})
                  .isApprox(V(0.1, 0.005, 0.05), 1e-14));
  EXPECT_EQ(resolve_one(sheet, V(0.6, -0.05, 0.0), V(0.6, -0.05, 0.0), {0.005, 0.0}),
            V(0.6, -0.05, 0.0));
  // From above, through the sheet: stopped at the offset, as on a body.
  EXPECT_TRUE(resolve_one(sheet, V(0.2, 0.05, 0.2), V(0.2, -0.05, 0.2), {0.005, 0.0})
                  .isApprox(V(0.2, 0.005, 0.2), 1e-14));
  // Beside the boundary within the offset: pushed away from the edge, not
  // drawn round it to the top.
  const V beside = resolve_one(sheet, V(0.502, -0.001, 0.0), V(0.502, -0.001, 0.0), {0.005, 0.0});
  EXPECT_NEAR((beside - V(0.5, 0.0, 0.0)).norm(), 0.005, 1e-12);
  EXPECT_GT(beside.x(), 0.5);
  EXPECT_LT(beside.y(), 0.0);
}

// Analytic signed distance to the box [−0.5, 0.5]³.
double box_distance(const V& p) {
  const V q = p.cwiseAbs() - V::Constant(0.5);
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

TEST(BodyCollider, SignedDistanceMatchesTheBoxAndTheSphere) {
  BodyCollider box(unit_box());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  int inside = 0;
  for (int i = 0; i < 2000; ++i) {
    const V p(u(rng), u(rng), u(rng));
    const double expected = box_distance(p);
    if (std::abs(expected) >= 0.3) continue;
    inside += expected < 0.0;
    EXPECT_NEAR(box.signed_distance(p, 0.3), expected, 1e-12) << p.transpose();
  }
  EXPECT_GT(inside, 100);
  EXPECT_EQ(box.signed_distance(V(2, 0, 0), 0.3), 0.3);  // nothing within 0.3

  // Icosphere (level 4, r = 0.3): its vertices are on the sphere, so the
  // mesh lies between the sphere and the nearest of its face planes.
  const double r = 0.3;
  const TriangleMesh mesh = test::icosphere(4, r);
  BodyCollider sphere(mesh);
  double chord = 0.0;
  for (const auto& t : mesh.triangles) {
    const V& a = mesh.positions[static_cast<std::size_t>(t[0])];
    const V n = (mesh.positions[static_cast<std::size_t>(t[1])] - a)
                    .cross(mesh.positions[static_cast<std::size_t>(t[2])] - a)
                    .normalized();
    chord = std::max(chord, r - a.dot(n));
  }
  ASSERT_LT(chord, 0.002);
  for (int i = 0; i < 500; ++i) {
    const V p(u(rng), u(rng), u(rng));
    const double expected = p.norm() - r;
    if (std::abs(expected) >= 0.1) continue;
    const double got = sphere.signed_distance(p, 0.1);
    EXPECT_NEAR(got, expected, chord) << p.transpose();
    if (std::abs(expected) > chord) {
      EXPECT_EQ(got < 0.0, expected < 0.0);
    }
  }
}

// Particles in a shell around `mesh`'s surface, some starting inside,
// moving inward a few mm per call with some sideways jitter; the corrected
// positions feed the next call, as in the solver.
void expect_octree_equals_brute_force(const TriangleMesh& mesh, int particles, int calls,
                                      double min_tests_ratio, int min_depth) {
  BodyColliderSettings fast;
  BodyColliderSettings brute;
  brute.use_octree = false;
  BodyCollider octree(mesh, fast), reference(mesh, brute);
  EXPECT_GE(octree.octree().depth(), min_depth);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<V> normals = vertex_normals(mesh);
  std::vector<V> x, step;
  for (int i = 0; i < particles; ++i) {
    const auto& t = mesh.triangles[static_cast<std::size_t>(u(rng) * mesh.triangle_count()) %
                                   mesh.triangles.size()];
    double b1 = u(rng), b2 = u(rng);
    if (b1 + b2 > 1.0) b1 = 1.0 - b1, b2 = 1.0 - b2;
    const auto at = [&](const std::vector<V>& v, int k) {
      return v[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
    };
    const V point = (1 - b1 - b2) * at(mesh.positions, 0) + b1 * at(mesh.positions, 1) +
                    b2 * at(mesh.positions, 2);
    const V n =
        ((1 - b1 - b2) * at(normals, 0) + b1 * at(normals, 1) + b2 * at(normals, 2)).normalized();
    x.push_back(point + (0.035 * u(rng) - 0.005) * n);
    step.push_back(-0.004 * u(rng) * n + 0.002 * V(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
  }
  std::vector<double> w(x.size(), 1.0);
  w[0] = 0.0;
  std::vector<V> a = x, b = x;
  for (int call = 0; call < calls; ++call) {
    const std::vector<V> previous_a = a, previous_b = b;
    for (std::size_t i = 0; i < x.size(); ++i) a[i] += step[i], b[i] += step[i];
    octree.resolve(previous_a, a, w, {0.002, 0.4});
    reference.resolve(previous_b, b, w, {0.002, 0.4});
    ASSERT_EQ(a, b) << "call " << call;
  }
  const CollisionCounters fast_count = octree.counters(), brute_count = reference.counters();
  EXPECT_EQ(fast_count.contacts, brute_count.contacts);
  EXPECT_GT(fast_count.contacts, particles / 10);  // the test does collide
  EXPECT_EQ(fast_count.particle_queries, static_cast<std::int64_t>(particles - 1) * calls);
  EXPECT_GT(fast_count.cache_hits, 0);
  EXPECT_GE(static_cast<double>(brute_count.triangle_tests),
            min_tests_ratio * static_cast<double>(fast_count.triangle_tests))
      << "octree " << fast_count.triangle_tests << ", brute force " << brute_count.triangle_tests;
  // Nothing left inside (within the search distance); all but a few (in
  // creases narrower than two offsets: at most 1%, rounded up) at least the
  // offset away.
  int near = 0;
  for (std::size_t i = 1; i < a.size(); ++i) {
    const double distance = octree.signed_distance(a[i], 0.02);
    EXPECT_GT(distance, 0.0) << i;
    near += distance < 0.005 - 1e-9;
  }
  EXPECT_LE(near, (particles + 99) / 100);
}

TEST(BodyCollider, OctreeEqualsBruteForceOnASphere) {
  expect_octree_equals_brute_force(test::icosphere(4, 0.3), 400, 4, 10.0, 3);
}

TEST(BodyCollider, OctreeEqualsBruteForceOnTheRealBody) {
  const std::string path = std::string(TOILE_SHARED_DATA) + "/bodies/garmentcode_mean_female.obj";
  const std::optional<TriangleMesh> body = test::read_obj(path);
  if (!body) GTEST_SKIP() << path << " is absent";
  ASSERT_EQ(body->triangle_count(), 47500);
  expect_octree_equals_brute_force(*body, 64, 3, 20.0, 6);
}

}  // namespace
}  // namespace toile
