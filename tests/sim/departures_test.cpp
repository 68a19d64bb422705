// Departures from the paper's model (sim/scene.h DepartureDef, docs/FLYWHEELS.md "Departures"):
// each does what it states, and nothing when off.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "scenes/piles.h"
#include "scenes/two_grains.h"
#include "sim/backends/soft/soft_backend.h"
#include "sim/state_hash.h"
#include "test_worlds.h"

namespace rubble::sim {
namespace {

SceneDef emptyField() {
  SceneDef scene;
  scene.field.g = 0.0;  // no field: the grain stays where it is, only its spin changes
  scene.field.rAst = 20.0;
  return scene;
}

// dω/dt = -c ω (FLYWHEELS.md eq. D1) for a grain that touches nothing: ω(t) = ω0 e^{-c t}.
TEST(Departures, SpinDragDecaysALoneSpinExponentially) {
  SceneDef scene = emptyField();
  scene.departure.spinDrag = 0.5;
  auto w = testing::made(scenes::loneGrain(scene, 3.0, 2.0));
  const int steps = 4000;  // 2 s at dt = 5e-4 s
  double previous = w->state().omega[0];
  for (int k = 0; k < steps; ++k) {
    ASSERT_NE(w->step(), StepOutcome::Failed);
    ASSERT_LT(w->state().omega[0], previous);
    previous = w->state().omega[0];
  }
  const double t = steps * w->dt();
  EXPECT_NEAR(w->state().omega[0], 2.0 * std::exp(-0.5 * t), 1e-12);
}

TEST(Departures, WithoutSpinDragALoneSpinKeepsItsBits) {
  SceneDef scene = emptyField();
  ASSERT_EQ(scene.departure.spinDrag, 0.0);  // the paper's law is the default
  auto w = testing::made(scenes::loneGrain(scene, 3.0, 2.0));
  for (int k = 0; k < 4000; ++k) ASSERT_NE(w->step(), StepOutcome::Failed);
  EXPECT_EQ(w->state().omega[0], 2.0);
}

TEST(Departures, SpinDragOnABackendThatKeepsItsOwnSpinsIsRefused) {
  SceneDef scene = emptyField();
  scene.backend = "box2d";
  scene.departure.spinDrag = 1.0;
  auto w = scenes::loneGrain(scene, 3.0, 2.0);
  ASSERT_FALSE(w);
  EXPECT_NE(w.error().message.find("departure.spin_drag"), std::string::npos) << w.error().message;
}

// Local torque damping (FLYWHEELS.md eq. D2) acts on torques, not on spins: a grain that touches
// nothing keeps its spin to the bit (a spin drag would brake it).
TEST(Departures, TorqueDampingLeavesALoneSpinAlone) {
  SceneDef scene = emptyField();
  scene.departure.torqueDamping = 0.7;
  auto w = testing::made(scenes::loneGrain(scene, 3.0, 2.0));
  for (int k = 0; k < 4000; ++k) ASSERT_NE(w->step(), StepOutcome::Failed);
  EXPECT_EQ(w->state().omega[0], 2.0);
}

// A fast-spinning grain hits a still one head-on: the contact slides from its first step to its
// last (slip ω0 R0 = 10 m/s against an approach of 0.5 m/s), so the friction force is μ f_n
// whatever the spins, the translation is the same with and without damping, and the torque on
// grain 0 always opposes its spin: with eq. D2 the spin it loses is (1 + α) times as large.
TEST(Departures, TorqueDampingBrakesASpinThatItsTorqueOpposes1PlusAlphaTimesHarder) {
  struct Outcome {
    double vx0, vy0, vx1, vy1, omega0, omega1;
  };
  auto collide = [](double alpha) {
    SceneDef scene = emptyField();
    scene.field.rAst = 1.0;
    scene.quake.duration = 0.0;
    scene.contact.mu = 0.5;
    scene.departure.torqueDamping = alpha;
    GrainModel m;
    m.add(0.5, false, 1.0, 1.0);
    m.add(0.5, false, 1.0, 1.0);
    GrainState st;
    st.resize(2);
    st.x = {-0.51, 0.5};
    st.vx = {0.5, 0.0};
    st.omega = {20.0, 0.0};
    auto w = testing::made(World::create(scene, std::move(m), std::move(st)));
    for (int k = 0; k < 400; ++k) EXPECT_NE(w->step(), StepOutcome::Failed);  // 0.2 s: hit, part
    const GrainState& s = w->state();
    EXPECT_GT(s.x[1] - s.x[0], 1.0) << "the grains must have parted";
    return Outcome{s.vx[0], s.vy[0], s.vx[1], s.vy[1], s.omega[0], s.omega[1]};
  };
  const Outcome paper = collide(0.0), damped = collide(0.7);
  ASSERT_LT(paper.omega0, 20.0 - 0.5);  // the collision did brake it (by 0.67 rad/s)
  EXPECT_EQ(damped.vx0, paper.vx0);
  EXPECT_EQ(damped.vy0, paper.vy0);
  EXPECT_EQ(damped.vx1, paper.vx1);
  EXPECT_EQ(damped.vy1, paper.vy1);
  EXPECT_NEAR((20.0 - damped.omega0) / (20.0 - paper.omega0), 1.7, 1e-9);
  // grain 1 is spun up by a torque of its spin's sign: damped to 1 − α of it, but for the first
  // closing half kick, when ω1 = 0 and nothing is damped (measured 0.352)
  EXPECT_GT(damped.omega1 / paper.omega1, 0.3);
  EXPECT_LT(damped.omega1 / paper.omega1, 0.4);
}

TEST(Departures, TorqueDampingOnABackendThatIntegratesItsOwnSpinsIsRefused) {
  SceneDef scene = emptyField();
  scene.backend = "box2d";
  scene.departure.torqueDamping = 0.5;
  auto w = scenes::loneGrain(scene, 3.0, 2.0);
  ASSERT_FALSE(w);
  EXPECT_NE(w.error().message.find("departure.torque_damping"), std::string::npos)
      << w.error().message;
}

// --- The departures of docs/FLYWHEELS.md D3-D8 -------------------------------------------------

// The contact-law departures run a portable pair loop (sim/backends/soft/departure_law.h). With
// every departure at 0 it is the paper's law to the bit: a small pile collapsing and quaking
// (rotation, sliding, fresh and parting contacts), on one thread and on two, both normal laws.
TEST(Departures, PortablePairLoopGivesThePaperKernelsBits) {
  for (const bool attractive : {false, true}) {
    for (const int threads : {1, 2}) {
      auto run = [&](bool portable) {
        SceneDef scene = scenes::smallPileScene(120);
        scene.contact.attractiveDashpot = attractive;
        scene.soft.threads = threads;
        auto w = testing::made(World::create(scene));
        auto& backend = dynamic_cast<soft::SoftBackend&>(w->backend());
        backend.usePortableLaw(portable);
        w->stateChanged();
        std::int64_t sliding = 0;
        for (int k = 0; k < 5000; ++k) {  // 2.5 s: the collapse and quake 1 (T = 2 s)
          EXPECT_NE(w->step(), StepOutcome::Failed);
          sliding += w->backend().totals().sliding;
        }
        EXPECT_GT(sliding, 1000) << "the pile must slide for this test to mean anything";
        std::vector<ContactHistoryEntry> contacts;
        w->backend().saveContacts(contacts);
        std::uint64_t h = stateHash(w->state());
        for (const ContactHistoryEntry& c : contacts) h = fnv1a(&c.xi, sizeof c.xi, h);
        return h;
      };
      EXPECT_EQ(run(true), run(false)) << "attractive " << attractive << ", threads " << threads;
    }
  }
}

// A grain resting on a heavy one, stuck (below the Coulomb limit), oscillates tangentially on
// the Cundall spring: m ẍ = −k_t x. With the tangential dashpot (eq. D3) m ẍ = −k_t x − γ_t ẋ,
// whose peaks decay as e^{−γ_t t / (2 m)}; without it they keep their height.
TEST(Departures, TangentialDashpotDampsAStuckContactAtGammaTOver2m) {
  auto peakDecay = [](double x) {  // ln(last peak / first peak) / (their time apart)
    scenes::RestingPair probe;
    testing::made(scenes::restingPair(SceneDef{}, probe));
    scenes::RestingPair pair;
    pair.pushSpeed = 0.6 * pair.mu * probe.fn / std::sqrt(probe.kt * probe.mass);
    SceneDef scene;
    scene.departure.tangentialDamping = x;
    auto w = testing::made(scenes::restingPair(scene, pair));
    std::vector<std::pair<double, double>> peaks;  // (t, x) at the maxima of x
    double a = 0.0, b = w->state().x[0];
    for (int k = 0; k < 2400; ++k) {  // 1.2 s, ~20 periods of 2π √(m / k_t) = 59 ms
      EXPECT_NE(w->step(), StepOutcome::Failed);
      const double c = w->state().x[0];
      if (k >= 2 && b > a && b >= c) peaks.emplace_back(w->time() - w->dt(), b);
      a = b;
      b = c;
    }
    EXPECT_EQ(w->backend().totals().slidingSteps, 0);
    EXPECT_GE(peaks.size(), 15u);
    return std::log(peaks.back().second / peaks.front().second) /
           (peaks.back().first - peaks.front().first);
  };
  const double mass = 0.25, gamma = SceneDef{}.contact.gamma;  // restingPair's small grain
  EXPECT_NEAR(peakDecay(0.0), 0.0, 1e-3);
  for (const double x : {0.01, 0.03}) {
    const double expected = -x * gamma / (2.0 * mass);  // −0.6 and −1.8 /s
    EXPECT_NEAR(peakDecay(x), expected, 0.02 * std::abs(expected)) << "x = " << x;
  }
}

// At the Coulomb cap the dashpot adds nothing: a grain pushed well past the stick limit
// decelerates at μ f_n / m with a dashpot as strong as the normal one (γ_t = γ), as without it.
// (Why it does not remove the flywheels: their contacts slide, docs/FLYWHEELS.md.)
TEST(Departures, TangentialDashpotDoesNotActAtTheCoulombCap) {
  scenes::RestingPair probe;
  testing::made(scenes::restingPair(SceneDef{}, probe));
  scenes::RestingPair pair;
  pair.pushSpeed = 5.0 * pair.mu * probe.fn / std::sqrt(probe.kt * probe.mass);
  SceneDef scene;
  scene.departure.tangentialDamping = 1.0;
  auto w = testing::made(scenes::restingPair(scene, pair));
  for (int k = 0; k < 20; ++k) w->step();
  const double v1 = w->state().vx[0], t1 = w->time();
  for (int k = 0; k < 40; ++k) w->step();
  const double v2 = w->state().vx[0], t2 = w->time();
  EXPECT_GE(w->backend().totals().slidingSteps, 60);  // every step at the cap
  const double expected = pair.mu * pair.fn / pair.mass;
  EXPECT_NEAR((v1 - v2) / (t2 - t1), expected, 0.02 * expected);
}

// A frictionless contact (μ = 0: no tangential force) under a spinning grain: only the rolling
// torque (eq. D4) acts on its spin, J dω/dt = −μ_r R_eff f_n, so ω falls linearly and stops at
// t_s = J ω0 / (μ_r R_eff f_n), then stays within ω_c of 0. Without it the spin keeps its bits.
TEST(Departures, RollingResistanceStopsASpinningGrainAtJOmegaOverMuRReffFn) {
  auto spinning = [](double muR) {
    SceneDef scene;
    scene.field.g = 10.0;
    scene.field.rAst = 10.0;  // c = −1 /s²
    scene.quake.duration = 0.0;
    scene.contact.mu = 0.0;
    scene.departure.rollingFriction = muR;
    GrainModel m;
    m.add(0.5, false, 1.0, 1.0);        // m = 0.25 kg, J = 1/32 kg m²
    m.add(1.0, true, 1e12, INFINITY);   // at O, where the field vanishes: it stays there
    const double delta = m.mass[0] * 1.5 / (scene.contact.kn + m.mass[0]);  // k_n δ = m (1.5 − δ)
    GrainState s;
    s.resize(2);
    s.y = {1.5 - delta, 0.0};
    s.omega = {2.0, 0.0};
    return testing::made(World::create(scene, std::move(m), std::move(s)));
  };
  const double muR = 0.1, j = 0.25 * 0.25 / 2.0, rEff = 0.5 * 1.0 / 1.5;
  const double fn = 1e4 * (0.25 * 1.5 / (1e4 + 0.25));
  const double ts = j * 2.0 / (muR * rEff * fn);  // 5.0 s
  auto w = spinning(muR);
  const auto half = static_cast<int>(std::lround(0.5 * ts / w->dt()));
  for (int k = 0; k < half; ++k) ASSERT_NE(w->step(), StepOutcome::Failed);
  EXPECT_NEAR(w->state().omega[0], 1.0, 1e-3);  // ω0 − (μ_r R_eff f_n / J) t_s / 2
  for (int k = 0; k < half + 200; ++k) ASSERT_NE(w->step(), StepOutcome::Failed);  // t_s + 0.1 s
  EXPECT_LE(std::abs(w->state().omega[0]), SceneDef{}.departure.rollingOmega);
  auto paper = spinning(0.0);
  for (int k = 0; k < half; ++k) ASSERT_NE(paper->step(), StepOutcome::Failed);
  EXPECT_EQ(paper->state().omega[0], 2.0);
}

// History reset on sliding (eq. D5): a grain pushed past the stick limit slides; after every
// step at the Coulomb cap its contact's ξ is 0, so the next step's spring force is
// k_t |v_t| dt, not μ f_n — the friction saws up from 0 and the grain slides farther.
TEST(Departures, SlideResetZeroesTheHistoryAfterEverySlidingStep) {
  auto slide = [](bool reset, double& travel, int& resets) {
    scenes::RestingPair probe;
    testing::made(scenes::restingPair(SceneDef{}, probe));
    scenes::RestingPair pair;
    pair.pushSpeed = 5.0 * pair.mu * probe.fn / std::sqrt(probe.kt * probe.mass);
    SceneDef scene;
    scene.departure.slideReset = reset;
    auto w = testing::made(scenes::restingPair(scene, pair));
    std::vector<ContactHistoryEntry> c;
    bool slidLast = false;
    resets = 0;
    for (int k = 0; k < 400; ++k) {  // 0.2 s: it stops after ~0.05 s (paper) or later (reset)
      ASSERT_NE(w->step(), StepOutcome::Failed);
      w->backend().saveContacts(c);
      ASSERT_EQ(c.size(), 1u);
      const bool slid = w->backend().totals().sliding == 1;
      if (reset && slid) {
        EXPECT_EQ(c[0].xi, 0.0);
        ++resets;
      } else if (reset && slidLast) {
        // ξ = 0 + v_t dt with v_t the half-step speed, ≈ v(t + dt): the closing kick's force
        // k_t ξ is small now (0.1 % of the speed in dt/2)
        EXPECT_NEAR(std::abs(c[0].xi), std::abs(w->state().vx[0]) * w->dt(),
                    0.01 * std::abs(w->state().vx[0]) * w->dt());
      }
      if (!reset && slid) {  // Cundall: |ξ| = μ f_n / k_t (f_n within 2e-3 of the static load
                             // as the grain slides off the top)
        EXPECT_NEAR(std::abs(c[0].xi) * pair.kt, pair.mu * pair.fn, 2e-3 * pair.mu * pair.fn);
      }
      slidLast = slid;
    }
    travel = w->state().x[0];
  };
  double paper = 0.0, reset = 0.0;
  int resetsPaper = 0, resets = 0;
  slide(false, paper, resetsPaper);
  slide(true, reset, resets);
  EXPECT_GE(resets, 5);
  EXPECT_GT(reset, 1.3 * paper);  // the mean friction over a saw tooth is well below μ f_n
}

// Spins zeroed at each quake's start (eq. D6): a free spin coasts through period 0 and is 0 from
// the first step of quake 1 on; without the option it keeps its bits.
TEST(Departures, SpinResetZeroesTheSpinsAtEachQuakeStart) {
  for (const bool on : {false, true}) {
    SceneDef scene = emptyField();
    scene.quake.period = 0.5;
    scene.quake.duration = 0.1;
    scene.departure.spinReset = on;
    GrainModel m;
    m.add(0.5, false, 1.0, 1.0);
    GrainState st;
    st.resize(1);
    st.x = {3.0};
    st.omega = {2.0};
    auto w = testing::made(World::create(scene, std::move(m), std::move(st)));
    const std::int64_t perPeriod = w->stepsPerPeriod();
    for (std::int64_t k = 0; k < perPeriod; ++k) ASSERT_NE(w->step(), StepOutcome::Failed);
    EXPECT_EQ(w->state().omega[0], 2.0);  // the end of period 0: no quake yet
    ASSERT_NE(w->step(), StepOutcome::Failed);  // the first step of quake 1
    EXPECT_EQ(w->state().omega[0], on ? 0.0 : 2.0);
  }
}

// Local damping of the forces (eq. D7) on a grain oscillating through O in the field
// (m ẍ = −k x, k = m g / R_ast): moving out the restoring force is (1 + α) k x, moving in
// (1 − α) k x, so each swing's amplitude is √((1 − α)/(1 + α)) of the last; without it 1.
TEST(Departures, ForceDampingShrinksEachSwingBySqrtOneMinusOverOnePlusAlpha) {
  auto swings = [](double alpha) {
    SceneDef scene = emptyField();
    scene.field.g = 10.0;
    scene.field.rAst = 10.0;  // ω = 1 rad/s: a swing (half period) is π s
    scene.departure.forceDamping = alpha;
    auto w = testing::made(scenes::loneGrain(scene, 3.0));
    std::vector<double> extremes;
    double last = w->state().vx[0];
    for (int k = 0; k < 14000; ++k) {  // 7 s: two swings
      EXPECT_NE(w->step(), StepOutcome::Failed);
      const double v = w->state().vx[0];
      if ((last < 0.0) != (v < 0.0) && last != 0.0) extremes.push_back(std::abs(w->state().x[0]));
      last = v;
    }
    EXPECT_EQ(extremes.size(), 2u);
    return extremes;
  };
  const std::vector<double> paper = swings(0.0);
  ASSERT_EQ(paper.size(), 2u);
  EXPECT_NEAR(paper[0], 3.0, 1e-5);
  EXPECT_NEAR(paper[1], 3.0, 1e-5);
  const double alpha = 0.2, ratio = std::sqrt((1.0 - alpha) / (1.0 + alpha));
  const std::vector<double> damped = swings(alpha);
  ASSERT_EQ(damped.size(), 2u);
  EXPECT_NEAR(damped[0] / 3.0, ratio, 1e-3);
  EXPECT_NEAR(damped[1] / damped[0], ratio, 1e-3);
}

// J* applied to another quantity (eq. D8): "reference" gives every grain J* m* R*² / 2 (R* = 1 m),
// "grain" (the paper) J* m_i R_i² / 2; J* = ∞ stays frozen under both.
TEST(Departures, InertiaRuleReferenceGivesEveryGrainTheSameInertia) {
  SceneDef scene = scenes::smallPileScene(50);
  scene.grains.inertiaScale = 1e4;
  scene.grains.massScale = 2.0;
  auto paper = testing::made(World::create(scene));
  scene.departure.inertiaRule = "reference";
  auto ref = testing::made(World::create(scene));
  const GrainModel &a = paper->model(), &b = ref->model();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.radius[i], b.radius[i]);
    EXPECT_EQ(a.mass[i], b.mass[i]);
    EXPECT_DOUBLE_EQ(a.inertia[i], 1e4 * 2.0 * std::pow(a.radius[i], 4) / 2.0);
    EXPECT_EQ(b.inertia[i], 1e4 * 2.0 / 2.0);
    EXPECT_EQ(b.invInertia[i], 1.0 / b.inertia[i]);
  }
  scene.grains.inertiaScale = INFINITY;
  auto frozen = testing::made(World::create(scene));
  for (double ij : frozen->model().invInertia) EXPECT_EQ(ij, 0.0);
  scene.departure.inertiaRule = "sphere";
  auto bad = World::create(scene);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("departure.inertia_rule"), std::string::npos);
}

TEST(Departures, EachNewDepartureOnBox2dIsRefusedByName) {
  struct Case {
    const char* key;
    void (*set)(DepartureDef&);
  };
  const Case cases[] = {
      {"departure.tangential_damping", [](DepartureDef& d) { d.tangentialDamping = 1.0; }},
      {"departure.rolling_friction", [](DepartureDef& d) { d.rollingFriction = 0.1; }},
      {"departure.slide_reset", [](DepartureDef& d) { d.slideReset = true; }},
      {"departure.spin_reset", [](DepartureDef& d) { d.spinReset = true; }},
      {"departure.force_damping", [](DepartureDef& d) { d.forceDamping = 0.2; }},
      {"departure.inertia_rule", [](DepartureDef& d) { d.inertiaRule = "reference"; }},
  };
  for (const Case& c : cases) {
    SceneDef scene = emptyField();
    scene.backend = "box2d";
    c.set(scene.departure);
    auto w = scenes::loneGrain(scene, 3.0, 2.0);
    ASSERT_FALSE(w) << c.key;
    EXPECT_NE(w.error().message.find(c.key), std::string::npos) << w.error().message;
  }
}

}  // namespace
}  // namespace rubble::sim
