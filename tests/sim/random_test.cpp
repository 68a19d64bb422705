#include "sim/random.h"

#include <gtest/gtest.h>

#include <random>

namespace rubble::sim {
namespace {

// C++ [rand.predef]: the 10000th output of a default-constructed mt19937_64 is
// 9981545732273789042. Our Rng must draw those same bits (identical grains on every machine).
TEST(Rng, UsesStandardMt19937_64Bits) {
  std::mt19937_64 reference;  // default seed 5489
  for (int i = 1; i < 10000; ++i) reference();
  EXPECT_EQ(reference(), 9981545732273789042ULL);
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
