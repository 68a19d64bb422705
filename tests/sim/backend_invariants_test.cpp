// Invariants every backend must keep: the same test bodies run over `soft` and `box2d`. A backend
// that is not built has no instance of these tests (it is compiled out, not skipped).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scenes/piles.h"
#include "scenes/two_grains.h"
#include "sim/backend.h"
#include "sim/contact_restitution.h"
#include "sim/observables.h"
#include "sim/world.h"
#include "test_worlds.h"

namespace rubble::sim {
namespace {

class BackendInvariants : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    const BackendInfo* info = findBackend(GetParam());
    ASSERT_NE(info, nullptr);
    ASSERT_NE(info->create, nullptr) << GetParam();
  }
  SceneDef scene() const {
    SceneDef s;
    s.backend = GetParam();
    return s;
  }
  // scenes::smallPileScene(100): small enough for a test, large enough to form a pile with a
  // core; with the paper's periods, so that the pile comes to rest within each.
  SceneDef pile() const {
    SceneDef s = scenes::smallPileScene(100, GetParam());
    s.quake = QuakeDef{};
    return s;
  }
};

double outerRadius(const GrainModel& m, const GrainState& s) {
  double r = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i)
    r = std::max(r, std::hypot(s.x[i], s.y[i]) + m.radius[i]);
  return r;
}

// Area-weighted mean distance to O, <r_all> of paper eq. 3; 2/3 R for a uniform disk of radius R.
double meanRadius(const GrainModel& m, const GrainState& s) {
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double w = m.radius[i] * m.radius[i];
    num += w * std::hypot(s.x[i], s.y[i]);
    den += w;
  }
  return num / den;
}

// Steps to the end of the current period; fails the test on a health failure.
void stepToPeriodEnd(World& w, const std::function<void()>& eachStep = {}) {
  for (;;) {
    const StepOutcome r = w.step();
    ASSERT_NE(r, StepOutcome::Failed) << w.failure();
    if (eachStep) eachStep();
    if (r == StepOutcome::PeriodEnd) return;
  }
}

TEST_P(BackendInvariants, PileCollapsesAndComesToRestUnderTheField) {
  auto w = testing::makeWorld(pile());
  ASSERT_TRUE(w);
  const double rAst = w->rAst();
  // The rings are loose (<r> ≈ 0.95 R_ast, outer edge ≈ 1.5 R_ast); a collapsed pile is a disk
  // of radius ≈ R_ast, <r> ≈ 2/3 R_ast.
  ASSERT_GT(meanRadius(w->model(), w->state()), 0.85 * rAst);
  for (int period = 0; period < 3; ++period) {  // the collapse and two quakes
    double peak = 0.0;
    stepToPeriodEnd(*w, [&] { peak = std::max(peak, kineticEnergy(w->model(), w->state())); });
    if (HasFatalFailure()) return;
    const GrainState& s = w->state();
    EXPECT_LT(meanRadius(w->model(), s), 0.7 * rAst) << "period " << period;
    EXPECT_LT(outerRadius(w->model(), s), 1.2 * rAst) << "period " << period;
    // At rest by the period end: the kinetic energy of the collapse or quake is gone (a few
    // rattlers may still roll), and the grains hold each other (2D frictional coordination
    // is about 3, so well over n contacts).
    EXPECT_LT(kineticEnergy(w->model(), s), 3e-3 * peak)
        << "period " << period << ", peak " << peak;
    EXPECT_GT(w->backend().totals().contacts, static_cast<std::int64_t>(w->model().size()))
        << "period " << period;
  }
}

TEST_P(BackendInvariants, NoGrainEscapesAndTheCentreOfMassStaysAtO) {
  auto w = testing::makeWorld(pile());
  ASSERT_TRUE(w);
  const double rAst = w->rAst();
  double maxR = 0.0, maxOffset = 0.0;
  auto watch = [&] {
    const GrainState& s = w->state();
    maxOffset = std::max(maxOffset, centreOfMass(w->model(), s).offset());
    if (w->period() == 0) return;  // the loose rings reach 1.5 R_ast before they collapse
    for (std::size_t i = 0; i < s.size(); ++i) maxR = std::max(maxR, std::hypot(s.x[i], s.y[i]));
  };
  for (int period = 0; period < 3; ++period) stepToPeriodEnd(*w, watch);  // collapse, 2 quakes
  if (HasFatalFailure()) return;
  // A quake of T_S = 1.25 s lifts a grain at rest at R_ast to cosh(T_S √(g/R_ast)) R_ast
  // ≈ 1.12 R_ast here; flung surface grains reach ≈ 1.3 R_ast and fall back. In a linear field
  // everything falls back unless the pile blows apart, which 1.5 R_ast detects.
  EXPECT_LT(maxR, 1.5 * rAst);
  // Internal forces cancel pairwise, and M r_cm'' = c M r_cm from r_cm(0) = 0 keeps r_cm = 0:
  // any offset is rounding (about 1e-14 R_ast in double for soft, 1e-7 in float for Box2D).
  EXPECT_LT(maxOffset, 1e-5 * rAst);
}

TEST_P(BackendInvariants, WithoutFrictionThereIsNoTangentialForce) {
  SceneDef s = pile();
  s.contact.mu = 0.0;
  auto w = testing::makeWorld(s);
  ASSERT_TRUE(w);
  std::vector<ContactSample> samples;
  std::size_t seen = 0;
  double maxFt = 0.0, maxOmega = 0.0;
  stepToPeriodEnd(*w, [&] {
    if (w->stepInPeriod() % 50 != 0) return;
    w->backend().contacts(w->model(), w->state(), samples);
    seen += samples.size();
    for (const ContactSample& c : samples) maxFt = std::max(maxFt, c.ft);
    for (double om : w->state().omega) maxOmega = std::max(maxOmega, std::abs(om));
  });
  EXPECT_GT(seen, 0u);
  EXPECT_EQ(maxFt, 0.0);
  // No tangential force means no torque: the grains never spin (float rounding of the lever arm
  // in Box2D allows a trace).
  EXPECT_LT(maxOmega, 1e-4);
}

// Every backend bounces two grains as the contact law says, to 10 %. The soft backend's e at the
// paper's dt depends on where the contact starts within a step (±6 % for two R = 0.5 grains:
// the first overlap jumps to up to v0 dt ≈ 14 % of the peak overlap); Box2D takes the mapped e
// exactly (Box2dBackendTest checks 2 %). A Box2D restitution threshold above 0.5 m/s, or the
// default max() mixing of zero fixture restitutions, would give e = 0 and fail here.
TEST_P(BackendInvariants, TwoGrainRestitutionFollowsTheContactLaw) {
  const double pairs[][2] = {{0.5, 0.5}, {1.0, 1.0}, {0.4, 1.2}};
  for (const auto& p : pairs)
    for (bool attractive : {false, true}) {
      const double expected =
          linearContact(1e4, 30.0, effectiveMass(p[0] * p[0], p[1] * p[1]), attractive).restitution;
      SceneDef s = scene();
      s.contact.attractiveDashpot = attractive;
      EXPECT_NEAR(testing::rebound(s, {.ri = p[0], .rj = p[1]}).restitution, expected,
                  0.1 * expected)
          << "R " << p[0] << ", " << p[1] << (attractive ? " attractive" : "");
    }
}

// Every backend this build has (a backend that is not built has no tests, rather than skipped
// ones).
std::vector<const char*> builtBackends() {
  std::vector<const char*> names;
  for (const BackendInfo& b : backendTable())
    if (b.create) names.push_back(b.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Backends, BackendInvariants, ::testing::ValuesIn(builtBackends()),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           return std::string(p.param);
                         });

// The table always lists box2d; without Box2D asking for it is a clear error, not a crash.
TEST(BackendTable, Box2dIsListedAndEitherBuildsOrSaysWhy) {
  const BackendInfo* info = findBackend("box2d");
  ASSERT_NE(info, nullptr);
  SceneDef s;
  s.backend = "box2d";
  auto b = createBackend(s);
  if (info->create) {
    ASSERT_TRUE(b) << b.error().message;
    EXPECT_EQ((*b)->name(), "box2d");
  } else {
    ASSERT_FALSE(b);
    EXPECT_NE(b.error().message.find("built without Box2D"), std::string::npos)
        << b.error().message;
  }
}

}  // namespace
}  // namespace rubble::sim
