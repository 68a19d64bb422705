// Restart equality: a world checkpointed at a period end (or mid-period) and decoded continues
// bit-identically to the uninterrupted one. Damaged checkpoints are refused with a message.

#include "sim/io/checkpoint.h"
#include "sim/state_hash.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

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

// Checkpoints that pass the checksum but declare absurd sizes (a crafted or garbled file that
// was checksummed again): every size is checked against the bytes left before it is used, so
// these are errors, not bad_alloc or length_error aborts.
class CraftedCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    world = testing::made(scenes::smallPile(30));
    for (int k = 0; k < 4100; ++k) world->step();  // past the collapse: contacts in the history
    bytes = encodeCheckpoint(*world, 0);
    std::uint64_t sceneBytes = 0;
    std::memcpy(&sceneBytes, bytes.data() + 12, 8);  // magic, version, then the scene blob
    grainCountAt = 20 + sceneBytes + 8 + 4 * 8 + 1;  // the scene, rows, the clock
    // The backend blob ("soft", a u64 length first) comes just before the contact count.
    const std::string soft("\x04\0\0\0\0\0\0\0soft", 12);
    contactCountAt = bytes.rfind(soft) + soft.size();
  }
  // `bytes` with a u64 written at `at`, checksummed again as a writer would.
  std::string with(std::size_t at, std::uint64_t v) const {
    std::string b = bytes;
    std::memcpy(b.data() + at, &v, 8);
    const std::uint64_t sum = fnv1a(b.data(), b.size() - 8);
    std::memcpy(b.data() + b.size() - 8, &sum, 8);
    return b;
  }
  std::unique_ptr<World> world;
  std::string bytes;
  std::size_t grainCountAt = 0, contactCountAt = 0;
};

TEST_F(CraftedCheckpoint, TheOffsetsAreTheFormats) {
  std::uint64_t n = 0, contacts = 0;
  std::memcpy(&n, bytes.data() + grainCountAt, 8);
  std::memcpy(&contacts, bytes.data() + contactCountAt, 8);
  EXPECT_EQ(n, 30u);
  EXPECT_EQ(contacts, world->save().contacts.size());
  EXPECT_GT(contacts, 0u);
  EXPECT_TRUE(decodeCheckpoint(with(grainCountAt, 30), "cp.bin"));  // rewritten as it was
}

TEST_F(CraftedCheckpoint, AnAbsurdContactCountIsAnError) {
  for (std::uint64_t count : {std::uint64_t{1} << 36, std::uint64_t{1} << 60, ~std::uint64_t{0}}) {
    auto cp = decodeCheckpoint(with(contactCountAt, count), "cp.bin");
    ASSERT_FALSE(cp) << count;
    EXPECT_NE(cp.error().message.find("cp.bin"), std::string::npos) << cp.error().message;
  }
}

TEST_F(CraftedCheckpoint, AGrainCountWhoseByteCountWrapsIsAnError) {
  // 2^61 doubles are 2^64 bytes: 0 after wrapping, as long as the (empty) blob it points at.
  for (std::uint64_t n : {std::uint64_t{1} << 61, std::uint64_t{1} << 40, std::uint64_t{31}}) {
    auto cp = decodeCheckpoint(with(grainCountAt, n), "cp.bin");
    ASSERT_FALSE(cp) << n;
    EXPECT_NE(cp.error().message.find("truncated"), std::string::npos) << cp.error().message;
  }
}

TEST(Checkpoint, AModelThatIsNotItsScenesIsRefused) {
  // A world of 3 grains under the 100-grain scene: its checkpoint decodes into an error.
  SceneDef scene = scenes::smallPileScene(100);
  GrainModel model;
  for (double r : {0.9, 0.5, 0.45}) model.add(r, r > 0.7, 1.0, 1.0);
  GrainState state;
  state.resize(3);
  state.x = {-3.0, 0.0, 3.0};
  auto three = testing::made(World::create(scene, model, state));
  auto cp = decodeCheckpoint(encodeCheckpoint(*three, 0), "cp.bin");
  ASSERT_FALSE(cp);
  EXPECT_NE(cp.error().message.find("holds 3 grains (1 large), its scene 100"), std::string::npos)
      << cp.error().message;
}

TEST(Checkpoint, ANonFiniteStateIsRefused) {
  auto w = testing::made(scenes::smallPile(20));
  WorldState state = w->save();
  state.grains.vx[7] = std::nan("");
  auto again = World::fromState(w->scene(), w->model(), state);
  ASSERT_FALSE(again);
  EXPECT_NE(again.error().message.find("grain 7 is not finite"), std::string::npos)
      << again.error().message;
  state = w->save();
  state.counters.worstI = 20;  // the health check would index the grains with it
  EXPECT_FALSE(World::fromState(w->scene(), w->model(), state));
}

}  // namespace
}  // namespace rubble::sim
