// Grains out of contact in the central field of paper eq. (1): harmonic motion with period
// 2π√(R_ast/g), and the energy one quake injects (docs/PHYSICS.md).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scenes/two_grains.h"
#include "sim/central_field.h"
#include "test_worlds.h"

namespace rubble::sim {
namespace {

TEST(FieldMotion, LoneGrainKeepsHarmonicPeriod) {
  SceneDef scene;
  scene.field.g = 1.0;
  scene.field.rAst = 20.0;
  auto w = testing::made(scenes::loneGrain(scene, 15.0));
  const double period = 2.0 * std::numbers::pi * std::sqrt(20.0 / 1.0);
  // Upward zero crossings of x located by linear interpolation; 10 periods ≈ 281 s.
  std::vector<double> crossings;
  double prevX = w->state().x[0], prevT = 0.0;
  while (crossings.size() < 11) {
    w->step();
    const double x = w->state().x[0], t = w->time();
    if (prevX < 0.0 && x >= 0.0) crossings.push_back(prevT + (t - prevT) * -prevX / (x - prevX));
    prevX = x;
    prevT = t;
  }
  const double measured = (crossings.back() - crossings.front()) / 10.0;
  EXPECT_NEAR(measured, period, 1e-4 * period);
}

// Grains at rest, far apart, at the start of quake 1. During the quake r = r0 cosh ωt,
// v = r0 ω sinh ωt (ω = √(g/R_ast)); back in the normal field the energy ½ m v² + ½ m ω² r² has
// grown by ΔE = Σ m_i ω² r_i² sinh²(ω T_S) — for a uniform disk (Σ m r² = M R²/2) that is
// ½ M g R_ast sinh², not the 3/2 the paper prints.
TEST(FieldMotion, QuakeInjectsTheEnergyTheFieldPredicts) {
  SceneDef scene;
  scene.field.g = 1.0;
  scene.field.rAst = 22.0;
  GrainModel m;
  GrainState start;
  start.resize(8);
  for (int i = 0; i < 8; ++i) {
    m.add(0.5 + 0.1 * i, i % 2 == 0, 1.0, 1.0);
    const double r = 4.0 + 2.5 * i, th = 0.8 * i;
    start.x[i] = r * std::cos(th);
    start.y[i] = r * std::sin(th);
  }
  auto w = testing::makeWorld(scene, m, start);
  w->setClock(1, 0, 0);  // t = T: quake 1 begins now
  w->stateChanged();
  const double omega2 = scene.field.g / scene.field.rAst;
  double sumMr2 = 0.0;
  for (int i = 0; i < 8; ++i)
    sumMr2 += m.mass[i] * (start.x[i] * start.x[i] + start.y[i] * start.y[i]);
  const double sinh2 = std::pow(std::sinh(scene.quake.duration * std::sqrt(omega2)), 2);
  const double expected = sumMr2 * omega2 * sinh2;
  auto energy = [&] {  // in the normal field: kinetic + ½ ω² Σ m r²
    const Energies e = w->energies();
    return e.kinetic() + e.field;
  };
  const double before = 0.5 * omega2 * sumMr2;
  while (w->time() < scene.quake.period + scene.quake.duration + 2.0) w->step();
  EXPECT_EQ(w->backend().totals().contactSteps, 0);  // out of contact throughout
  EXPECT_NEAR(energy() - before, expected, 0.01 * expected);
}

// init.collapse_damping: a drag -β m v during the initial collapse only. A lone grain in the field
// is then a damped oscillator, x'' + β x' + ω² x = 0, whose amplitude decays as exp(-β t/2)
// (β << ω); once period 0 is over it oscillates undamped again.
TEST(FieldMotion, CollapseDampingActsInPeriodZeroOnly) {
  SceneDef scene;
  scene.field.g = 1.0;
  scene.field.rAst = 1.0;  // ω = 1 /s: about two oscillations in a period of 12.5 s
  scene.quake.duration = 0.0;
  scene.init.collapseDamping = 0.05;
  auto w = testing::made(scenes::loneGrain(scene, 10.0));
  ASSERT_TRUE(w);
  auto energy = [&] {  // ½ v² + ½ ω² x² per unit mass
    const GrainState& s = w->state();
    return 0.5 * (s.vx[0] * s.vx[0] + s.x[0] * s.x[0]);
  };
  const double e0 = energy();
  while (w->step() != StepOutcome::PeriodEnd) {
  }
  const double e1 = energy();
  // Energy ∝ amplitude² decays as exp(-β t), to O(β/ω) over a fraction of an oscillation.
  EXPECT_NEAR(e1 / e0, std::exp(-0.05 * 12.5), 0.05 * std::exp(-0.05 * 12.5));
  while (w->step() != StepOutcome::PeriodEnd) {
  }
  EXPECT_NEAR(energy(), e1, 1e-6 * e1);  // no drag after the collapse
}

}  // namespace
}  // namespace rubble::sim
