// A fixed scene and seed give bit-identical states: twice in one process, and equal to a pinned
// hash. The pinned value is a regression guard, not a physics check: any intended change to the
// integrator, the contact law, the placement or the neighbour search changes it, and the commit
// that changes it must say why. (Bits are reproducible across x86-64 machines with the same
// libm: -ffp-contract=off, no -ffast-math, placement drawn from explicit mt19937_64 bits.)

#include <gtest/gtest.h>

#include "sim/io/checkpoint.h"
#include "test_worlds.h"

namespace rubble::sim {
namespace {

std::uint64_t runAndHash() {
  auto w = testing::makeWorld(testing::smallPileScene(200));
  for (int k = 0; k < 6000; ++k) w->step();  // collapse, quake 1 at t = 2 s, resettling
  return stateHash(w->state());
}

TEST(Determinism, SameSceneSameBits) { EXPECT_EQ(runAndHash(), runAndHash()); }

TEST(Determinism, MatchesPinnedHash) {
  EXPECT_EQ(runAndHash(), 0xe0fce5025d9696d8ULL) << std::hex << "got 0x" << runAndHash();
}

TEST(Determinism, SeedChangesTheOutcome) {
  SceneDef other = testing::smallPileScene(200);
  other.init.seed = 2;
  auto w = testing::makeWorld(other);
  for (int k = 0; k < 6000; ++k) w->step();
  EXPECT_NE(stateHash(w->state()), runAndHash());
}

}  // namespace
}  // namespace rubble::sim
