// A fixed scene and seed give bit-identical states: twice in one process, and equal to a pinned
// hash. The pinned value is a regression guard, not a physics check: any intended change to the
// integrator, the contact law, the placement or the neighbour search changes it, and the commit
// that changes it must say why. (Bits are reproducible across x86-64 machines with the same
// libm: -ffp-contract=off, no -ffast-math, placement drawn from explicit mt19937_64 bits.)

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "scenes/piles.h"
#include "scenes/two_grains.h"
#include "sim/backends/soft/soft_backend.h"
#include "sim/state_hash.h"
#include "test_worlds.h"

namespace rubble::sim {
namespace {

std::uint64_t runAndHash() {
  auto w = testing::made(scenes::smallPile(200));
  for (int k = 0; k < 6000; ++k) w->step();  // collapse, quake 1 at t = 2 s, resettling
  return stateHash(w->state());
}

TEST(Determinism, SameSceneSameBits) { EXPECT_EQ(runAndHash(), runAndHash()); }

TEST(Determinism, MatchesPinnedHash) {
  EXPECT_EQ(runAndHash(), 0xe0fce5025d9696d8ULL) << std::hex << "got 0x" << runAndHash();
}

TEST(Determinism, SeedChangesTheOutcome) {
  SceneDef other = scenes::smallPileScene(200);
  other.init.seed = 2;
  auto w = testing::makeWorld(other);
  for (int k = 0; k < 6000; ++k) w->step();
  EXPECT_NE(stateHash(w->state()), runAndHash());
}

// The soft backend's threads (soft.threads, parts of the grains: contact_forces.h) change no bit:
// on the determinism scene, and on a pile whose quake flings grains far out of it (many list
// rebuilds, pairs that change parts).
std::uint64_t hashWithThreads(SceneDef scene, int threads, int steps, double* reach = nullptr) {
  scene.soft.threads = threads;
  auto w = testing::makeWorld(scene);
  if (!w) return 0;
  double farthest = 0.0;
  for (int k = 0; k < steps; ++k) {
    EXPECT_NE(w->step(), StepOutcome::Failed) << w->failure();
    if (reach && k % 100 == 0)
      for (std::size_t i = 0; i < w->state().size(); ++i)
        farthest = std::max(farthest, std::hypot(w->state().x[i], w->state().y[i]) / w->rAst());
  }
  if (reach) *reach = farthest;
  return stateHash(w->state());
}

TEST(Determinism, ThreadsGiveTheBitsOfOneThread) {
  const SceneDef pile = scenes::smallPileScene(200);
  EXPECT_EQ(hashWithThreads(pile, 2, 6000), 0xe0fce5025d9696d8ULL);  // the pinned hash above
}

TEST(Determinism, ThreadsGiveTheBitsOfOneThreadWhenAQuakeFlingsGrainsOut) {
  const SceneDef quake = scenes::quakePileScene(200);
  double reach = 0.0;
  const std::uint64_t one = hashWithThreads(quake, 1, 10400, &reach);  // to t = 5.2 s: quake 1
  EXPECT_GT(reach, 2.0);  // grains did fly out to beyond twice R_ast
  EXPECT_EQ(hashWithThreads(quake, 2, 10400), one);
  EXPECT_EQ(hashWithThreads(quake, 3, 10400), one);
}

// Parts without threads (SoftBackend::useParts, the benchmarks' measure of what parting costs):
// 3 parts on 1 thread and on 2 give the bits of one part, through the quake that flings grains.
TEST(Determinism, PartsOnFewerThreadsGiveTheBitsOfOnePart) {
  const SceneDef quake = scenes::quakePileScene(200);
  const std::uint64_t one = hashWithThreads(quake, 1, 10400);
  for (int threads : {1, 2}) {
    auto w = testing::makeWorld(quake);
    ASSERT_TRUE(w);
    auto& soft = dynamic_cast<soft::SoftBackend&>(w->backend());
    soft.useParts(3, threads);
    EXPECT_EQ(soft.threads(), threads);
    for (int k = 0; k < 10400; ++k) ASSERT_NE(w->step(), StepOutcome::Failed) << w->failure();
    EXPECT_EQ(stateHash(w->state()), one) << "3 parts on " << threads << " thread(s)";
  }
}

// The vectorised loops compiled for each instruction set this CPU has (isa.h) give the bits of the
// baseline SSE2 build.
TEST(Determinism, EveryInstructionSetGivesThePinnedBits) {
  for (soft::Isa isa : {soft::Isa::kSse2, soft::Isa::kAvx2, soft::Isa::kAvx512}) {
    if (!soft::isaSupported(isa)) continue;
    auto w = testing::made(scenes::smallPile(200));
    ASSERT_TRUE(w);
    dynamic_cast<soft::SoftBackend&>(w->backend()).useIsa(isa);
    for (int k = 0; k < 6000; ++k) w->step();
    EXPECT_EQ(stateHash(w->state()), 0xe0fce5025d9696d8ULL) << soft::isaName(isa);
  }
}

// Likewise through a quake that flings grains out and on 2 threads: sparse rows (the AVX-512 pair
// loop fetches the first grains of 8 pairs by a permute when they span < 16 grains, else by a
// gather: both happen here), list rebuilds, pairs that change parts, and the separate half-step
// arrays of several parts against the in-place ones of one.
TEST(Determinism, EveryInstructionSetGivesTheBitsOfSse2WhenAQuakeFlingsGrainsOut) {
  const SceneDef quake = scenes::quakePileScene(200);
  auto hashFor = [&](soft::Isa isa, int threads) {
    SceneDef scene = quake;
    scene.soft.threads = threads;
    auto w = testing::makeWorld(scene);
    if (!w) return std::uint64_t{0};
    dynamic_cast<soft::SoftBackend&>(w->backend()).useIsa(isa);
    for (int k = 0; k < 10400; ++k) w->step();  // to t = 5.2 s: quake 1
    return stateHash(w->state());
  };
  const std::uint64_t sse2 = hashFor(soft::Isa::kSse2, 1);
  ASSERT_NE(sse2, 0u);
  for (soft::Isa isa : {soft::Isa::kAvx2, soft::Isa::kAvx512}) {
    if (!soft::isaSupported(isa)) continue;
    EXPECT_EQ(hashFor(isa, 1), sse2) << soft::isaName(isa) << ", 1 thread";
    EXPECT_EQ(hashFor(isa, 2), sse2) << soft::isaName(isa) << ", 2 threads";
  }
}

// One pinned hash per shared scene (tests/scenes) and backend, after a fixed number of steps
// that covers what the scene is for (a collision, a collapse, a quake). Obtained by running the
// code, as MatchesPinnedHash's. The soft backend computes in double with explicit operations
// only, so its pins hold on any x86-64 machine with the same libm. Box2D 2.4 computes in float
// inside Debian's libbox2d: its pins hold for this build of that library and this compiler's
// float-to-double conversions (Box2D promises determinism for one binary on one platform, not
// across builds), so a changed libbox2d-dev may move them without any change to rubble.
struct PinnedScene {
  const char* scene;
  const char* backend;
  int steps;
  std::uint64_t hash;
};

Result<std::unique_ptr<World>> sharedScene(const std::string& name, const std::string& backend) {
  SceneDef base;
  base.backend = backend;
  if (name == "small_pile") return scenes::smallPile(200, backend);
  if (name == "reference_pile") return scenes::referencePile(backend);
  if (name == "squeezed_rings") return scenes::squeezedRings(1000, 0.995, backend);
  if (name == "head_on_pair") {
    scenes::HeadOn h;
    h.ri = 0.4;
    h.rj = 1.2;
    return scenes::headOnPair(base, h);
  }
  if (name == "resting_pair") {
    scenes::RestingPair pair;
    pair.pushSpeed = 0.05;
    return scenes::restingPair(base, pair);
  }
  if (name == "lone_grain") {
    base.field.rAst = 20.0;
    return scenes::loneGrain(base, 15.0, 1.0);
  }
  return Error{"no shared scene " + name};
}

void PrintTo(const PinnedScene& p, std::ostream* os) {
  *os << p.scene << " on " << p.backend << ", " << p.steps << " steps";
}

class SceneHashes : public ::testing::TestWithParam<PinnedScene> {};

TEST_P(SceneHashes, MatchPinnedHash) {
  const PinnedScene& p = GetParam();
  auto w = testing::made(sharedScene(p.scene, p.backend));
  ASSERT_TRUE(w);
  for (int k = 0; k < p.steps; ++k) ASSERT_NE(w->step(), StepOutcome::Failed) << w->failure();
  EXPECT_EQ(stateHash(w->state()), p.hash) << std::hex << "got 0x" << stateHash(w->state());
}

const PinnedScene kPinned[] = {
    {"small_pile", "soft", 6000, 0xe0fce5025d9696d8ULL},  // = MatchesPinnedHash
    {"reference_pile", "soft", 3000, 0xc0bb8ce49930f163ULL},
    {"squeezed_rings", "soft", 2000, 0x21e1a5f59e5fb631ULL},
    {"head_on_pair", "soft", 200, 0xc44404ba453027c5ULL},
    {"resting_pair", "soft", 2000, 0x668ba0158ed916f7ULL},
    {"lone_grain", "soft", 4000, 0xdceb19db37c5e9cbULL},
#if RUBBLE_TEST_HAVE_BOX2D
    {"small_pile", "box2d", 720, 0xd932ec9bce08929cULL},
    {"reference_pile", "box2d", 300, 0x5b6c1c489e723c64ULL},
    {"squeezed_rings", "box2d", 120, 0x80a875bdb3cac1d8ULL},
    {"head_on_pair", "box2d", 30, 0xabe1fcecc1cd7e9dULL},
    {"resting_pair", "box2d", 240, 0x993598780ce5ebb8ULL},
    {"lone_grain", "box2d", 240, 0x30b56f70295e3217ULL},
#endif
};

INSTANTIATE_TEST_SUITE_P(Shared, SceneHashes, ::testing::ValuesIn(kPinned),
                         [](const ::testing::TestParamInfo<PinnedScene>& p) {
                           return std::string(p.param.scene) + "_" + p.param.backend;
                         });

}  // namespace
}  // namespace rubble::sim
