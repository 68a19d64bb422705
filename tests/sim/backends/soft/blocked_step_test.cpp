// The blocked step (SoftBackend::blockedStep) changes no bit: stepping chunk by chunk gives the
// state, the pair history and the counters of the four stages one after the other, for any chunk
// size and any number of parts and threads, on the determinism scene (the pinned hash) and
// through a quake that flings grains out (many rebuilds: the look-ahead must send every step
// that rebuilds to the four stages; pairs that change parts). The scenes have 200 grains, so the
// tests lower the size from which steps run blocked to 0.

#include <gtest/gtest.h>

#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>

#include "scenes/piles.h"
#include "sim/backends/soft/soft_backend.h"
#include "sim/state_hash.h"
#include "../../test_worlds.h"

namespace rubble::sim {
namespace {

constexpr std::uint64_t kPinned = 0xe0fce5025d9696d8ULL;  // determinism_test.cpp's pinned hash

struct Outcome {
  std::uint64_t hash = 0;
  std::int64_t blocked = 0, builds = 0;
  ContactTotals totals;
  std::vector<ContactHistoryEntry> history;
};

// `steps` steps of `scene` with blocked steps from 0 grains in chunks of `chunk` (0: never
// blocked), on `isa`, in `parts` parts on `threads` threads.
Outcome run(const SceneDef& scene, int steps, std::size_t chunk,
            soft::Isa isa = soft::bestIsa(), int parts = 1, int threads = 1) {
  auto w = testing::makeWorld(scene);
  Outcome o;
  if (!w) return o;
  auto& soft = dynamic_cast<soft::SoftBackend&>(w->backend());
  soft.useIsa(isa);
  soft.useParts(parts, threads);
  soft.useBlockedStep(chunk > 0 ? 0 : SIZE_MAX, chunk > 0 ? chunk : 1);
  for (int k = 0; k < steps; ++k) EXPECT_NE(w->step(), StepOutcome::Failed) << w->failure();
  o.hash = stateHash(w->state());
  o.blocked = soft.blockedSteps();
  o.builds = soft.listBuilds();
  o.totals = soft.totals();
  soft.saveContacts(o.history);
  return o;
}

void expectSame(const Outcome& a, const Outcome& b, const char* what) {
  EXPECT_EQ(a.hash, b.hash) << what;
  EXPECT_EQ(a.totals.contacts, b.totals.contacts) << what;
  EXPECT_EQ(a.totals.contactSteps, b.totals.contactSteps) << what;
  EXPECT_EQ(a.totals.sliding, b.totals.sliding) << what;
  EXPECT_EQ(a.totals.slidingSteps, b.totals.slidingSteps) << what;
  EXPECT_EQ(a.totals.maxOverlapRatio, b.totals.maxOverlapRatio) << what;
  EXPECT_EQ(a.totals.worstI, b.totals.worstI) << what;
  EXPECT_EQ(a.totals.worstJ, b.totals.worstJ) << what;
  ASSERT_EQ(a.history.size(), b.history.size()) << what;
  for (std::size_t k = 0; k < a.history.size(); ++k) {
    EXPECT_EQ(a.history[k].i, b.history[k].i) << what;
    EXPECT_EQ(a.history[k].j, b.history[k].j) << what;
    EXPECT_EQ(a.history[k].xi, b.history[k].xi) << what;
  }
}

TEST(BlockedStep, GivesThePinnedBitsForAnyChunkSize) {
  const SceneDef pile = scenes::smallPileScene(200);
  const Outcome stages = run(pile, 6000, 0);
  EXPECT_EQ(stages.hash, kPinned);
  EXPECT_EQ(stages.blocked, 0);
  for (std::size_t chunk : {1u, 7u, 64u, 1000u}) {
    const Outcome blocked = run(pile, 6000, chunk);
    // Most steps ran blocked; the ones that rebuilt (or may have) did not.
    EXPECT_GT(blocked.blocked, 3000) << "chunk " << chunk;
    EXPECT_LE(blocked.blocked + blocked.builds, 6000) << "chunk " << chunk;
    expectSame(blocked, stages, "pinned scene");
  }
}

TEST(BlockedStep, GivesTheBitsOfTheFourStagesWhenAQuakeFlingsGrainsOut) {
  const SceneDef quake = scenes::quakePileScene(200);
  for (soft::Isa isa : {soft::Isa::kSse2, soft::Isa::kAvx2, soft::Isa::kAvx512}) {
    if (!soft::isaSupported(isa)) continue;
    const Outcome stages = run(quake, 10400, 0, isa);  // to t = 5.2 s: quake 1
    const Outcome blocked = run(quake, 10400, 16, isa);
    EXPECT_GT(blocked.blocked, 0) << soft::isaName(isa);
    EXPECT_GT(blocked.builds, 50) << soft::isaName(isa);  // the quake's ejecta rebuild often
    expectSame(blocked, stages, soft::isaName(isa));
  }
}

// Several parts: each opens its borders before any starts its chunks, its incoming pairs go with
// its first chunk; 2 and 3 parts on as many threads, and 3 parts on 1 and on 2 threads.
TEST(BlockedStep, PartsGiveTheBitsOfOnePartUnblocked) {
  const SceneDef pile = scenes::smallPileScene(200);
  const SceneDef quake = scenes::quakePileScene(200);
  const Outcome pinned = run(pile, 6000, 0);
  const Outcome flung = run(quake, 10400, 0);
  for (auto [parts, threads] : {std::pair{2, 2}, {3, 3}, {3, 1}, {3, 2}}) {
    for (std::size_t chunk : {5u, 64u}) {
      const Outcome a = run(pile, 6000, chunk, soft::bestIsa(), parts, threads);
      EXPECT_GT(a.blocked, 3000) << parts << " parts, chunk " << chunk;
      expectSame(a, pinned, "pinned scene, parts");
      const Outcome b = run(quake, 10400, chunk, soft::bestIsa(), parts, threads);
      EXPECT_GT(b.blocked, 0) << parts << " parts, chunk " << chunk;
      expectSame(b, flung, "quake, parts");
    }
  }
}

// Parts and threads changed between steps (re-partition mid-run: new cuts, incoming pairs, the
// half-step arrays of several parts made or dropped, the look-ahead of the last step kept) give
// the bits of one part throughout, blocked or not, through the quake that flings grains out.
TEST(BlockedStep, ChangingPartsMidRunKeepsTheBits) {
  const SceneDef quake = scenes::quakePileScene(200);
  const Outcome one = run(quake, 10400, 0);
  const std::pair<int, int> layouts[] = {{2, 2}, {1, 1}, {3, 1}, {3, 3}, {2, 1}, {1, 1}, {3, 2}};
  for (std::size_t chunk : {0u, 16u}) {
    auto w = testing::makeWorld(quake);
    ASSERT_TRUE(w);
    auto& soft = dynamic_cast<soft::SoftBackend&>(w->backend());
    soft.useBlockedStep(chunk > 0 ? 0 : SIZE_MAX, chunk > 0 ? chunk : 1);
    std::size_t next = 0;
    for (int k = 0; k < 10400; ++k) {
      // Every 743 steps (prime: the changes fall on steps with and without a rebuild).
      if (k % 743 == 371) {
        const auto [parts, threads] = layouts[next++ % std::size(layouts)];
        soft.useParts(parts, threads);
      }
      ASSERT_NE(w->step(), StepOutcome::Failed) << w->failure();
    }
    EXPECT_GE(next, std::size(layouts)) << "every layout was used";
    if (chunk > 0) {
      EXPECT_GT(soft.blockedSteps(), 0);
    }
    Outcome o;
    o.hash = stateHash(w->state());
    o.totals = soft.totals();
    soft.saveContacts(o.history);
    expectSame(o, one, chunk > 0 ? "parts changed, blocked" : "parts changed, four stages");
  }
}

// The default rule: a pile of kBlockFrom grains on one part, and of twice that on two, steps
// blocked once its list settles (squeezed rings at rest), with the bits of the four stages.
TEST(BlockedStep, LargePilesRunBlockedByDefault) {
  const int n = static_cast<int>(2 * soft::SoftBackend::kBlockFrom);
  auto hashAfter = [&](int threads, bool blocked, std::int64_t* steps) -> std::uint64_t {
    auto w = scenes::squeezedRings(n);
    if (!w) return 0;
    auto& soft = dynamic_cast<soft::SoftBackend&>((*w)->backend());
    soft.useThreads(threads);
    if (!blocked) soft.useBlockedStep(SIZE_MAX);
    for (int k = 0; k < 30; ++k) EXPECT_NE((*w)->step(), StepOutcome::Failed);
    *steps = soft.blockedSteps();
    return stateHash((*w)->state());
  };
  std::int64_t none = 0, one = 0, two = 0;
  const std::uint64_t stages = hashAfter(1, false, &none);
  EXPECT_EQ(none, 0);
  EXPECT_EQ(hashAfter(1, true, &one), stages);
  EXPECT_GT(one, 20);
  EXPECT_EQ(hashAfter(2, true, &two), stages);
  EXPECT_GT(two, 20);
}

}  // namespace
}  // namespace rubble::sim
