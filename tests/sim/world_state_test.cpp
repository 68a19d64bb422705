// World::save/restore: one value holds the whole mutable state, so save → restore → step gives
// the same bits as stepping on (soft: at any step; Box2D: from period ends, where it rebuilds
// its own contacts), the period's counters included; a state that does not fit is refused and
// leaves the world as it was.

#include "sim/world_state.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenes/piles.h"
#include "sim/analysis/series.h"
#include "sim/state_hash.h"
#include "test_worlds.h"

namespace rubble::sim {
namespace {

void stepTo(World& w, std::int64_t steps) {
  while (w.stepsTaken() < steps) ASSERT_NE(w.step(), StepOutcome::Failed) << w.failure();
}

void toPeriodEnd(World& w) {
  StepOutcome r;
  do r = w.step();
  while (r == StepOutcome::Advanced);
  ASSERT_EQ(r, StepOutcome::PeriodEnd) << w.failure();
}

TEST(WorldState, SoftFromAMidPeriodStateIsBitIdentical) {
  const SceneDef scene = scenes::smallPileScene(120);
  auto straight = testing::made(World::create(scene));
  auto first = testing::made(World::create(scene));
  stepTo(*first, 7000);  // settling after quake 1 (T = 2 s, T_S = 0.2 s: t = 3.5 s)
  const WorldState saved = first->save();
  ASSERT_FALSE(saved.contacts.empty());  // a collapsed pile carries springs
  auto again = testing::made(World::fromState(scene, first->model(), saved));
  stepTo(*straight, 7000);
  for (World* w : {straight.get(), again.get()}) toPeriodEnd(*w);
  EXPECT_EQ(stateHash(again->state()), stateHash(straight->state()));
  EXPECT_EQ(again->stepsTaken(), straight->stepsTaken());
  // The period's counters survive too: the period-end row is the same in every column.
  const SeriesRow a = observePeriodEnd(*again, nullptr), b = observePeriodEnd(*straight, nullptr);
  for (const SeriesColumn& c : seriesColumns()) EXPECT_EQ(c.get(a), c.get(b)) << c.name;
}

TEST(WorldState, RestoreInPlaceRewindsExactly) {
  auto w = testing::made(scenes::smallPile(100));
  stepTo(*w, 3000);
  const WorldState saved = w->save();
  stepTo(*w, 5000);
  const std::uint64_t ahead = stateHash(w->state());
  ASSERT_TRUE(w->restore(saved));
  EXPECT_EQ(w->stepsTaken(), 3000);
  EXPECT_EQ(w->save().contacts, saved.contacts);
  stepTo(*w, 5000);
  EXPECT_EQ(stateHash(w->state()), ahead);
}

#if RUBBLE_TEST_HAVE_BOX2D
TEST(WorldState, Box2dFromAPeriodEndIsBitIdentical) {
  const SceneDef scene = scenes::smallPileScene(80, "box2d");
  auto straight = testing::made(World::create(scene));
  auto first = testing::made(World::create(scene));
  toPeriodEnd(*first);
  toPeriodEnd(*first);
  auto again = testing::made(World::fromState(scene, first->model(), first->save()));
  for (int p = 0; p < 4; ++p) toPeriodEnd(*straight);
  for (int p = 0; p < 2; ++p) toPeriodEnd(*again);
  EXPECT_EQ(stateHash(again->state()), stateHash(straight->state()));
}
#endif

TEST(WorldState, AStateThatDoesNotFitIsRefusedAndChangesNothing) {
  auto w = testing::made(scenes::smallPile(60));
  stepTo(*w, 2500);
  const std::uint64_t before = stateHash(w->state());
  const WorldState good = w->save();

  WorldState shorter = good;
  shorter.grains.vx.pop_back();
  EXPECT_FALSE(w->restore(shorter));

  WorldState lateClock = good;
  lateClock.clock.stepInPeriod = w->stepsPerPeriod() + 1;
  EXPECT_FALSE(w->restore(lateClock));

  // The pair of grains farthest apart: never in the neighbour list.
  std::uint32_t fi = 0, fj = 1;
  double far = 0.0;
  for (std::uint32_t i = 0; i < 60; ++i)
    for (std::uint32_t j = i + 1; j < 60; ++j) {
      const double d =
          std::hypot(good.grains.x[j] - good.grains.x[i], good.grains.y[j] - good.grains.y[i]);
      if (d > far) far = d, fi = i, fj = j;
    }
  ASSERT_GT(far, 5.0);
  WorldState farPair = good;
  farPair.contacts.push_back({fi, fj, 0.01});
  std::sort(farPair.contacts.begin(), farPair.contacts.end(),
            [](const auto& a, const auto& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); });
  const Status refused = w->restore(farPair);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("not near"), std::string::npos);

  EXPECT_EQ(stateHash(w->state()), before);
  EXPECT_EQ(w->save().contacts, good.contacts);  // the history too is as it was
  EXPECT_EQ(w->stepsTaken(), 2500);
}

}  // namespace
}  // namespace rubble::sim
