// The per-stage profile of World::step (sim/step_profile.h): opt-in, counts what it says, and
// never changes the results. Not a speed test: no time is compared with a bound.

#include "sim/step_profile.h"

#include <gtest/gtest.h>

#include <string>

#include "scenes/piles.h"
#include "sim/backends/soft/soft_backend.h"
#include "sim/state_hash.h"
#include "test_worlds.h"

namespace rubble::sim {
namespace {

std::uint64_t hashAfter(const std::string& backend, int steps, bool profiling) {
  auto w = testing::made(scenes::smallPile(200, backend));
  w->setProfiling(profiling);
  for (int k = 0; k < steps; ++k) w->step();
  return stateHash(w->state());
}

TEST(StepProfile, ProfilingDoesNotChangeTheResults) {
  EXPECT_EQ(hashAfter("soft", 3000, true), hashAfter("soft", 3000, false));
#if RUBBLE_TEST_HAVE_BOX2D
  EXPECT_EQ(hashAfter("box2d", 300, true), hashAfter("box2d", 300, false));
#endif
}

TEST(StepProfile, CountsStepsRebuildsAndStageTimes) {
  auto w = testing::made(scenes::smallPile(200));
  for (int k = 0; k < 500; ++k) w->step();
  const auto& soft = dynamic_cast<const soft::SoftBackend&>(w->backend());
  const std::int64_t buildsBefore = soft.listBuilds();
  w->setProfiling(true);
  for (int k = 0; k < 3000; ++k) w->step();  // the collapse and quake 1: many rebuilds
  const StepProfile& p = w->profile();
  EXPECT_EQ(p.steps, 3000);
  EXPECT_EQ(p.neighborBuilds, soft.listBuilds() - buildsBefore);
  EXPECT_GT(p.neighborBuilds, 10);
  EXPECT_GT(p.contactSeconds, 0.0);
  EXPECT_GT(p.integrateSeconds, 0.0);
  EXPECT_GT(p.neighborSeconds, 0.0);
  EXPECT_GE(p.worldSeconds(), 0.0);  // the stages are parts of the whole step
  EXPECT_EQ(p.observeSeconds, 0.0);  // nobody reported any
  w->addObserveTime(0.25);
  EXPECT_EQ(w->profile().observeSeconds, 0.25);
  const std::string table = p.table();
  for (const char* stage : {"neighbour list", "contact forces", "integration", "world",
                            "observation", "total over 3000 steps"})
    EXPECT_NE(table.find(stage), std::string::npos) << stage << "\n" << table;
}

TEST(StepProfile, OffByDefaultAndResetWhenTurnedOn) {
  auto w = testing::made(scenes::smallPile(50));
  EXPECT_FALSE(w->profiling());
  for (int k = 0; k < 100; ++k) w->step();
  w->addObserveTime(1.0);
  EXPECT_EQ(w->profile().steps, 0);
  EXPECT_EQ(w->profile().stepSeconds, 0.0);
  EXPECT_EQ(w->profile().observeSeconds, 0.0);
  w->setProfiling(true);
  for (int k = 0; k < 10; ++k) w->step();
  w->setProfiling(false);  // keeps what it measured, measures nothing more
  for (int k = 0; k < 10; ++k) w->step();
  EXPECT_EQ(w->profile().steps, 10);
  w->setProfiling(true);  // turning it on again starts from zero
  EXPECT_EQ(w->profile().steps, 0);
}

}  // namespace
}  // namespace rubble::sim
