// Grains out of contact in the central field of paper eq. (1): harmonic motion with period
// 2π√(R_ast/g), and the energy one quake injects (docs/PHYSICS.md).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scenes/two_grains.h"
#include "scenes/piles.h"
#include "sim/central_field.h"
#include "sim/observables.h"
#include "sim/stability.h"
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

// The centre-of-mass mode (docs/PHYSICS.md): g = 2 with the paper's T = 12.5 s, T_S = 1.25 s and
// the reference pile's R_ast = 22.19 m. A lone grain is its own centre of mass, so its motion is
// the mode itself: period 0 turns (x, v) by the circular map C(ω T), each later period applies
// H(ω T_S) (the reversed field, hyperbolic) then C(ω (T − T_S)). The map composed here with 2×2
// matrices must match the integrated grain, and its growth per quake (power iteration) must be
// the multiplier centreOfMassMode() gives, > 1 here: a parametric resonance.
struct Map2 {
  double a, b, c, d;  // [[a, b], [c, d]] acting on (x, v)
  Map2 then(const Map2& next) const {  // next · this
    return {next.a * a + next.b * c, next.a * b + next.b * d, next.c * a + next.d * c,
            next.c * b + next.d * d};
  }
};
Map2 circular(double w, double t) {
  return {std::cos(w * t), std::sin(w * t) / w, -w * std::sin(w * t), std::cos(w * t)};
}
Map2 hyperbolic(double w, double t) {
  return {std::cosh(w * t), std::sinh(w * t) / w, w * std::sinh(w * t), std::cosh(w * t)};
}
SceneDef resonantScene() {
  SceneDef scene;
  scene.field.g = 2.0;
  scene.field.rAst = 22.19;
  return scene;
}

TEST(FieldMotion, TheCentreOfMassModeGrowsByItsMultiplierEveryQuakeAtGTwo) {
  const SceneDef scene = resonantScene();
  const double w = std::sqrt(scene.field.g / scene.field.rAst), T = scene.quake.period,
               ts = scene.quake.duration;
  const Map2 quake = hyperbolic(w, ts).then(circular(w, T - ts));
  const CentreOfMassMode mode = centreOfMassMode(scene, scene.field.rAst);
  ASSERT_TRUE(mode.unstable());
  // growth per quake of the composed map, by power iteration from (1, 0)
  double x = 1.0, v = 0.0, growth = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double nx = quake.a * x + quake.b * v, nv = quake.c * x + quake.d * v;
    const double norm = std::hypot(nx, nv / w), before = std::hypot(x, v / w);
    growth = norm / before;
    x = nx / norm;
    v = nv / norm;
  }
  EXPECT_NEAR(mode.multiplier, growth, 1e-9);
  EXPECT_NEAR(mode.multiplier, 1.333, 0.001);  // the runaway of the lobe search's g = 2 job

  GrainModel m;
  m.add(0.5, false, 1.0, 1.0);
  GrainState start;
  start.resize(1);
  start.x[0] = 1e-3;
  auto world = testing::makeWorld(scene, m, start);
  constexpr int kQuakes = 20;
  while (world->period() < kQuakes || world->stepInPeriod() < world->stepsPerPeriod())
    ASSERT_NE(world->step(), StepOutcome::Failed);
  Map2 all = circular(w, T);
  for (int k = 0; k < kQuakes; ++k) all = all.then(quake);
  const double expected = all.a * 1e-3;
  EXPECT_GT(std::abs(expected), 0.01);  // x grown more than tenfold (v more)
  EXPECT_NEAR(world->state().x[0], expected, 1e-4 * std::abs(expected));
}

// field.centre = "com" removes that mode at every period start: a pile started 1 mm off O stays
// on O to rounding, while the same pile in the field toward O runs away as the mode predicts
// (the contacts cancel in the sum, so its centre of mass follows the lone grain's map).
TEST(FieldMotion, TheFieldTowardTheCentreOfMassKeepsThePileOnO) {
  SceneDef scene = scenes::smallPileScene(100);
  scene.field.g = 2.0;
  scene.field.rAst = 22.19;
  scene.quake.period = 12.5;
  scene.quake.duration = 1.25;
  auto offsetAfter = [&](const std::string& centre, int quakes) {
    SceneDef s = scene;
    s.field.centre = centre;
    auto world = testing::makeWorld(s);
    WorldState moved = world->save();
    for (double& x : moved.grains.x) x += 1e-3;  // the centre of mass 1 mm off O, at rest
    EXPECT_TRUE(world->restore(moved));
    world->stateChanged();
    double worst = 0.0;
    while (world->period() < quakes || world->stepInPeriod() < world->stepsPerPeriod()) {
      if (world->step() == StepOutcome::Failed) return -1.0;
      if (world->stepInPeriod() == world->stepsPerPeriod() && world->period() >= 1)
        worst = std::max(worst, centreOfMass(world->model(), world->state()).offset());
    }
    return centre == "com" ? worst : centreOfMass(world->model(), world->state()).offset();
  };
  EXPECT_LT(offsetAfter("com", 12), 1e-12);
  const double w = std::sqrt(scene.field.g / scene.field.rAst);
  Map2 all = circular(w, scene.quake.period);
  const Map2 quake = hyperbolic(w, scene.quake.duration)
                         .then(circular(w, scene.quake.period - scene.quake.duration));
  for (int k = 0; k < 12; ++k) all = all.then(quake);
  const double expected = std::abs(all.a * 1e-3);
  EXPECT_NEAR(offsetAfter("origin", 12), expected, 1e-3 * expected);
}

}  // namespace
}  // namespace rubble::sim
