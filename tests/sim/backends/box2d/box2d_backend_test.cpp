// The Box2D backend's own mapping and its Box2D 2.4 traps (docs/BACKENDS.md): restitution per
// pair, touching-only contacts, sliding rule, overlap sign, angle precision, sleeping off.
// Built only when the box2d backend is (tests/sim/CMakeLists.txt).

#include "sim/backends/box2d/box2d_backend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "../../test_worlds.h"
#include "scenes/piles.h"
#include "scenes/two_grains.h"
#include "sim/io/checkpoint.h"
#include "sim/state_hash.h"
#include "sim/world.h"

namespace rubble::sim::box2d {
namespace {

class Box2dBackendTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const BackendInfo* info = findBackend("box2d");
    ASSERT_NE(info, nullptr);
    ASSERT_NE(info->create, nullptr);  // this suite is only built with Box2D
  }
  // No quake; g and R_ast as given.
  static SceneDef scene(double g, double rAst) {
    SceneDef s;
    s.backend = "box2d";
    s.field.g = g;
    s.field.rAst = rAst;
    s.quake.duration = 0.0;
    return s;
  }
  static void steps(World& w, int n) {
    for (int k = 0; k < n; ++k) ASSERT_NE(w.step(), StepOutcome::Failed) << w.failure();
  }
};

// Restitution of the never-attractive law in closed form, e = exp(-ζ(π - φ)/√(1-ζ²)) with
// φ = atan2(2ζ√(1-ζ²), 1-2ζ²): at the force's end ω_d t* = π - φ, where the bracket
// cos ω_d t* - ζ/√(1-ζ²) sin ω_d t* equals -1 (docs/PHYSICS.md), so only the decay remains.
double neverAttractiveE(double zeta) {
  const double root = std::sqrt(1.0 - zeta * zeta);
  const double phi = std::atan2(2.0 * zeta * root, 1.0 - 2.0 * zeta * zeta);
  return std::exp(-zeta * (std::numbers::pi - phi) / root);
}

TEST(Box2dMapping, PairRestitutionIsTheContactLawsRestitution) {
  SceneDef s;  // k_n = 1e4, γ = 30
  // Two R = 1 grains: m_eff = 0.5, ζ = 30 / (2 √(1e4 · 0.5)) = 0.21213.
  // Two R = 0.5 grains: m_eff = 0.125, ζ = 30 / (2 √(1e4 · 0.125)) = 0.42426.
  s.contact.attractiveDashpot = true;  // e = exp(-πζ/√(1-ζ²)): 0.51 and 0.23
  EXPECT_NEAR(pairRestitution(s, 1.0, 1.0), 0.5057, 5e-4);
  EXPECT_NEAR(pairRestitution(s, 0.25, 0.25), 0.2295, 5e-4);
  s.contact.attractiveDashpot = false;  // the default: the force ends early, e is higher
  EXPECT_NEAR(pairRestitution(s, 1.0, 1.0), neverAttractiveE(0.21213), 1e-4);
  EXPECT_NEAR(pairRestitution(s, 0.25, 0.25), neverAttractiveE(0.42426), 1e-4);
  EXPECT_GT(pairRestitution(s, 1.0, 1.0), 0.5057 + 0.02);
  // Unequal masses: m_eff = 0.16 · 1.44 / 1.6 = 0.144, ζ = 30 / (2 √1440) = 0.39528.
  EXPECT_NEAR(pairRestitution(s, 0.16, 1.44), neverAttractiveE(0.39528), 1e-4);
}

TEST_F(Box2dBackendTest, CountsOnlyTouchingContacts) {
  // A and B overlap by 1 mm (inside Box2D's slop, so nothing pushes them apart); C sits 5 cm
  // from B, inside Box2D's fattened AABBs (0.1 m), so Box2D keeps a non-touching contact there.
  GrainModel m;
  for (int k = 0; k < 3; ++k) m.add(0.5, false, 1.0, 1.0);
  GrainState st;
  st.resize(3);
  st.x = {-0.4995, 0.4995, 1.5495};
  auto w = testing::makeWorld(scene(0.0, 1.0), m, st);
  ASSERT_TRUE(w);
  steps(*w, 10);
  EXPECT_EQ(w->backend().totals().contacts, 1);
  std::vector<ContactSample> samples;
  w->backend().contacts(w->model(), w->state(), samples);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].i, 0u);
  EXPECT_EQ(samples[0].j, 1u);
}

// A large grain at O and a small one pressed onto it by the field (g/R_ast = 0.1 s^-2, so the
// per-step approach c d dt ≈ 1e-3 m/s stays under the restitution threshold: a resting contact).
std::unique_ptr<World> restingPair(double overlap) {
  GrainModel m;
  m.add(1.0, true, 1.0, 1.0);
  m.add(0.5, false, 1.0, 1.0);
  GrainState st;
  st.resize(2);
  st.x = {0.0, 1.5 - overlap};
  SceneDef s;
  s.backend = "box2d";
  s.field.rAst = 10.0;
  s.quake.duration = 0.0;
  auto w = World::create(s, m, st);
  EXPECT_TRUE(w) << (w ? "" : w.error().message);
  return w ? std::move(*w) : nullptr;
}

double pairOverlap(const World& w) {
  const GrainState& s = w.state();
  return 1.5 - std::hypot(s.x[1] - s.x[0], s.y[1] - s.y[0]);
}

TEST_F(Box2dBackendTest, OverlapIsPenetrationOverTheSmallerRadius) {
  // 3 mm is inside Box2D's slop (5 mm): nothing pushes the grains apart and the overlap stays.
  auto w = restingPair(0.003);
  ASSERT_TRUE(w);
  steps(*w, 120);
  EXPECT_NEAR(pairOverlap(*w), 0.003, 2e-4);
  w->backend().resetCounters();
  steps(*w, 1);
  // Box2D's separation is negative for penetration; the ratio is δ over the smaller radius.
  EXPECT_NEAR(w->backend().totals().maxOverlapRatio, pairOverlap(*w) / 0.5, 1e-5);
  EXPECT_EQ(w->backend().totals().worstI, 0u);  // the pair that reached it, for health messages
  EXPECT_EQ(w->backend().totals().worstJ, 1u);
}

TEST_F(Box2dBackendTest, RestingOverlapSettlesAtTheLinearSlop) {
  // Box2D's position solver removes only penetration beyond b2_linearSlop = 0.005 m, so a 2 cm
  // overlap relaxes to 5 mm (1 % of a small grain's radius) and stays there: the rigid
  // backend's overlap statistics at rest measure this tolerance, not a stiffness.
  auto w = restingPair(0.02);
  ASSERT_TRUE(w);
  steps(*w, 240);
  EXPECT_NEAR(pairOverlap(*w), 0.005, 3e-4);
}

TEST_F(Box2dBackendTest, TwoGrainRestitutionIsTheMappedValue) {
  // Within 2 % of the mapped e for every size pair, both contact-end rules and several contact
  // starts within a step (the rigid impulse takes e at once, whatever the penetration).
  const double pairs[][2] = {{0.4, 0.4}, {0.5, 0.5}, {1.0, 1.0}, {0.4, 1.2}, {1.2, 1.2}};
  for (const auto& p : pairs)
    for (bool attractive : {false, true}) {
      SceneDef s;
      s.backend = "box2d";
      s.contact.attractiveDashpot = attractive;
      const double e = pairRestitution(s, p[0] * p[0], p[1] * p[1]);
      for (int phase = 0; phase < 4; ++phase) {
        const double gap = 0.01 + 0.25 * phase * 0.5 / 120.0;  // quarter steps of travel
        EXPECT_NEAR(testing::rebound(s, {.ri = p[0], .rj = p[1], .gap = gap}).restitution, e,
                    0.02 * e)
            << "R " << p[0] << ", " << p[1] << (attractive ? " attractive" : "") << " phase "
            << phase;
      }
    }
}

TEST_F(Box2dBackendTest, SlidesWhenFrictionSaturatesAndSticksOtherwise) {
  // A large grain at O, a small one pressed on it by the field (rotation frozen, so it cannot
  // roll) moving tangentially. One step: at 1 m/s the friction impulse μ λ_n cannot stop the
  // slip (slides, F_t = μ f_n); at 1 mm/s with μ = 100 it does (sticks, F_t < μ f_n).
  struct Case {
    double mu, speed;
    bool slides;
  };
  for (const Case c : {Case{0.3, 1.0, true}, Case{100.0, 1e-3, false}}) {
    SceneDef s = scene(1.0, 1.0);
    s.contact.mu = c.mu;
    GrainModel m;
    m.add(1.0, true, 1.0, INFINITY);
    m.add(0.5, false, 1.0, INFINITY);
    GrainState st;
    st.resize(2);
    st.x = {0.0, 1.499};
    st.vy = {0.0, c.speed};
    auto w = testing::makeWorld(s, m, st);
    ASSERT_TRUE(w);
    steps(*w, 1);
    std::vector<ContactSample> samples;
    w->backend().contacts(w->model(), w->state(), samples);
    ASSERT_EQ(samples.size(), 1u);
    EXPECT_GT(samples[0].fn, 0.0);
    EXPECT_EQ(samples[0].sliding, c.slides) << "mu " << c.mu;
    EXPECT_EQ(w->backend().totals().sliding, c.slides ? 1 : 0);
    if (c.slides)
      EXPECT_NEAR(samples[0].ft, c.mu * samples[0].fn, kSlidingTolerance * c.mu * samples[0].fn);
    else
      EXPECT_LT(samples[0].ft, 0.5 * c.mu * samples[0].fn);
  }
}

TEST_F(Box2dBackendTest, AngleAccumulatesWithoutLosingPrecision) {
  // A lone grain spinning at 10 rad/s for 100 s turns 1000 rad. Box2D's float angle would be
  // ~1e3 with 6e-5 rad resolution and drift over 12000 additions; the World's angle must not.
  auto w = testing::made(scenes::loneGrain(scene(0.0, 1.0), 0.0, 10.0));
  ASSERT_TRUE(w);
  steps(*w, 12000);
  EXPECT_NEAR(w->state().angle[0], 10.0 * w->time(), 1e-3);
  EXPECT_DOUBLE_EQ(w->state().omega[0], 10.0);
}

TEST_F(Box2dBackendTest, SleepingIsOffSoAWeakFieldKeepsActing) {
  // A lone grain at x0 = 0.1 m in the field with g/R_ast = 0.1 s^-2 creeps (speed < 1 cm/s for
  // the first second): Box2D would put it to sleep after 0.5 s and drop the force. It must
  // follow the oscillation x0 cos(√(g/R_ast) t).
  auto w = testing::made(scenes::loneGrain(scene(1.0, 10.0), 0.1));
  ASSERT_TRUE(w);
  steps(*w, 360);  // 3 s
  // Kick-then-drift Euler visits the leapfrog positions of a start velocity h a(x0)/2, i.e.
  // x = x0 [cos ωt - (ωh/2) sin ωt] to O(h²): the 1e-4 m lag is the scheme, not the field.
  const double om = std::sqrt(0.1), t = w->time(), h = w->dt();
  EXPECT_NEAR(w->state().x[0], 0.1 * (std::cos(om * t) - 0.5 * om * h * std::sin(om * t)), 1e-5);
}

TEST_F(Box2dBackendTest, RestartFromAPeriodEndIsBitIdentical) {
  // Box2D keeps contacts and warm-start impulses a checkpoint does not hold; rebuilding its
  // world from the grains at every period start makes the resumed run the same run.
  const SceneDef s = scenes::smallPileScene(100, "box2d");
  auto runPeriods = [](World& w, int periods) {
    for (int p = 0; p < periods;) {
      const StepOutcome r = w.step();
      ASSERT_NE(r, StepOutcome::Failed) << w.failure();
      p += r == StepOutcome::PeriodEnd;
    }
  };
  auto straight = World::create(s);
  ASSERT_TRUE(straight);
  runPeriods(**straight, 4);
  auto first = World::create(s);
  ASSERT_TRUE(first);
  runPeriods(**first, 2);
  auto cp = decodeCheckpoint(encodeCheckpoint(**first, 2), "<memory>");
  ASSERT_TRUE(cp) << cp.error().message;
  runPeriods(*cp->world, 2);
  EXPECT_EQ(cp->world->time(), (*straight)->time());
  EXPECT_EQ(stateHash(cp->world->state()), stateHash((*straight)->state()));
}

}  // namespace
}  // namespace rubble::sim::box2d
