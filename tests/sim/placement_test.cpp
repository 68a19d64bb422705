#include "sim/placement.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/observables.h"

namespace rubble::sim {
namespace {

TEST(Placement, DrawsTheScenePopulations) {
  SceneDef scene;
  const GrainModel m = drawGrains(scene);
  ASSERT_EQ(m.size(), 1000u);
  int large = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m.large[i]) {
      ++large;
      EXPECT_GE(m.radius[i], 0.8);
      EXPECT_LT(m.radius[i], 1.2);
    } else {
      EXPECT_GE(m.radius[i], 0.4);
      EXPECT_LT(m.radius[i], 0.6);
    }
    EXPECT_DOUBLE_EQ(m.mass[i], m.radius[i] * m.radius[i]);                       // m* = 1
    EXPECT_DOUBLE_EQ(m.inertia[i], m.mass[i] * m.radius[i] * m.radius[i] / 2.0);  // J* = 1
  }
  EXPECT_EQ(large, 200);
  // Both populations cover about the same area (paper §II): α_A ≈ 1/2.
  EXPECT_NEAR(largeAreaFraction(m), 0.5, 0.03);
}

TEST(Placement, SizesAreShuffled) {
  const GrainModel m = drawGrains(SceneDef{});
  int largeInFirstHalf = 0;
  for (std::size_t i = 0; i < 500; ++i) largeInFirstHalf += m.large[i];
  EXPECT_NEAR(largeInFirstHalf, 100, 35);  // not all large first
}

TEST(Placement, SameSeedSameGrainsOtherSeedOthers) {
  SceneDef a, b;
  b.init.seed = 2;
  EXPECT_EQ(drawGrains(a).radius, drawGrains(a).radius);
  EXPECT_NE(drawGrains(a).radius, drawGrains(b).radius);
}

TEST(Placement, FrozenRotationHasZeroInverseInertia) {
  SceneDef s;
  s.grains.inertiaScale = INFINITY;
  const GrainModel m = drawGrains(s);
  for (double v : m.invInertia) EXPECT_EQ(v, 0.0);
}

TEST(Placement, RingsWithoutOverlapCentredAtRest) {
  SceneDef scene;
  const GrainModel m = drawGrains(scene);
  const GrainState s = placeOnRings(scene, m);
  double minGap = 1e9;
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = i + 1; j < m.size(); ++j) {
      const double d = std::hypot(s.x[j] - s.x[i], s.y[j] - s.y[i]);
      minGap = std::min(minGap, d - m.radius[i] - m.radius[j]);
    }
  EXPECT_GE(minGap, scene.init.gap * 0.999);
  const CentreOfMass c = centreOfMass(m, s);
  EXPECT_LT(c.offset(), 1e-12);
  EXPECT_EQ(kineticEnergy(m, s), 0.0);
}

TEST(Placement, InitialStateIsMixed) {
  // Ψ of one random mixture of 200 large grains scatters by ~0.08 (σ of the area-weighted mean
  // radius over √200 grains, divided by ψ_max - 1); over 16 seeds the mean is within ~0.02.
  double sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    SceneDef scene;
    scene.init.seed = seed;
    const GrainModel m = drawGrains(scene);
    const double psi = normalizedPsi(m, placeOnRings(scene, m));
    EXPECT_LT(std::abs(psi), 0.35) << seed;
    sum += psi;
  }
  EXPECT_LT(std::abs(sum / 16), 0.07);
}

}  // namespace
}  // namespace rubble::sim
