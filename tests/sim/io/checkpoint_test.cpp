// Restart equality: a world checkpointed at a period end (or mid-period) and decoded continues
// bit-identically to the uninterrupted one. Damaged checkpoints are refused with a message.

#include "sim/io/checkpoint.h"
#include "sim/state_hash.h"

#include <gtest/gtest.h>

#include "../test_worlds.h"
#include "scenes/piles.h"

namespace rubble::sim {
namespace {

void runPeriods(World& w, int periods) {
  for (int p = 0; p < periods;)
    if (w.step() == StepOutcome::PeriodEnd) ++p;
}

TEST(Checkpoint, RestartIsBitIdentical) {
  const SceneDef scene = scenes::smallPileScene(200);
  auto straight = testing::makeWorld(scene);
  runPeriods(*straight, 4);

  auto first = testing::makeWorld(scene);
  runPeriods(*first, 2);
  const std::string bytes = encodeCheckpoint(*first, 2);
  first.reset();
  auto cp = decodeCheckpoint(bytes, "<memory>");
  ASSERT_TRUE(cp) << cp.error().message;
  EXPECT_EQ(cp->seriesRows, 2);
  runPeriods(*cp->world, 2);
  EXPECT_EQ(cp->world->time(), straight->time());
  EXPECT_EQ(stateHash(cp->world->state()), stateHash(straight->state()));
}

TEST(Checkpoint, MidPeriodRestartIsBitIdentical) {
  const SceneDef scene = scenes::smallPileScene(100);
  auto straight = testing::makeWorld(scene);
  for (int k = 0; k < 7000; ++k) straight->step();
  auto first = testing::makeWorld(scene);
  for (int k = 0; k < 4321; ++k) first->step();  // inside quake 1 (t = 2.16 s)
  auto cp = decodeCheckpoint(encodeCheckpoint(*first, 0), "<memory>");
  ASSERT_TRUE(cp) << cp.error().message;
  for (int k = 4321; k < 7000; ++k) cp->world->step();
  EXPECT_EQ(stateHash(cp->world->state()), stateHash(straight->state()));
}

TEST(Checkpoint, DamageIsDetected) {
  auto w = testing::made(scenes::smallPile(50));
  std::string bytes = encodeCheckpoint(*w, 0);
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  auto bad = decodeCheckpoint(flipped, "cp.bin");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("checksum"), std::string::npos) << bad.error().message;
  auto truncated = decodeCheckpoint(bytes.substr(0, bytes.size() / 3), "cp.bin");
  EXPECT_FALSE(truncated);
  auto foreign = decodeCheckpoint("not a checkpoint at all", "cp.bin");
  ASSERT_FALSE(foreign);
  EXPECT_NE(foreign.error().message.find("not a rubble checkpoint"), std::string::npos);
}

}  // namespace
}  // namespace rubble::sim
