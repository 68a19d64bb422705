// The energy ledger (sim/analysis/energy_ledger.h) on a dense frictional pile with rotation:
// without a quake the energy E plus what the contact laws dissipated stays at E(start) within the
// bound derived in docs/ENERGY_LEDGER.md, (ω dt)²/4 × (moving energy + dissipation) plus the
// Verlet offsets; E itself never rises by more than that bound; the bound and the error are second
// order (halving dt divides the error by more than 2^1.5). A ledger that missed sliding or the
// dashpot would miss far more than the bound: the test checks that both flows exceed it 20-fold.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../test_worlds.h"
#include "scenes/piles.h"
#include "sim/analysis/energy_ledger.h"
#include "sim/random.h"

namespace rubble::sim {
namespace {

struct LedgerRun {
  double worstClosure = 0.0;  // max over steps of |closure|
  double worstRatio = 0.0;    // max over steps of |closure| / bound
  double worstRise = 0.0;     // max over steps of E(t) - min_{s<=t} E(s), in units of the bound
  double normal = 0.0, sliding = 0.0, bound = 0.0;
  double springMismatch = 0.0;  // |ledger springs - Backend::contactEnergy| / springs, worst
  std::int64_t slidingContacts = 0;
};

// n grains settled for one period at the paper's dt, then stirred (random velocities ~0.3 m/s and
// spins of the same contact speed, scaled so J* changes the spin, not its energy) and followed
// for `seconds` at dt with the ledger booking every step.
LedgerRun runLedger(double inertiaScale, double dt, double seconds, double quakeDuration = 0.0) {
  SceneDef scene;
  scene.grains.nLarge = 60;
  scene.grains.nSmall = 240;
  scene.grains.inertiaScale = inertiaScale;
  scene.contact.mu = 0.5;
  scene.quake.period = 5.0;
  scene.quake.duration = 0.0;
  auto settled = testing::made(scenes::settledPile(scene));
  if (!settled) return {};
  GrainState s = settled->state();
  Rng rng(7);
  const double spin = std::isinf(inertiaScale) ? 0.0 : 1.0 / std::sqrt(inertiaScale);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vx[i] += rng.uniform(-0.3, 0.3);
    s.vy[i] += rng.uniform(-0.3, 0.3);
    s.omega[i] += spin * rng.uniform(-1.0, 1.0);
  }
  SceneDef run = scene;
  run.dt = dt;
  run.quake.period = 2.0 * seconds;  // one quake at most, at t = 2 s if any
  run.quake.duration = quakeDuration;
  if (quakeDuration > 0.0) run.quake.period = 2.0;
  auto w = testing::makeWorld(run, settled->model(), s);
  EnergyLedger ledger(*w);
  LedgerRun out;
  double lowest = ledger.start().total();
  const auto steps = static_cast<std::int64_t>(std::lround(seconds / w->dt()));
  for (std::int64_t k = 0; k < steps; ++k) {
    EXPECT_NE(w->step(), StepOutcome::Failed) << w->failure();
    ledger.record(*w);
    const double bound = ledger.bound();
    out.worstClosure = std::max(out.worstClosure, std::abs(ledger.closure()));
    out.worstRatio = std::max(out.worstRatio, std::abs(ledger.closure()) / bound);
    const double e = ledger.now().total() - ledger.flows().quake;
    out.worstRise = std::max(out.worstRise, (e - lowest) / bound);
    lowest = std::min(lowest, e);
    out.slidingContacts += ledger.spin().sliding;
    if (k % 97 == 0) {
      const double springs = ledger.now().normalSpring + ledger.now().tangentialSpring;
      const double backend = w->backend().contactEnergy(w->model(), w->state());
      if (springs > 0.0)
        out.springMismatch = std::max(out.springMismatch, std::abs(springs - backend) / springs);
    }
  }
  out.normal = ledger.flows().normal;
  out.sliding = ledger.flows().sliding;
  out.bound = ledger.bound();
  return out;
}

class EnergyLedgerTest : public ::testing::TestWithParam<double> {};

TEST_P(EnergyLedgerTest, DensePileClosesWithinItsSecondOrderBound) {
  const double inertiaScale = GetParam();
  const LedgerRun coarse = runLedger(inertiaScale, 5e-4, 2.0);
  const LedgerRun fine = runLedger(inertiaScale, 2.5e-4, 2.0);
  for (const LedgerRun* r : {&coarse, &fine}) {
    EXPECT_LE(r->worstRatio, 1.0) << "closure " << r->worstClosure << " J";
    EXPECT_LE(r->worstRise, 1.0);
    // The flows are large against the bound, so a ledger without either would fail above.
    EXPECT_GT(r->sliding, 20.0 * r->bound) << "sliding " << r->sliding << " bound " << r->bound;
    EXPECT_GT(r->normal, 20.0 * r->bound) << "normal " << r->normal << " bound " << r->bound;
    EXPECT_GT(r->slidingContacts, 0);
    // The ledger's pairs are the backend's: its springs hold what contactEnergy() says.
    EXPECT_LT(r->springMismatch, 1e-9);
  }
  // Second order: half the step, under 1/2^1.5 of the error (1/4 expected).
  EXPECT_LT(fine.worstClosure, coarse.worstClosure / std::pow(2.0, 1.5))
      << "coarse " << coarse.worstClosure << " fine " << fine.worstClosure;
}

INSTANTIATE_TEST_SUITE_P(InertiaScales, EnergyLedgerTest, ::testing::Values(1.0, 1e4, HUGE_VAL),
                         [](const ::testing::TestParamInfo<double>& p) {
                           return std::isinf(p.param) ? std::string("Jinf")
                                                      : "J" + std::to_string(int(p.param));
                         });

TEST(EnergyLedger, ClosesThroughAQuake) {
  // A quake at t = 2 s switches the field twice; the ledger books the switches as work done on
  // the pile, and the closure stays within the bound across them.
  const LedgerRun r = runLedger(1e4, 5e-4, 4.0, 0.5);
  EXPECT_LE(r.worstRatio, 1.0) << "closure " << r.worstClosure << " J";
}

TEST(EnergyLedger, QuakeWorkOnGrainsAtRestIsTheFieldsPrediction) {
  // Grains at rest out of contact at the start of quake 1 gain m ω² r0² sinh²(ω T_S),
  // ω = √(g/R_ast) (docs/PHYSICS.md); the ledger's quake flow must say so.
  SceneDef scene;
  scene.field.rAst = 22.0;
  GrainModel m;
  GrainState start;
  start.resize(6);
  for (int i = 0; i < 6; ++i) {
    m.add(0.5 + 0.1 * i, i % 2 == 0, 1.0, 1.0);
    start.x[i] = (4.0 + 2.5 * i) * std::cos(0.9 * i);
    start.y[i] = (4.0 + 2.5 * i) * std::sin(0.9 * i);
  }
  auto w = testing::makeWorld(scene, m, start);
  w->setClock(1, 0, 0);  // t = T: quake 1 begins with the next step
  w->stateChanged();
  EnergyLedger ledger(*w);
  const double omega = std::sqrt(scene.field.g / scene.field.rAst);
  double sumMr2 = 0.0;
  for (int i = 0; i < 6; ++i)
    sumMr2 += m.mass[i] * (start.x[i] * start.x[i] + start.y[i] * start.y[i]);
  // At the edge the World's field sample, s averaged over [T - dt/2, T + dt/2], is 0: the ledger
  // starts with no field energy, so its quake flow also holds the half switch from the normal
  // field's ω² Σ m r²/2 to 0. A world started at the edge also lacks the half window [T, T + dt/2]
  // of outward push, so the grains enter the quake as if with v0 = -ω² r0 dt/2; with
  // r = r0 cosh ωt + (v0/ω) sinh ωt the gain becomes m ω² r0² (sinh² - ω dt sinh cosh) + O(dt²).
  EXPECT_EQ(ledger.start().field, 0.0);
  const double x = omega * scene.quake.duration, wdt = omega * w->dt();
  const double expected = sumMr2 * omega * omega *
                          (std::sinh(x) * std::sinh(x) - wdt * std::sinh(x) * std::cosh(x) + 0.5);
  while (w->time() < scene.quake.period + 2.0) {
    w->step();
    ledger.record(*w);
  }
  // What remains is O((ω dt)²) ≈ 1e-8.
  EXPECT_NEAR(ledger.flows().quake, expected, 1e-6 * expected);
  // Without contacts the closure is Verlet's kinetic offset alone, to rounding.
  EXPECT_NEAR(ledger.closure(), ledger.verletOffset() - ledger.verletOffsetStart(),
              1e-12 * expected);
}

TEST(EnergyLedger, GearingTellsMeshedFromCoRotatingNeighbours) {
  // Two touching grains, R = 0.5 and 1: meshed gears (ω_i R_i = -ω_j R_j) make no slip, spins of
  // one sense make the sum of both surface speeds.
  auto gearing = [](double wi, double wj) {
    GrainModel m;
    m.add(0.5, false, 1.0, 1.0);
    m.add(1.0, true, 1.0, 1.0);
    GrainState s;
    s.resize(2);
    s.x[1] = 1.49;  // overlap 0.01
    s.omega[0] = wi;
    s.omega[1] = wj;
    auto w = testing::makeWorld(testing::contactOnlyScene(), m, s);
    return EnergyLedger(*w).spin().gearing();
  };
  EXPECT_NEAR(gearing(0.2, -0.1), 0.0, 1e-12);
  EXPECT_NEAR(gearing(0.2, 0.1), 2.0, 1e-12);
  EXPECT_NEAR(gearing(0.2, 0.0), 1.0, 1e-12);
}

}  // namespace
}  // namespace rubble::sim
