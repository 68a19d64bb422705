// Snapshots taken from a live world carry what pictures need, and nothing stale.

#include "sim/snapshot.h"

#include <gtest/gtest.h>

#include "scenes/piles.h"
#include "sim/observables.h"
#include "test_worlds.h"

namespace rubble::sim {
namespace {

TEST(Snapshot, CopiesTheWorldAndItsContactsWhenAsked) {
  SceneDef scene = scenes::smallPileScene(60);
  scene.name = "pile";
  auto world = testing::makeWorld(scene);
  ASSERT_TRUE(world);
  while (world->step() != StepOutcome::PeriodEnd) {
  }
  const Snapshot s = takeSnapshot(*world, true);
  const PileModel m = pileModelOf(*world);
  EXPECT_EQ(m.scene, "pile");
  EXPECT_EQ(m.backend, "soft");
  EXPECT_EQ(m.radius, world->model().radius);
  EXPECT_EQ(m.large, world->model().large);
  EXPECT_DOUBLE_EQ(m.rAst, world->rAst());
  EXPECT_EQ(s.quake, 0);
  EXPECT_TRUE(s.periodEnd);
  EXPECT_DOUBLE_EQ(s.time, scene.quake.period);
  EXPECT_DOUBLE_EQ(s.bigPsi, normalizedPsi(world->model(), world->state()));
  EXPECT_EQ(s.x, world->state().x);
  EXPECT_EQ(s.angle, world->state().angle);
  EXPECT_TRUE(s.hasContacts);
  std::vector<ContactSample> contacts;
  world->backend().contacts(world->model(), world->state(), contacts);
  ASSERT_EQ(s.contacts.size(), contacts.size());
  ASSERT_FALSE(contacts.empty());  // a collapsed pile touches
  EXPECT_EQ(s.contacts[0].fn, contacts[0].fn);
  EXPECT_FALSE(takeSnapshot(*world, false).hasContacts);
}

TEST(Snapshot, ShakingOnlyInsideAQuake) {
  PileModel m;
  m.quakePeriod = 12.5;
  m.quakeDuration = 1.25;
  EXPECT_FALSE(m.shaking(5.0, false));  // initial collapse: no quake yet
  EXPECT_TRUE(m.shaking(25.6, false));  // quake 2 runs over [25, 26.25)
  EXPECT_FALSE(m.shaking(26.3, false));
  EXPECT_FALSE(m.shaking(25.0, true));  // the period end of period 1 is the instant before quake 2
}

}  // namespace
}  // namespace rubble::sim
