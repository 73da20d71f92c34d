#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "toile/collide/self_collider.hpp"
#include "toile/error.hpp"

namespace toile {
namespace {

using V = Eigen::Vector3d;

// A held triangle in the plane z = 0 (particles 0–2, inverse mass 0) and a
// free particle 3 over its middle; each particle its own point.
struct OverATriangle {
  std::vector<V> previous{V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(0.25, 0.25, 0.002)};
  std::vector<double> w{0.0, 0.0, 0.0, 1.0};
  SelfCollider collider{{{0, 1, 2}}, {0, 1, 2, 3}, 0.001, 0.0};
};

TEST(SelfCollider, AParticleThatCrossesAFaceInOneSubstepComesBackToItsSide) {
  OverATriangle s;
  // From 2 mm above to 5 mm below within one substep: back to the
  // thickness, 1 mm, on the side it came from.
  std::vector<V> predicted = s.previous;
  predicted[3].z() = -0.005;
  s.collider.resolve(s.previous, predicted, s.w);
  EXPECT_NEAR(predicted[3].z(), 0.001, 1e-12);
  EXPECT_NEAR(predicted[3].x(), 0.25, 1e-12);                          // along the normal only
  for (int i = 0; i < 3; ++i) EXPECT_EQ(predicted[i], s.previous[i]);  // held
  // Coming from below, the same particle is kept below.
  OverATriangle below;
  below.previous[3].z() = -0.002;
  predicted = below.previous;
  predicted[3].z() = 0.0004;
  below.collider.resolve(below.previous, predicted, below.w);
  EXPECT_NEAR(predicted[3].z(), -0.001, 1e-12);
}

// Two layers: the triangle (particles 0-2) the inner one, facing out
// along +z, and particle 3 the outer one.
SelfCollisionLayers two_layers(signed char outward) {
  SelfCollisionLayers layers;
  layers.particle_layer = {0, 0, 0, 1};
  layers.outward = {outward};
  return layers;
}

TEST(SelfCollider, BetweenLayersTheOrderPrescribesTheSide) {
  // The outer particle starts 3 mm under the inner layer (they came through
  // each other): it is brought out, a quarter thickness per substep, and
  // then kept at the thickness on the outer side.
  OverATriangle s;
  s.collider.set_layers(two_layers(+1));
  std::vector<V> x = s.previous;
  x[3].z() = -0.003;
  double last = x[3].z();
  for (int substep = 0; substep < 20; ++substep) {
    const std::vector<V> start = x;
    s.collider.resolve(start, x, s.w);
    EXPECT_LE(x[3].z() - last, 0.25 * 0.001 + 1e-12);  // never more than a quarter thickness
    EXPECT_GE(x[3].z(), last - 1e-12);                 // never back in
    last = x[3].z();
  }
  EXPECT_NEAR(x[3].z(), 0.001, 1e-12);
  // The triangle wound the other way faces out along −z: out is below.
  OverATriangle turned;
  turned.collider.set_layers(two_layers(-1));
  x = turned.previous;
  x[3].z() = 0.0005;
  turned.collider.resolve(turned.previous, x, turned.w);
  EXPECT_NEAR(x[3].z(), 0.0005 - 0.00025, 1e-12);
  // Free particles (set_free) are still held between layers.
  OverATriangle held;
  held.collider.set_layers(two_layers(+1));
  held.collider.set_free({1, 1, 1, 1});
  x = held.previous;
  x[3].z() = 0.0002;
  held.collider.resolve(held.previous, x, held.w);
  EXPECT_NEAR(x[3].z(), 0.0002 + 0.00025, 1e-12);
}

TEST(SelfCollider, OnlyBetweenLayersSkipsContactsWithinOne) {
  OverATriangle s;
  SelfCollisionLayers one;
  one.particle_layer = {0, 0, 0, 0};
  one.outward = {1};
  one.within_layers = false;
  s.collider.set_layers(one);
  std::vector<V> x = s.previous;
  x[3].z() = 0.0002;
  s.collider.resolve(s.previous, x, s.w);
  EXPECT_EQ(x[3], V(0.25, 0.25, 0.0002));
  SelfCollisionLayers mismatched = two_layers(1);
  mismatched.outward.clear();
  EXPECT_THROW(s.collider.set_layers(mismatched), InputError);
}

TEST(SelfCollider, LeavesParticlesBeyondTheThicknessOrBesideTheFace) {
  OverATriangle s;
  std::vector<V> predicted = s.previous;
  predicted[3].z() = 0.0015;  // nearer, still beyond 1 mm
  s.collider.resolve(s.previous, predicted, s.w);
  EXPECT_EQ(predicted[3], V(0.25, 0.25, 0.0015));
  // Beside the face, under its plane: it went round the edge, not through.
  OverATriangle beside;
  beside.previous[3] = V(1.0, 1.0, 0.002);
  predicted = beside.previous;
  predicted[3].z() = -0.0005;
  beside.collider.resolve(beside.previous, predicted, beside.w);
  EXPECT_EQ(predicted[3], V(1.0, 1.0, -0.0005));
}

TEST(SelfCollider, SharesThePushByInverseMassAndBarycentricWeight) {
  // Triangle and particle equally free: the particle is pushed out
  // w_p / (w_p + Σ bᵢ² wᵢ) of the depth, the triangle's corners back bᵢ
  // times the rest; the gap reaches the thickness.
  std::vector<V> previous{V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(0.25, 0.25, 0.002)};
  const std::vector<double> w{1.0, 1.0, 1.0, 1.0};
  SelfCollider collider({{0, 1, 2}}, {0, 1, 2, 3}, 0.001, 0.0);
  std::vector<V> predicted = previous;
  predicted[3].z() = 0.0;
  collider.resolve(previous, predicted, w);
  const double b0 = 0.5, b1 = 0.25, b2 = 0.25;
  const double weight = 1.0 + b0 * b0 + b1 * b1 + b2 * b2;
  EXPECT_NEAR(predicted[3].z(), 0.001 / weight, 1e-12);
  EXPECT_NEAR(predicted[0].z(), -b0 * 0.001 / weight, 1e-12);
  EXPECT_NEAR(predicted[1].z(), -b1 * 0.001 / weight, 1e-12);
  const double surface = b0 * predicted[0].z() + b1 * predicted[1].z() + b2 * predicted[2].z();
  EXPECT_NEAR(predicted[3].z() - surface, 0.001, 1e-12);
}

TEST(SelfCollider, NeverTestsAParticleAgainstItsOwnTrianglesOrThoseOfItsSewnPoint) {
  // Particle 3 is sewn to corner 0 (one label): never pushed by the
  // triangle, however close; a free particle is not pushed either.
  std::vector<V> previous{V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(0.25, 0.25, 0.002)};
  const std::vector<double> w{0.0, 0.0, 0.0, 1.0};
  SelfCollider sewn({{0, 1, 2}}, {0, 1, 2, 0}, 0.001, 0.0);
  std::vector<V> predicted = previous;
  predicted[3].z() = -0.001;
  sewn.resolve(previous, predicted, w);
  EXPECT_EQ(predicted[3].z(), -0.001);
  SelfCollider freed({{0, 1, 2}}, {0, 1, 2, 3}, 0.001, 0.0);
  freed.set_free({0, 0, 0, 1});
  predicted = previous;
  predicted[3].z() = -0.001;
  freed.resolve(previous, predicted, w);
  EXPECT_EQ(predicted[3].z(), -0.001);
}

TEST(SelfCollider, FrictionHoldsAShortSlideBetweenLayers) {
  // Pushed 1.5 mm with friction 1: a slide of 1 mm across the face is held.
  OverATriangle s;
  SelfCollider collider({{0, 1, 2}}, {0, 1, 2, 3}, 0.001, 1.0);
  std::vector<V> predicted = s.previous;
  predicted[3] = V(0.251, 0.25, -0.0005);
  collider.resolve(s.previous, predicted, s.w);
  EXPECT_NEAR(predicted[3].x(), 0.25, 1e-12);
  EXPECT_NEAR(predicted[3].z(), 0.001, 1e-12);
}

TEST(SelfCollider, RefusesBadInput) {
  EXPECT_THROW(SelfCollider({{0, 1, 5}}, {0, 1, 2}, 0.001, 0.0), InputError);
  EXPECT_THROW(SelfCollider({{0, 1, 2}}, {0, 1, 7}, 0.001, 0.0), InputError);
  EXPECT_THROW(SelfCollider({{0, 1, 2}}, {0, 1, 2}, 0.0, 0.0), InputError);
  EXPECT_THROW(SelfCollider({{0, 1, 2}}, {0, 1, 2}, 0.001, -1.0), InputError);
  SelfCollider ok({{0, 1, 2}}, {0, 1, 2}, 0.001, 0.0);
  EXPECT_THROW(ok.set_free({0, 1}), InputError);
}

TEST(TriangleHash, FindsEveryTriangleWhoseGrownBoxHoldsThePoint) {
  // Against a brute-force scan of random triangles and points.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> at(-0.3, 0.3), step(-0.03, 0.03);
  std::vector<V> x;
  std::vector<std::array<int, 3>> triangles;
  for (int t = 0; t < 400; ++t) {
    const V a(at(rng), at(rng), at(rng));
    const int first = static_cast<int>(x.size());
    x.push_back(a);
    x.push_back(a + V(step(rng), step(rng), step(rng)));
    x.push_back(a + V(step(rng), step(rng), step(rng)));
    triangles.push_back({first, first + 1, first + 2});
  }
  const double grow = 0.01;
  TriangleHash hash;
  hash.build(x, triangles, grow);
  int found = 0;
  for (int i = 0; i < 2000; ++i) {
    const V p(at(rng), at(rng), at(rng));
    const std::span<const int> near = hash.near(p);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      V lo = x[triangles[t][0]], hi = lo;
      for (const int v : triangles[t]) lo = lo.cwiseMin(x[v]), hi = hi.cwiseMax(x[v]);
      const bool holds =
          ((p.array() >= lo.array() - grow) && (p.array() <= hi.array() + grow)).all();
      if (!holds) continue;
      ++found;
      EXPECT_NE(std::find(near.begin(), near.end(), static_cast<int>(t)), near.end());
    }
  }
  EXPECT_GT(found, 20);  // the check saw real candidates
}

}  // namespace
}  // namespace toile
