#include "sim/backends/soft/departure_law.h"

#include <algorithm>
#include <cmath>

namespace rubble::sim::soft {

DepartureLaw departureLaw(const SceneDef& scene) {
  DepartureLaw d;
  d.gammaT = scene.departure.tangentialDamping * scene.contact.gamma;  // γ_t = x γ (D3)
  d.muR = scene.departure.rollingFriction;
  d.omegaC = scene.departure.rollingOmega;
  d.slideReset = scene.departure.slideReset;
  return d;
}

Tangential departureTangential(const ContactParams& p, const DepartureLaw& d, double xi,
                               double vDash, double fn) {
  Tangential t{};
  if (d.gammaT > 0.0) {  // D3: spring and dashpot, capped together; ξ re-derived at the cap
    const double trial = -p.kt * xi - d.gammaT * vDash;
    const double limit = p.mu * std::max(fn, 0.0);
    const bool slides = std::abs(trial) >= limit;
    const double f = slides ? std::copysign(limit, trial) : trial;
    t = {f, slides ? -(f + d.gammaT * vDash) / p.kt : xi, slides};
  } else {
    t = cundall(p, xi, fn);  // the paper's eq. 2
  }
  if (d.slideReset && t.sliding) t.xi = 0.0;  // D5
  return t;
}

double rollingTorque(const DepartureLaw& d, double relSpin, double rEff, double fn) {
  // D4: M = μ_r R_eff max(f_n, 0) clamp(Δω / ω_c, −1, 1)
  return d.muR * rEff * std::max(fn, 0.0) * std::clamp(relSpin / d.omegaC, -1.0, 1.0);
}

namespace {

// One contact's law, the expressions of contact_forces.cpp law() (the same bits), with the
// departures' tangential force and the rolling torque.
struct Evaluated {
  double fx, fy;  // force on i [N] (j gets the opposite)
  double ft;      // tangential force F_t [N]
  double roll;    // rolling torque M [N m]: −M on i, +M on j
  double xi;      // new ξ [m]
  double ratio;   // δ / min(R_i, R_j)
  bool now;       // touches now
  bool sliding;   // at the Coulomb cap
};

template <class Normal>
Evaluated evaluate(const ContactParams& p, const DepartureLaw& law, bool rotation,
                   const GrainArrays& g, std::uint32_t i, std::uint32_t j, double rsum,
                   double invRmax, double hist, bool fresh, double dt, double invDt) {
  const double dx = g.x[j] - g.x[i], dy = g.y[j] - g.y[i];
  const double d2 = dx * dx + dy * dy;
  const double d = std::sqrt(d2);
  const double inv = 1.0 / d;
  const double nx = dx * inv, ny = dy * inv;
  const double delta = rsum - d;
  const double dvpx = g.vpx[i] - g.vpx[j], dvpy = g.vpy[i] - g.vpy[j];
  const double vn = dvpx * nx + dvpy * ny;
  double slipTime = dt, dashWeight = 1.0;
  if (fresh) {
    slipTime = onsetTime(delta, vn, dt);
    dashWeight = slipTime * invDt + 0.5;
  }
  const double fn = Normal::force(p, delta, dashWeight * vn);
  const double dvx = g.vx[i] - g.vx[j], dvy = g.vy[i] - g.vy[j];
  double vt = dvy * nx - dvx * ny;
  double wr = 0.0;
  if (rotation) {
    wr = g.omegaR[i] + g.omegaR[j];
    vt += wr;
  }
  double vDash = 0.0;
  if (law.gammaT > 0.0) vDash = dashWeight * ((dvpy * nx - dvpx * ny) + wr);
  const Tangential t = departureTangential(p, law, hist + vt * slipTime, vDash, fn);
  double roll = 0.0;
  if (rotation && law.muR > 0.0) {
    const double ri = g.radius[i], rj = g.radius[j];
    const double relSpin = g.omegaR[i] / ri - g.omegaR[j] / rj;
    roll = rollingTorque(law, relSpin, ri * rj / (ri + rj), fn);
  }
  return {-fn * nx - t.force * ny, -fn * ny + t.force * nx, t.force, roll, t.xi,
          delta * invRmax, !(d2 >= rsum * rsum), t.sliding};
}

// The rest of the dashpot's pull of a pair that has just parted (attractive law): the force
// fn n that grain i loses and grain j gains (contact_forces.cpp partingPull).
void partingPull(const ContactParams& p, const GrainArrays& g, std::uint32_t i, std::uint32_t j,
                 double rsum, double dt, double invDt, double& px, double& py) {
  const double dx = g.x[j] - g.x[i], dy = g.y[j] - g.y[i];
  const double d = std::sqrt(dx * dx + dy * dy), nx = dx / d, ny = dy / d;
  const double vn = (g.vpx[i] - g.vpx[j]) * nx + (g.vpy[i] - g.vpy[j]) * ny;
  const double after = onsetTime(d - rsum, -vn, dt);
  const double fn = p.gamma * vn * (0.5 - after * invDt);
  px = fn * nx;
  py = fn * ny;
}

bool engaged(const GrainArrays& g, std::uint32_t i, std::uint32_t j, double r, bool touched) {
  const double dx = g.x[j] - g.x[i], dy = g.y[j] - g.y[i];
  return !(dx * dx + dy * dy >= r * r) || touched;
}

template <class Normal>
void loop(const ContactParams& p, const DepartureLaw& law, bool rotation, const PairArrays& pairs,
          const PairPart& part, const GrainArrays& g, double dt, ContactTotals& totals) {
  const double invDt = dt > 0.0 ? 1.0 / dt : 0.0;
  const bool stepping = dt > 0.0;
  double* fx = g.fx;
  double* fy = g.fy;
  double* tq = g.torque;
  const double* rad = g.radius;
  // Incoming pairs first (their first grain in an earlier part): only the second grain, ours,
  // gets its share, from the pair state at the start of the step.
  for (std::size_t s = 0; s < part.incomingCount; ++s) {
    const std::uint32_t k = part.incoming[s];
    const std::uint32_t i = pairs.first[k], j = pairs.second[k];
    const bool old = part.incomingTouching[s] != 0;
    if (!engaged(g, i, j, pairs.radiusSum[k], old)) continue;
    const Evaluated e =
        evaluate<Normal>(p, law, rotation, g, i, j, pairs.radiusSum[k], pairs.invRadiusMax[k],
                         part.incomingHistory[s], stepping && !old, dt, invDt);
    if (!e.now) {
      if (Normal::kAttractive && stepping) {
        double px = 0.0, py = 0.0;
        partingPull(p, g, i, j, pairs.radiusSum[k], dt, invDt, px, py);
        fx[j] += px;
        fy[j] += py;
      }
      continue;
    }
    fx[j] -= e.fx;
    fy[j] -= e.fy;
    if (rotation) {
      tq[j] += rad[j] * e.ft;
      if (law.muR > 0.0) tq[j] += e.roll;
    }
  }
  // Our rows, in list order.
  std::int64_t touching = 0, sliding = 0;
  double maxRatio = totals.maxOverlapRatio;
  for (std::size_t k = part.pairBegin; k < part.pairEnd; ++k) {
    const std::uint32_t i = pairs.first[k], j = pairs.second[k];
    const bool old = pairs.touching[k] != 0;
    if (!engaged(g, i, j, pairs.radiusSum[k], old)) continue;
    const bool ours = j < part.grainEnd;
    const Evaluated e =
        evaluate<Normal>(p, law, rotation, g, i, j, pairs.radiusSum[k], pairs.invRadiusMax[k],
                         pairs.history[k], stepping && !old, dt, invDt);
    if (!e.now) {  // touched at the last step, not now: the contact is over
      if (Normal::kAttractive && stepping) {
        double px = 0.0, py = 0.0;
        partingPull(p, g, i, j, pairs.radiusSum[k], dt, invDt, px, py);
        fx[i] -= px;
        fy[i] -= py;
        if (ours) {
          fx[j] += px;
          fy[j] += py;
        }
      }
      pairs.history[k] = 0.0;
      pairs.touching[k] = 0;
      continue;
    }
    pairs.touching[k] = 1;
    pairs.history[k] = e.xi;
    fx[i] += e.fx;
    fy[i] += e.fy;
    if (ours) {
      fx[j] -= e.fx;
      fy[j] -= e.fy;
    }
    if (rotation) {
      tq[i] += rad[i] * e.ft;
      if (law.muR > 0.0) tq[i] -= e.roll;
      if (ours) {
        tq[j] += rad[j] * e.ft;
        if (law.muR > 0.0) tq[j] += e.roll;
      }
    }
    ++touching;
    sliding += e.sliding;
    if (e.ratio > maxRatio) {
      maxRatio = e.ratio;
      totals.worstI = i;
      totals.worstJ = j;
    }
  }
  totals.contacts = touching;
  totals.contactSteps = touching;
  totals.sliding = sliding;
  totals.slidingSteps = sliding;
  totals.maxOverlapRatio = maxRatio;
}

}  // namespace

void departureForces(const ContactParams& params, const DepartureLaw& law, bool attractive,
                     bool rotation, const PairArrays& pairs, const PairPart& part,
                     const GrainArrays& grains, double dt, ContactTotals& totals) {
  if (attractive)
    loop<Attractive>(params, law, rotation, pairs, part, grains, dt, totals);
  else
    loop<NeverAttractive>(params, law, rotation, pairs, part, grains, dt, totals);
}

void dampForces(std::size_t n, double alpha, const double* v, const double* f, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const int sign = (v[i] > 0.0) - (v[i] < 0.0);
    out[i] = f[i] - alpha * std::abs(f[i]) * sign;  // D7, per component
  }
}

}  // namespace rubble::sim::soft
