#pragma once
// Contact laws of the soft backend as small stateless kernels (cf. LAMMPS src/GRANULAR). The normal
// law is a template parameter of the pair loop: contactKernel() (contact_forces.h) picks one
// instance per scene from its table (normal law × rotation × sliding bookkeeping) at attach, so
// no choice is branched on per contact.

#include <algorithm>
#include <cmath>

namespace rubble::sim::soft {

/// Parameters shared by every contact of a scene.
struct ContactParams {
  double kn = 1e4;     ///< normal stiffness [N/m]
  double gamma = 30;   ///< normal dashpot [kg/s]
  double kt = 2857.1;  ///< tangential stiffness [N/m], paper 2 k_n / 7
  double mu = 0.8;     ///< Coulomb friction
};

/// Linear spring-dashpot normal force f_n = k_n δ + γ v_n (paper §II, refs. 24-25); v_n > 0 when
/// closing. The default law never pulls: f_n = max(0, ·), so a contact's force ends where
/// k_n δ + γ v_n = 0, before the overlap does (docs/PHYSICS.md derives the restitution).
struct NeverAttractive {
  static constexpr bool kAttractive = false;
  static double force(const ContactParams& p, double delta, double vn) {
    const double f = p.kn * delta + p.gamma * vn;
    return f > 0.0 ? f : 0.0;
  }
};
/// The same law with the dashpot allowed to pull while δ > 0: e = exp(-πβ/√(1-β²)).
struct Attractive {
  static constexpr bool kAttractive = true;
  static double force(const ContactParams& p, double delta, double vn) {
    return p.kn * delta + p.gamma * vn;
  }
};

/// Impulse-exact sampling of the dashpot across a contact's start and end.
///
/// Velocity Verlet gives each force sample f_k the impulse f_k dt of the window
/// [t_k - dt/2, t_k + dt/2]. The dashpot force γ v_n jumps at the instant the grains touch, so a
/// plain sample misses up to half a step of it (an O(dt) error in e: 6 % for two R = 0.4 grains
/// at the paper's dt). At the first overlapping sample, τ = δ/v_n ago, the true dashpot impulse
/// over this window and the previous (force-free) one is γ v_n (τ + dt/2): weight the dashpot
/// by (τ + dt/2)/dt; the slip ξ likewise accumulates over τ only. With the attractive law the pull
/// γ v_n < 0 also stops abruptly at separation: at the first separated sample, τ' = |δ|/|v_n| after
/// it, the missing impulse is γ v_n (dt/2 - τ'). Both make the collision's impulse exact to O(dt²).
/// τ, the time since a fresh contact began (δ grew from 0 at the approach speed v_n), at most dt.
/// (Written without branches, every operation evaluated, so that the pair loop vectorises.)
inline double onsetTime(double delta, double vn, double dt) {
  const double tau = delta / vn;
  return ((vn > 0.0) & (delta < vn * dt)) ? tau : dt;
}

/// Result of the Cundall tangential spring for one step.
struct Tangential {
  double force;  ///< F_t along t̂ = (-n_y, n_x) on grain i [N]
  double xi;     ///< updated tangential displacement ξ [m]
  bool sliding;  ///< at the Coulomb limit
};

/// Cundall spring with Coulomb cap (paper eq. 2 with min for max): trial F_t = -k_t ξ; if
/// |k_t ξ| >= μ max(f_n, 0) the contact slides, |F_t| = μ max(f_n, 0) and ξ is shortened to
/// match. ξ lies along the current tangent, so storing it as a scalar turns it with the contact
/// normal. A pulling dashpot (f_n < 0, the attractive law) presses nothing together, so it holds
/// no friction: the cap is 0, as in LAMMPS's granular pair styles. (A signed cap μ f_n < 0 once
/// forced |F_t| = μ |f_n| onto contacts whose spring was smaller: a head-on impact spun both
/// grains.) The default law never pulls, so max(f_n, 0) = f_n there and its results are unchanged.
/// (Written without branches, as onsetTime: the scalar and every vectorised pair loop run this.)
inline Tangential cundall(const ContactParams& p, double xi, double fn) {
  const double trial = -p.kt * xi;
  const double limit = p.mu * std::max(fn, 0.0);
  const bool slides = std::abs(trial) >= limit;
  const double capped = std::copysign(limit, trial);
  const double f = slides ? capped : trial;
  const double shortened = -f / p.kt;
  return {f, slides ? shortened : xi, slides};
}

}  // namespace rubble::sim::soft
