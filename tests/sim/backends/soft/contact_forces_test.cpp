// The soft backend's pair loop on one pair, against forces, torques and bookkeeping worked out by
// hand: two R = 0.5 grains on the x axis (n = +x, t̂ = +y), k_n = 1e4 N/m, γ = 30 kg/s,
// k_t = 2000 N/m, μ = 0.5.

#include "sim/backends/soft/contact_forces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace rubble::sim::soft {
namespace {

struct OnePair {
  ContactParams p{1e4, 30.0, 2000.0, 0.5};
  std::vector<double> x{0.0, 0.99}, y{0.0, 0.0};  // δ = 0.01 m
  std::vector<double> vx{0.0, 0.0}, vy{0.0, 0.0}, w{0.0, 0.0};
  std::vector<double> vpx{0.5, 0.0}, vpy{0.0, 0.0};  // closing at v_n = 0.5 m/s
  std::vector<double> r{0.5, 0.5}, invR{2.0, 2.0};
  std::vector<double> fx{0.0, 0.0}, fy{0.0, 0.0}, tq{0.0, 0.0};
  std::uint32_t first = 0, second = 1;
  double xi = 0.0;
  std::uint8_t touching = 1;  // an established contact unless a test says otherwise
  ContactTotals totals;

  void run(bool attractive, bool rotation, double dt, Isa isa = Isa::kSse2) {
    const double rsum = r[0] + r[1], invRmax = std::max(invR[0], invR[1]);
    const PairArrays pairs{1, &first, &second, &xi, &touching, &rsum, &invRmax};
    const std::vector<double> wr{w[0] * r[0], w[1] * r[1]};  // ω R, as the opening sweep gives
    const GrainArrays g{x.data(),   y.data(), vx.data(), vy.data(), wr.data(), vpx.data(),
                        vpy.data(), r.data(), fx.data(), fy.data(), tq.data()};
    PairPart all;  // one part: both grains, the one pair, nothing incoming
    all.grainEnd = 2;
    all.pairEnd = 1;
    ContactScratch scratch;
    scratch.reserve(1);
    contactKernel(attractive, rotation, true, isa)(p, pairs, all, g, dt, totals, scratch);
  }
};

constexpr double kTol = 1e-9;

TEST(ContactForces, EstablishedContactSpringDashpotAndCundallSpring) {
  OnePair c;
  c.vy = {0.2, 0.0};  // grain i slides up past j at 0.2 m/s
  c.w = {1.0, 0.0};   // and spins counter-clockwise: its contact point moves at +ω R = +0.5
  c.run(false, true, 1e-3);
  // f_n = 1e4 · 0.01 + 30 · 0.5 = 115 N; v_t = 0.2 + 1 · 0.5 = 0.7 m/s, ξ = 0.7 · 1e-3 m,
  // F_t = -2000 ξ = -1.4 N (|F_t| < μ f_n = 57.5 N: sticks). On i: -f_n n + F_t t̂.
  EXPECT_NEAR(c.fx[0], -115.0, kTol);
  EXPECT_NEAR(c.fy[0], -1.4, kTol);
  EXPECT_NEAR(c.fx[1], 115.0, kTol);
  EXPECT_NEAR(c.fy[1], 1.4, kTol);
  // Torques R F_t on both: friction on i acts at +R x̂ downwards, on j at -R x̂ upwards; both
  // r × F = -0.7 N m, opposing i's spin and the slip.
  EXPECT_NEAR(c.tq[0], -0.7, kTol);
  EXPECT_NEAR(c.tq[1], -0.7, kTol);
  EXPECT_NEAR(c.xi, 7e-4, 1e-15);
  EXPECT_EQ(c.touching, 1);
  EXPECT_EQ(c.totals.contacts, 1);
  EXPECT_EQ(c.totals.contactSteps, 1);
  EXPECT_EQ(c.totals.sliding, 0);
  EXPECT_NEAR(c.totals.maxOverlapRatio, 0.02, kTol);  // δ / min(R) = 0.01 / 0.5
}

TEST(ContactForces, FrozenRotationIgnoresSpinAndGivesNoTorque) {
  OnePair c;
  c.vy = {0.2, 0.0};
  c.w = {1.0, 0.0};
  c.run(false, false, 1e-3);
  EXPECT_NEAR(c.fy[0], -0.4, kTol);  // v_t = 0.2 only: F_t = -2000 · 2e-4
  EXPECT_EQ(c.tq[0], 0.0);
  EXPECT_EQ(c.tq[1], 0.0);
}

TEST(ContactForces, SlidingContactSitsAtTheCapAndIsCounted) {
  OnePair c;
  c.vy = {100.0, 0.0};  // ξ would be 0.1 m, F_t -200 N: capped at μ f_n = 57.5 N
  c.run(false, true, 1e-3);
  EXPECT_NEAR(c.fy[0], -57.5, kTol);
  EXPECT_NEAR(c.xi, 57.5 / 2000.0, 1e-12);
  EXPECT_EQ(c.totals.sliding, 1);
  EXPECT_EQ(c.totals.slidingSteps, 1);
}

TEST(ContactForces, FreshContactWeighsTheDashpotByItsOnsetTime) {
  OnePair c;
  c.x = {0.0, 0.9999};  // δ = 1e-4 m at v_n = 0.5 m/s: began τ = 2e-4 s ago
  c.touching = 0;
  c.vy = {1.0, 0.0};
  c.run(false, true, 1e-3);
  // Dashpot weight τ/dt + 1/2 = 0.7: f_n = 1e4 · 1e-4 + 30 · 0.7 · 0.5 = 1 + 10.5 = 11.5 N.
  EXPECT_NEAR(c.fx[0], -11.5, 1e-8);
  // The slip accumulates over τ only: ξ = 1.0 · 2e-4 m.
  EXPECT_NEAR(c.xi, 2e-4, 1e-12);
  EXPECT_EQ(c.touching, 1);
}

TEST(ContactForces, AtAttachNothingSlipsAndContactsCountAsEstablished) {
  OnePair c;
  c.touching = 0;
  c.vy = {1.0, 0.0};
  c.run(false, true, 0.0);
  EXPECT_NEAR(c.fx[0], -115.0, kTol);  // full dashpot weight: no onset correction at dt = 0
  EXPECT_EQ(c.xi, 0.0);
  EXPECT_EQ(c.fy[0], 0.0);
  EXPECT_EQ(c.touching, 1);
}

TEST(ContactForces, PartedPairLosesItsHistory) {
  OnePair c;
  c.x = {0.0, 1.0001};  // apart by 1e-4 m
  c.vpx = {-0.5, 0.0};  // separating at 0.5 m/s
  c.xi = 3e-3;
  c.run(false, true, 1e-3);
  EXPECT_EQ(c.fx[0], 0.0);  // the default law never pulls
  EXPECT_EQ(c.xi, 0.0);
  EXPECT_EQ(c.touching, 0);
  EXPECT_EQ(c.totals.contacts, 0);
}

TEST(ContactForces, AttractiveLawAddsTheRestOfThePullWhenAPairParts) {
  OnePair c;
  c.x = {0.0, 1.0001};  // parted τ' = 1e-4 / 0.5 = 2e-4 s ago
  c.vpx = {-0.5, 0.0};
  c.run(true, true, 1e-3);
  // Missing impulse γ v_n (dt/2 - τ') over dt: 30 · (-0.5) · (0.5 - 0.2) = -4.5 N along n on
  // i's side: grain i is pulled towards j (+x), j towards i.
  EXPECT_NEAR(c.fx[0], 4.5, 1e-8);
  EXPECT_NEAR(c.fx[1], -4.5, 1e-8);
  EXPECT_EQ(c.touching, 0);
}

// Every compiled instruction set gives the scalar bits, on every case above (isa.h).
TEST(ContactForces, EveryInstructionSetGivesTheSameBits) {
  auto cases = [](OnePair& c, int which) {
    c.vy = {0.2 + 50.0 * (which == 1), 0.0};
    c.w = {1.0, 0.0};
    if (which == 2) {  // fresh
      c.x = {0.0, 0.9999};
      c.touching = 0;
    }
    if (which == 3) {  // parting
      c.x = {0.0, 1.0001};
      c.vpx = {-0.5, 0.0};
    }
  };
  for (Isa isa : {Isa::kAvx2, Isa::kAvx512}) {
    if (!isaSupported(isa)) continue;
    for (int which = 0; which < 4; ++which)
      for (bool attractive : {false, true}) {
        OnePair a, b;
        cases(a, which);
        cases(b, which);
        a.run(attractive, true, 1e-3, Isa::kSse2);
        b.run(attractive, true, 1e-3, isa);
        for (int g = 0; g < 2; ++g) {
          EXPECT_EQ(a.fx[g], b.fx[g]) << isaName(isa) << " case " << which;
          EXPECT_EQ(a.fy[g], b.fy[g]) << isaName(isa) << " case " << which;
          EXPECT_EQ(a.tq[g], b.tq[g]) << isaName(isa) << " case " << which;
        }
        EXPECT_EQ(a.xi, b.xi);
        EXPECT_EQ(a.touching, b.touching);
      }
  }
}

// Three grains in a row, touching 0-1 and 1-2, cut into parts {0} and {1, 2}: pair (0, 1) is
// part 0's row and part 1's incoming pair. The parts, run one after the other, give grain by
// grain the forces of one part, and only the owner writes the pair's state.
TEST(ContactForces, PartsGiveTheForcesOfOneLoop) {
  const ContactParams p{1e4, 30.0, 2000.0, 0.5};
  struct Run {
    std::vector<double> x{0.0, 0.99, 1.975}, y{0.0, 0.01, -0.02};
    std::vector<double> vx{0.1, 0.0, -0.2}, vy{0.3, -0.1, 0.0}, w{1.0, -2.0, 0.5};
    std::vector<double> vpx{0.5, 0.0, -0.4}, vpy{0.1, 0.2, 0.0};
    std::vector<double> r{0.5, 0.5, 0.5}, wr{0.0, 0.0, 0.0};
    std::vector<double> rsum{1.0, 1.0}, invRmax{2.0, 2.0};
    std::vector<double> fx{1.0, 2.0, 3.0}, fy{-1.0, 0.5, 0.25}, tq{0.0, 0.0, 0.0};
    std::vector<std::uint32_t> first{0, 1}, second{1, 2};
    std::vector<double> xi{1e-4, -2e-4};
    std::vector<std::uint8_t> touching{1, 1};
  };
  auto arrays = [](Run& u) {
    for (int g = 0; g < 3; ++g) u.wr[g] = u.w[g] * u.r[g];
    return GrainArrays{u.x.data(),  u.y.data(),   u.vx.data(),  u.vy.data(),
                       u.wr.data(), u.vpx.data(), u.vpy.data(), u.r.data(),
                       u.fx.data(), u.fy.data(),  u.tq.data()};
  };
  const ContactKernel kernel = contactKernel(false, true, true, Isa::kSse2);
  Run one, two;
  {
    const PairArrays pairs{2,
                           one.first.data(),
                           one.second.data(),
                           one.xi.data(),
                           one.touching.data(),
                           one.rsum.data(),
                           one.invRmax.data()};
    PairPart all;
    all.grainEnd = 3;
    all.pairEnd = 2;
    ContactScratch scratch;
    scratch.reserve(2);
    ContactTotals totals;
    kernel(p, pairs, all, arrays(one), 1e-3, totals, scratch);
    EXPECT_EQ(totals.contacts, 2);
  }
  {
    const PairArrays pairs{2,
                           two.first.data(),
                           two.second.data(),
                           two.xi.data(),
                           two.touching.data(),
                           two.rsum.data(),
                           two.invRmax.data()};
    const std::uint32_t incoming[] = {0};
    const double incomingXi[] = {two.xi[0]};
    const std::uint8_t incomingTouching[] = {two.touching[0]};
    PairPart p0, p1;
    p0.grainEnd = 1;
    p0.pairEnd = 1;
    p1.grainBegin = 1;
    p1.grainEnd = 3;
    p1.pairBegin = 1;
    p1.pairEnd = 2;
    p1.incoming = incoming;
    p1.incomingCount = 1;
    p1.incomingHistory = incomingXi;
    p1.incomingTouching = incomingTouching;
    ContactScratch s0, s1;
    s0.reserve(2);
    s1.reserve(2);
    ContactTotals t0, t1;
    kernel(p, pairs, p0, arrays(two), 1e-3, t0, s0);
    kernel(p, pairs, p1, arrays(two), 1e-3, t1, s1);
    EXPECT_EQ(t0.contacts, 1);  // each pair counted once, by its owner
    EXPECT_EQ(t1.contacts, 1);
  }
  for (int g = 0; g < 3; ++g) {
    EXPECT_EQ(one.fx[g], two.fx[g]) << g;
    EXPECT_EQ(one.fy[g], two.fy[g]) << g;
    EXPECT_EQ(one.tq[g], two.tq[g]) << g;
  }
  EXPECT_EQ(one.xi, two.xi);
  EXPECT_NE(one.fx[1], 2.0);  // the contacts did act
}

}  // namespace
}  // namespace rubble::sim::soft
