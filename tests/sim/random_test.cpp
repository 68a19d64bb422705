#include "sim/random.h"

#include <gtest/gtest.h>

#include <random>

namespace rubble::sim {
namespace {

// C++ [rand.predef]: the 10000th output of mt19937_64 from its default seed 5489 is
// 9981545732273789042. Rng must draw those same bits (identical grains on every machine): its
// 10000th uniform() is their top 53 bits scaled by 2^-53.
TEST(Rng, DrawsTheStandardMt19937_64Bits) {
  Rng rng(5489);
  for (int i = 1; i < 10000; ++i) rng.uniform();
  EXPECT_EQ(rng.uniform(), static_cast<double>(9981545732273789042ULL >> 11) * 0x1.0p-53);
}

TEST(Rng, UniformIsTop53BitsScaled) {
  Rng rng(42);
  std::mt19937_64 gen(42);
  for (int i = 0; i < 100; ++i) {
    const double expected = static_cast<double>(gen() >> 11) / 9007199254740992.0;  // 2^53
    EXPECT_EQ(rng.uniform(), expected);
  }
}

TEST(Rng, UniformStaysInHalfOpenRange) {
  Rng rng(3);
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform(0.4, 0.6);
    ASSERT_GE(u, 0.4);
    ASSERT_LT(u, 0.6);
  }
}

TEST(Rng, BelowIsUnbiasedEnough) {
  Rng rng(9);
  int counts[5] = {};
  for (int i = 0; i < 50000; ++i) ++counts[rng.below(5)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);  // ~4 sigma of a binomial(50000, 0.2)
}

}  // namespace
}  // namespace rubble::sim
