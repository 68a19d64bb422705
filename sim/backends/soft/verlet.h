#pragma once
// The velocity Verlet integrator of the soft backend (paper §II), as its two O(n) sweeps.
//
// One step from t to t + dt, with a(t) = F(t)/m from the previous step's force sum:
//   v(t + dt/2) = v(t) + a(t) dt/2                     (opening kick)
//   r(t + dt)   = r(t) + v(t + dt/2) dt                (drift)
//   F(t + dt)   = c m r(t + dt) + contact forces        (field here, contacts by the pair kernel)
//   v(t + dt)   = v(t + dt/2) + a(t + dt) dt/2          (closing kick)
// and likewise for rotation with α = τ/J (J = ∞, 1/J = 0, freezes it). The dashpot needs the
// velocity at t + dt, which is not known yet: the sweep also writes the prediction
// v(t) + a(t) dt, second-order accurate (sim/backends/soft/contact_forces.h says why the
// half-step velocity would not do). The tangential slip uses the half-step ω, so no predicted ω
// is kept.
//
// The sweeps take restrict-qualified arrays and carry `omp simd` (-fopenmp-simd, no OpenMP
// runtime) so that the compiler vectorises them: without it GCC 12 splits the first sweep into
// pieces and leaves its main part scalar (58 instructions per grain, callgrind, session 4).
// They are element-wise IEEE operations, so vectorising does not change a bit; the backend
// compiles them for SSE2, AVX2 and AVX-512 and picks one at run time (isa.h).

#include <cmath>
#include <cstddef>

#include "sim/central_field.h"

namespace rubble::sim::soft {

/// Opening kick by dt/2, drift by dt, the predicted velocity v + a dt for the dashpot, and the
/// field force c m r at the new positions, which starts the new force sum (torque zeroed).
/// With several threads the half-step velocities go to ux, uy, uw (and ω R to uwr, the
/// contact-point speed of the spin, for the pair loop), not to the state's velocities: those hold
/// v(t) until the closing kick, so that the pair loop's threads can read every grain's half-step
/// velocity while another thread's closing kick writes v(t + dt).
/// kInPlace (one thread): the half-step velocities overwrite vx, vy, w instead (ux, uy, uw are
/// not touched and may be null), three arrays fewer to write here and to read back in the
/// closing kick; the same operations on the same values, so the same bits.
/// Returns nonzero if a grain i is now more than √lim2[i] [m] (its margin) from its position at the
/// last list build (xb, yb): then the neighbour list is stale. An OR reduction vectorises; a max
/// would not.
template <bool kInPlace = false>
[[gnu::always_inline]] inline int kickDriftField(std::size_t n, double dt, double c,
                          const double* __restrict lim2,
                          const double* __restrict im, const double* __restrict ij,
                          const double* __restrict mass, const double* __restrict xb,
                          const double* __restrict yb, const double* __restrict rad,
                          double* __restrict vx, double* __restrict vy,
                          double* __restrict w, double* __restrict x, double* __restrict y,
                          double* __restrict th, double* __restrict ux, double* __restrict uy,
                          double* __restrict uw, double* __restrict uwr, double* __restrict fx,
                          double* __restrict fy, double* __restrict tq, double* __restrict vpx,
                          double* __restrict vpy) {
  const double h = 0.5 * dt;
  int stale = 0;
#pragma omp simd reduction(| : stale)
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = fx[i] * im[i], ay = fy[i] * im[i], al = tq[i] * ij[i];
    vpx[i] = vx[i] + dt * ax;
    vpy[i] = vy[i] + dt * ay;
    const double hx = vx[i] + h * ax, hy = vy[i] + h * ay, hw = w[i] + h * al;
    if constexpr (kInPlace) {
      vx[i] = hx;
      vy[i] = hy;
      w[i] = hw;
    } else {
      ux[i] = hx;
      uy[i] = hy;
      uw[i] = hw;
    }
    uwr[i] = hw * rad[i];
    const double nx = x[i] + dt * hx, ny = y[i] + dt * hy;
    x[i] = nx;
    y[i] = ny;
    th[i] += dt * hw;
    const double ex = nx - xb[i], ey = ny - yb[i];
    stale |= ex * ex + ey * ey > lim2[i];
    fx[i] = centralFieldForce(c, mass[i], nx);
    fy[i] = centralFieldForce(c, mass[i], ny);
    tq[i] = 0.0;
  }
  return stale;
}

/// kickDriftField with an extra drag -β m v(t + dt) added to the new force sum and -β J ω to the
/// new torque (β = drag [1/s]; v(t + dt) the predicted velocity, as for the dashpot; ω the
/// half-step one, as for the slip): the damped initial collapse (SceneDef::init.collapseDamping).
/// A separate sweep, so that β = 0 runs the undamped one.
template <bool kInPlace = false>
inline int kickDriftFieldDrag(
    std::size_t n, double dt, double c, double drag, const double* __restrict lim2,
    const double* __restrict im,
    const double* __restrict ij, const double* __restrict mass, const double* __restrict inertia,
    const double* __restrict xb, const double* __restrict yb, const double* __restrict rad,
    double* __restrict vx, double* __restrict vy, double* __restrict w,
    double* __restrict x, double* __restrict y, double* __restrict th, double* __restrict ux,
    double* __restrict uy, double* __restrict uw, double* __restrict uwr, double* __restrict fx,
    double* __restrict fy, double* __restrict tq, double* __restrict vpx, double* __restrict vpy) {
  const int stale = kickDriftField<kInPlace>(n, dt, c, lim2, im, ij, mass, xb, yb, rad, vx, vy, w,
                                             x, y, th, ux, uy, uw, uwr, fx, fy, tq, vpx, vpy);
  const double* __restrict half = kInPlace ? w : uw;  // ω(t + dt/2)
  for (std::size_t i = 0; i < n; ++i) {
    fx[i] -= drag * mass[i] * vpx[i];
    fy[i] -= drag * mass[i] * vpy[i];
    if (ij[i] > 0.0) tq[i] -= drag * inertia[i] * half[i];  // frozen grains (J = ∞) do not turn
  }
  return stale;
}

/// Local damping of the torques (departure.torque_damping, docs/FLYWHEELS.md eq. D2): writes
/// τ_i − α |τ_i| sign ω_i to out (in place when out == tq), the torque a half kick uses instead
/// of τ_i. It brakes a spin that a torque opposes harder (factor 1 + α) and one that it drives
/// less (1 − α); a grain that does not turn (ω_i = 0) or feels no torque is left alone.
inline void dampTorques(std::size_t n, double alpha, const double* __restrict w, const double* tq,
                        double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const int sign = (w[i] > 0.0) - (w[i] < 0.0);
    out[i] = tq[i] - alpha * std::abs(tq[i]) * sign;
  }
}

/// Closing kick by h = dt/2 with the forces and torques at t + dt: v(t + dt) from the half-step
/// velocities u (kInPlace: from vx, vy, w, which hold them; ux, uy, uw unused).
template <bool kInPlace = false>
[[gnu::always_inline]] inline void closingKick(std::size_t n, double h, const double* __restrict im,
                        const double* __restrict ij, const double* __restrict fx,
                        const double* __restrict fy, const double* __restrict tq,
                        const double* __restrict ux, const double* __restrict uy,
                        const double* __restrict uw, double* __restrict vx, double* __restrict vy,
                        double* __restrict w) {
#pragma omp simd
  for (std::size_t i = 0; i < n; ++i) {
    if constexpr (kInPlace) {
      vx[i] += h * fx[i] * im[i];
      vy[i] += h * fy[i] * im[i];
      w[i] += h * tq[i] * ij[i];
    } else {
      vx[i] = ux[i] + h * fx[i] * im[i];
      vy[i] = uy[i] + h * fy[i] * im[i];
      w[i] = uw[i] + h * tq[i] * ij[i];
    }
  }
}

/// closingKick that also looks one drift ahead: returns nonzero if the next step's opening kick
/// and drift by dt would take some grain more than √lim2[i] [m] from (xb, yb) — kickDriftField's
/// stale test, made with its operations on the values it will read (a(t + dt) = F im, then
/// v + (dt/2) a, then r + dt v), so its very answer. A step that knows beforehand that its list
/// stays valid may run its stages chunk by chunk (SoftBackend::blockedStep). kInPlace as for
/// closingKick.
template <bool kInPlace>
[[gnu::always_inline]] inline int closingKickLook(
    std::size_t n, double dt, const double* __restrict im, const double* __restrict ij,
    const double* __restrict fx, const double* __restrict fy, const double* __restrict tq,
    const double* __restrict x, const double* __restrict y, const double* __restrict xb,
    const double* __restrict yb, const double* __restrict lim2, const double* __restrict ux,
    const double* __restrict uy, const double* __restrict uw, double* __restrict vx,
    double* __restrict vy, double* __restrict w) {
  const double h = 0.5 * dt;
  int stale = 0;
#pragma omp simd reduction(| : stale)
  for (std::size_t i = 0; i < n; ++i) {
    double vxNew, vyNew;
    if constexpr (kInPlace) {
      vxNew = vx[i] + h * fx[i] * im[i];
      vyNew = vy[i] + h * fy[i] * im[i];
      w[i] += h * tq[i] * ij[i];
    } else {
      vxNew = ux[i] + h * fx[i] * im[i];
      vyNew = uy[i] + h * fy[i] * im[i];
      w[i] = uw[i] + h * tq[i] * ij[i];
    }
    vx[i] = vxNew;
    vy[i] = vyNew;
    const double ax = fx[i] * im[i], ay = fy[i] * im[i];
    const double nx = x[i] + dt * (vxNew + h * ax), ny = y[i] + dt * (vyNew + h * ay);
    const double ex = nx - xb[i], ey = ny - yb[i];
    stale |= ex * ex + ey * ey > lim2[i];
  }
  return stale;
}

}  // namespace rubble::sim::soft
