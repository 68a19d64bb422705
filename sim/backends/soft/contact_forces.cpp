#include "sim/backends/soft/contact_forces.h"

#include <algorithm>
#include <cmath>

namespace rubble::sim::soft {
namespace {

template <class Normal, bool kRotation, bool kSliding>
void contactForces(const ContactParams& params, const PairArrays& pairs, const GrainArrays& g,
                   double dt, ContactTotals& totals) {
  const ContactParams p = params;
  const std::size_t count = pairs.count;
  const std::uint32_t* first = pairs.first;
  const std::uint32_t* second = pairs.second;
  double* hist = pairs.history;
  std::uint8_t* touch = pairs.touching;
  const double* x = g.x;
  const double* y = g.y;
  const double* vx = g.vx;
  const double* vy = g.vy;
  const double* w = g.omega;
  const double* vpx = g.vpx;
  const double* vpy = g.vpy;
  const double* rad = g.radius;
  const double* invR = g.invRadius;
  double* fx = g.fx;
  double* fy = g.fy;
  double* tq = g.torque;
  const bool stepping = dt > 0.0;
  const double invDt = stepping ? 1.0 / dt : 0.0;
  std::int64_t touching = 0, sliding = 0;
  double maxRatio = totals.maxOverlapRatio;
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t i = first[k], j = second[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double rsum = rad[i] + rad[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= rsum * rsum) {
      if constexpr (Normal::kAttractive) {
        if (touch[k] && stepping) {  // just parted: the rest of the dashpot's pull
          const double d = std::sqrt(d2), nx = dx / d, ny = dy / d;
          const double vn = (vpx[i] - vpx[j]) * nx + (vpy[i] - vpy[j]) * ny;
          const double after = onsetTime(d - rsum, -vn, dt);
          const double fn = p.gamma * vn * (0.5 - after * invDt);
          fx[i] -= fn * nx;
          fy[i] -= fn * ny;
          fx[j] += fn * nx;
          fy[j] += fn * ny;
        }
      }
      hist[k] = 0.0;  // contact over: the history dies with it
      touch[k] = 0;
      continue;
    }
    const double d = std::sqrt(d2);
    const double inv = 1.0 / d;
    const double nx = dx * inv, ny = dy * inv;
    const double delta = rsum - d;
    const double vn = (vpx[i] - vpx[j]) * nx + (vpy[i] - vpy[j]) * ny;
    double slipTime = dt, dashWeight = 1.0;
    if (!touch[k] && stepping) {  // fresh contact, began τ ago
      slipTime = onsetTime(delta, vn, dt);
      dashWeight = slipTime * invDt + 0.5;
    }
    touch[k] = 1;
    const double fn = Normal::force(p, delta, dashWeight * vn);
    double vt = (vy[i] - vy[j]) * nx - (vx[i] - vx[j]) * ny;
    if constexpr (kRotation) vt += w[i] * rad[i] + w[j] * rad[j];
    const Tangential t = cundall(p, hist[k] + vt * slipTime, fn);
    hist[k] = t.xi;
    const double fxk = -fn * nx - t.force * ny;
    const double fyk = -fn * ny + t.force * nx;
    fx[i] += fxk;
    fy[i] += fyk;
    fx[j] -= fxk;
    fy[j] -= fyk;
    if constexpr (kRotation) {
      tq[i] += rad[i] * t.force;
      tq[j] += rad[j] * t.force;
    }
    ++touching;
    if constexpr (kSliding) sliding += t.sliding;
    const double ratio = delta * std::max(invR[i], invR[j]);
    if (ratio > maxRatio) {  // rarely taken: the running maximum only grows
      maxRatio = ratio;
      totals.worstI = i;
      totals.worstJ = j;
    }
  }
  totals.contacts = touching;
  totals.contactSteps += touching;
  if constexpr (kSliding) {
    totals.sliding = sliding;
    totals.slidingSteps += sliding;
  }
  totals.maxOverlapRatio = maxRatio;
}

template <class Normal>
ContactKernel pick(bool rotation, bool sliding) {
  if (rotation)
    return sliding ? &contactForces<Normal, true, true> : &contactForces<Normal, true, false>;
  return sliding ? &contactForces<Normal, false, true> : &contactForces<Normal, false, false>;
}

}  // namespace

ContactKernel contactKernel(bool attractive, bool rotation, bool sliding) {
  return attractive ? pick<Attractive>(rotation, sliding)
                    : pick<NeverAttractive>(rotation, sliding);
}

}  // namespace rubble::sim::soft
