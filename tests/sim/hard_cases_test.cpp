// Hard cases (ctest label "hard"): each asserts a bound that can fail. Piles of 300 grains keep
// them quick; the physics is the paper's. Bounds and why they are what they are: docs/STABILITY.md.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/observables.h"
#include "sim/placement.h"
#include "sim/analysis/series.h"
#include "sim/stability.h"
#include "test_worlds.h"

namespace rubble::sim {
namespace {

SceneDef pile300() {
  SceneDef s;
  s.grains.nLarge = 60;
  s.grains.nSmall = 240;
  s.contact.mu = 0.5;
  s.grains.inertiaScale = 1.0;
  return s;
}

struct Outcome {
  bool failed = false;
  std::string failure;
  std::vector<SeriesRow> rows;
  double maxOverlap = 0.0;  // over every period
  double maxRadius = 0.0;   // largest |r| seen (sampled every 50 steps) [m]
};

Outcome runQuakes(World& w, int quakes) {
  Outcome o;
  GrainState previous = w.state();
  while (static_cast<int>(o.rows.size()) <= quakes) {
    const StepOutcome r = w.step();
    if (r == StepOutcome::Failed) {
      o.failed = true;
      o.failure = w.failure();
      return o;
    }
    if (w.stepsTaken() % 50 == 0)
      for (std::size_t i = 0; i < w.state().size(); ++i)
        o.maxRadius = std::max(o.maxRadius, std::hypot(w.state().x[i], w.state().y[i]));
    if (r != StepOutcome::PeriodEnd) continue;
    o.rows.push_back(observePeriodEnd(w, o.rows.empty() ? nullptr : &previous));
    previous = w.state();
    o.maxOverlap = std::max(o.maxOverlap, o.rows.back().maxOverlap);
  }
  return o;
}

// Energy one quake gives a pile at rest: Σ m (g/R_ast) r² sinh²(T_S √(g/R_ast)) (docs/PHYSICS.md).
double quakeEnergy(const World& w) {
  double sum = 0.0;
  for (std::size_t i = 0; i < w.model().size(); ++i)
    sum += w.model().mass[i] * (w.state().x[i] * w.state().x[i] + w.state().y[i] * w.state().y[i]);
  const double om = std::sqrt(w.scene().field.g / w.rAst());
  return sum * om * om * std::pow(std::sinh(w.scene().quake.duration * om), 2);
}

TEST(HardCases, SmallInertiaAtPaperDtIsRefused) {
  SceneDef s = pile300();
  s.grains.inertiaScale = 0.01;
  auto w = testing::makeWorld(s);
  const StabilityReport r = analyzeStability(s, w->model(), w->rAst());
  EXPECT_TRUE(r.pastLimit) << r.verdict();
  EXPECT_NE(r.modes[r.limiting].name.find("rotation"), std::string::npos) << r.verdict();
  EXPECT_NE(r.verdict().find("largest stable dt"), std::string::npos);
}

TEST(HardCases, SmallInertiaBelowItsLimitStaysBoundedOver20Quakes) {
  SceneDef s = pile300();
  s.grains.inertiaScale = 0.01;
  auto probe = testing::makeWorld(s);
  const StabilityReport r = analyzeStability(s, probe->model(), probe->rAst());
  s.dt = 0.9 * r.modes[r.limiting].dtLimit;
  auto w = testing::makeWorld(s);
  const Outcome o = runQuakes(*w, 20);
  ASSERT_FALSE(o.failed) << o.failure;
  const double injected = quakeEnergy(*w);
  for (const SeriesRow& row : o.rows) EXPECT_LT(row.kinetic, 0.05 * injected) << row.quake;
  EXPECT_LT(o.maxOverlap, 0.1);
}

TEST(HardCases, LargeAndFrozenInertia) {
  for (double js : {1e4, static_cast<double>(INFINITY)}) {
    SceneDef s = pile300();
    s.grains.inertiaScale = js;
    auto w = testing::makeWorld(s);
    const GrainState start = w->state();
    const Outcome o = runQuakes(*w, 5);
    ASSERT_FALSE(o.failed) << js << ": " << o.failure;
    EXPECT_LT(o.maxOverlap, 0.1) << js;
    EXPECT_LT(o.rows.back().comOffset, 1e-9) << js;
    if (std::isinf(js)) {
      for (std::size_t i = 0; i < start.size(); ++i) {
        ASSERT_EQ(w->state().omega[i], 0.0);
        ASSERT_EQ(w->state().angle[i], start.angle[i]);
      }
    }
  }
}

TEST(HardCases, FrictionlessAndVeryFrictional) {
  SceneDef s = pile300();
  s.contact.mu = 0.0;
  auto w0 = testing::makeWorld(s);
  const Outcome o0 = runQuakes(*w0, 3);
  ASSERT_FALSE(o0.failed) << o0.failure;
  for (const SeriesRow& row : o0.rows) EXPECT_EQ(row.slidingFraction, 1.0);  // every contact slides
  s.contact.mu = 2.0;
  auto w2 = testing::makeWorld(s);
  const Outcome o2 = runQuakes(*w2, 3);
  ASSERT_FALSE(o2.failed) << o2.failure;
  EXPECT_LT(o2.rows.back().slidingFraction, 0.2);
  EXPECT_LT(o2.maxOverlap, 0.1);
}

TEST(HardCases, StrongQuakeCollapsesWithoutExcessOverlap) {
  SceneDef s = pile300();
  s.quake.duration = 2.5;  // T_S √g = 2.5
  auto w = testing::makeWorld(s);
  const Outcome o = runQuakes(*w, 3);
  ASSERT_FALSE(o.failed) << o.failure;
  // The grains fly out (r grows like cosh(T_S √(g/R_ast)) ≈ 1.8 over the quake) and fall back
  // hard; the overlap of the hardest impact stays under 15 % of the smaller radius.
  EXPECT_LT(o.maxOverlap, 0.15);
  EXPECT_GT(o.maxRadius, 1.3 * w->rAst());  // they really flew out
  EXPECT_LT(o.maxRadius, 3.0 * w->rAst());  // and came back
}

TEST(HardCases, WeakAndStrongGravity) {
  for (double g : {0.5, 2.0}) {
    SceneDef s = pile300();
    s.field.g = g;
    auto w = testing::makeWorld(s);
    const Outcome o = runQuakes(*w, 3);
    ASSERT_FALSE(o.failed) << g << ": " << o.failure;
    EXPECT_LT(o.maxOverlap, 0.1) << g;
    EXPECT_LT(o.maxRadius, 2.0 * w->rAst()) << g;  // nothing escapes
  }
}

TEST(HardCases, InitialOverlapsOf30PercentRelax) {
  SceneDef s = pile300();
  s.init.gap = 0.0;
  s.health.maxOverlap = 0.35;
  s.quake.duration = 0.0;  // relaxation only
  const GrainModel m = drawGrains(s);
  GrainState st = placeOnRings(s, m);
  // Shrink the rings until the worst overlap is 30 % of the smaller radius.
  auto worst = [&](const GrainState& g) {
    double w = 0.0;
    for (std::size_t i = 0; i < m.size(); ++i)
      for (std::size_t j = i + 1; j < m.size(); ++j) {
        const double d = std::hypot(g.x[j] - g.x[i], g.y[j] - g.y[i]);
        w = std::max(w, (m.radius[i] + m.radius[j] - d) / std::min(m.radius[i], m.radius[j]));
      }
    return w;
  };
  double lo = 0.5, hi = 1.0;
  GrainState squeezed = st;
  for (int it = 0; it < 40; ++it) {
    const double f = 0.5 * (lo + hi);
    for (std::size_t i = 0; i < m.size(); ++i) {
      squeezed.x[i] = f * st.x[i];
      squeezed.y[i] = f * st.y[i];
    }
    (worst(squeezed) > 0.3 ? lo : hi) = f;
  }
  for (std::size_t i = 0; i < m.size(); ++i) {
    squeezed.x[i] = hi * st.x[i];
    squeezed.y[i] = hi * st.y[i];
  }
  ASSERT_NEAR(worst(squeezed), 0.3, 0.01);
  auto w = testing::makeWorld(s, m, squeezed);
  const RelaxReport rel = w->relaxInitialOverlaps();
  EXPECT_NEAR(rel.initialOverlap, 0.3, 0.01);
  EXPECT_LE(rel.finalOverlap, s.init.relaxOverlap);
  const Outcome o = runQuakes(*w, 2);  // three periods of 12.5 s
  ASSERT_FALSE(o.failed) << o.failure;
  EXPECT_LT(worst(w->state()), 0.05);       // relaxed
  EXPECT_LT(o.maxRadius, 1.5 * w->rAst());  // no explosion: nothing thrown out
  EXPECT_LT(o.rows.back().kinetic, 1.0);    // and at rest
}

TEST(HardCases, DtAt90PercentOfTheLimitIsStableAnd110IsRefused) {
  SceneDef s = pile300();
  auto probe = testing::makeWorld(s);
  const StabilityReport r = analyzeStability(s, probe->model(), probe->rAst());
  const double limit = r.modes[r.limiting].dtLimit;
  SceneDef fast = s;
  fast.dt = 1.1 * limit;
  EXPECT_TRUE(analyzeStability(fast, probe->model(), probe->rAst()).pastLimit);
  SceneDef edge = s;
  edge.dt = 0.9 * limit;
  const StabilityReport re = analyzeStability(edge, probe->model(), probe->rAst());
  EXPECT_FALSE(re.pastLimit);
  EXPECT_TRUE(re.closeToLimit);  // and warned
  auto w = testing::makeWorld(edge);
  for (int k = 0; k < 10000; ++k) ASSERT_NE(w->step(), StepOutcome::Failed) << w->failure();
  EXPECT_LT(w->backend().totals().maxOverlapRatio, 0.1);
}

TEST(HardCases, GrainFarOutsideThePile) {
  SceneDef s = pile300();
  const GrainModel m0 = drawGrains(s);
  GrainState st = placeOnRings(s, m0);
  auto probe = testing::makeWorld(s, m0, st);
  const double rAst = probe->rAst();
  GrainModel m = m0;
  m.add(0.5, false, 1.0, 1.0);
  for (auto* v : {&st.x, &st.y, &st.vx, &st.vy, &st.angle, &st.omega, &st.fx, &st.fy, &st.torque})
    v->push_back(0.0);
  st.x.back() = 50.0 * rAst;
  s.field.rAst = rAst;  // the far grain must not change R_ast
  auto w = testing::makeWorld(s, m, st);
  const double om = std::sqrt(s.field.g / rAst);
  while (w->time() < 2.0) ASSERT_NE(w->step(), StepOutcome::Failed) << w->failure();
  // Out of contact it moves harmonically, unaffected by the pile or the neighbour search.
  EXPECT_NEAR(w->state().x.back(), 50.0 * rAst * std::cos(om * w->time()), 1e-6 * 50.0 * rAst);
  // It then hits the pile at ~50 R_ast ω ≈ 170 m/s, an impact no soft contact of this k_n can
  // hold (overlap v √(m_eff/k_n) ≈ 0.6 m): the health check must stop the run and say so.
  const Outcome o = runQuakes(*w, 1);
  ASSERT_TRUE(o.failed);
  EXPECT_NE(o.failure.find("overlap"), std::string::npos) << o.failure;
  EXPECT_NE(o.failure.find(std::to_string(m.size() - 1)), std::string::npos) << o.failure;
}

}  // namespace
}  // namespace rubble::sim
