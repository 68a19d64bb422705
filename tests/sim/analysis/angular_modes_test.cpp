#include "sim/analysis/angular_modes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/random.h"

namespace rubble::sim {
namespace {

// A segregated pile: small grains (R = 0.5) in a core disk of radius 14, large grains (R = 1) in
// the ring 14 < r < 20, at angles drawn by `angle`.
template <class AngleFn>
void build(GrainModel& m, GrainState& s, AngleFn angle, Rng& rng) {
  auto put = [&](double r, double th) {
    s.x.push_back(r * std::cos(th));
    s.y.push_back(r * std::sin(th));
  };
  for (int i = 0; i < 800; ++i) {
    m.add(0.5, false, 1.0, 1.0);
    put(14.0 * std::sqrt(rng.uniform()), rng.uniform(0, 2 * std::numbers::pi));
  }
  for (int i = 0; i < 200; ++i) {
    m.add(1.0, true, 1.0, 1.0);
    put(std::sqrt(14.0 * 14.0 + rng.uniform() * (400.0 - 196.0)), angle(i));
  }
  const std::vector<double> x = s.x, y = s.y;
  s.resize(m.size());  // zero-fills every array
  s.x = x;
  s.y = y;
}

class Lobes : public ::testing::TestWithParam<int> {};

TEST_P(Lobes, KEqualLobesGiveDominantModeK) {
  const int k = GetParam();
  Rng rng(static_cast<std::uint64_t>(k));
  GrainModel m;
  GrainState s;
  // Large grains gathered in k clusters of angular half-width 0.25 rad, equally spaced.
  build(
      m, s, [&](int i) { return 2 * std::numbers::pi * (i % k) / k + rng.uniform(-0.25, 0.25); },
      rng);
  const AngularModes a = surfaceLargeGrainModes(m, s);
  EXPECT_EQ(a.dominant, k);
  EXPECT_EQ(a.lobes, k);
  EXPECT_GT(a.significance, 5.0);
  EXPECT_GT(a.shellGrains, 150u);
}

INSTANTIATE_TEST_SUITE_P(OneToSix, Lobes, ::testing::Values(1, 2, 3, 4, 5, 6));

TEST(Lobes, UniformRingHasNoLobes) {
  int falsePositives = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    GrainModel m;
    GrainState s;
    build(
        m, s, [&](int) { return rng.uniform(0, 2 * std::numbers::pi); }, rng);
    const AngularModes a = surfaceLargeGrainModes(m, s);
    falsePositives += a.lobes != 0;
    EXPECT_LT(a.amplitude[a.dominant], 5 * a.noise);
  }
  EXPECT_LE(falsePositives, 1);  // expected rate ~8e-4 per pile
}

TEST(Lobes, NoLargeGrainsNoModes) {
  GrainModel m;
  GrainState s;
  m.add(0.5, false, 1.0, 1.0);
  s.resize(1);
  s.x[0] = 3.0;
  const AngularModes a = surfaceLargeGrainModes(m, s);
  EXPECT_EQ(a.shellGrains, 0u);
  EXPECT_EQ(a.lobes, 0);
}

}  // namespace
}  // namespace rubble::sim
