#include <gtest/gtest.h>

#include <vector>

#include "toile/collide/collider.hpp"

namespace toile {
namespace {

using V = Eigen::Vector3d;

TEST(PlaneCollider, LiftsParticlesOntoTheOffsetSurface) {
  PlaneCollider floor(0.5);
  const std::vector<V> previous = {V(0, 0.6, 0), V(1, 0.6, 0), V(2, 0.6, 0)};
  std::vector<V> predicted = {V(0, 0.45, 0), V(1, 0.55, 0), V(2, 0.3, 0)};
  const std::vector<double> w = {1.0, 1.0, 0.0};
  floor.resolve(previous, predicted, w, {0.01, 0.0});
  EXPECT_EQ(predicted[0], V(0, 0.51, 0));  // below: onto 0.5 + offset
  EXPECT_EQ(predicted[1], V(1, 0.55, 0));  // above: untouched
  EXPECT_EQ(predicted[2], V(2, 0.3, 0));   // inverse mass 0: not moved
}

TEST(PlaneCollider, StaticFrictionHoldsShortSlides) {
  PlaneCollider floor(0.0);
  const std::vector<V> previous = {V(0, 0.0, 0)};
  // Penetration 0.1, friction 0.5: slides shorter than 0.05 are cancelled.
  std::vector<V> predicted = {V(0.03, -0.1, 0.02)};
  floor.resolve(previous, predicted, std::vector<double>{1.0}, {0.0, 0.5});
  EXPECT_LT(predicted[0].norm(), 1e-15);
}

TEST(PlaneCollider, KineticFrictionShortensLongSlides) {
  PlaneCollider floor(0.0);
  const std::vector<V> previous = {V(0, 0.0, 0)};
  // Slide (0.3, 0.4): length 0.5; friction · depth = 0.5 · 0.1 = 0.05 off it.
  std::vector<V> predicted = {V(0.3, -0.1, 0.4)};
  floor.resolve(previous, predicted, std::vector<double>{1.0}, {0.0, 0.5});
  EXPECT_TRUE(predicted[0].isApprox(V(0.3 * 0.9, 0.0, 0.4 * 0.9)));
}

}  // namespace
}  // namespace toile
