#include "sim/contact_restitution.h"

#include <cmath>
#include <numbers>

namespace rubble::sim {

// With ω0 = √(k/m), ζ = γ/(2√(k m)), ω_d = ω0√(1-ζ²) and δ(0) = 0, δ'(0) = v0:
//   δ(t)  = (v0/ω_d) e^{-ζω0 t} sin ω_d t
//   δ'(t) = v0 e^{-ζω0 t} [cos ω_d t - (ζ/√(1-ζ²)) sin ω_d t].
// Attractive dashpot: the contact lasts until δ returns to 0 at t_c = π/ω_d, and
//   e = -δ'(t_c)/v0 = exp(-πζ/√(1-ζ²)).
// Never attractive: the force k δ + γ δ' first reaches 0 where (dividing by m v0 e^{-ζω0 t})
//   (ω0²/ω_d)(1-2ζ²) sin ω_d t + 2ζω0 cos ω_d t = 0  ⇔  tan ω_d t = -2ζ√(1-ζ²)/(1-2ζ²),
// i.e. ω_d t* = π - φ with φ = atan2(2ζ√(1-ζ²), 1-2ζ²). From then on δ' is constant (no
// force) and k δ + γ δ' only falls, so the force stays 0: e = -δ'(t*)/v0, and the grains part
// geometrically after a further δ(t*)/|δ'(t*)|.
LinearContactSolution linearContact(double kn, double gamma, double mEff, bool attractive) {
  const double w0 = std::sqrt(kn / mEff);
  const double zeta = gamma / (2.0 * std::sqrt(kn * mEff));
  const double root = std::sqrt(1.0 - zeta * zeta);
  const double wd = w0 * root;
  LinearContactSolution s;
  if (attractive) {
    s.forceDuration = std::numbers::pi / wd;
    s.overlapDuration = s.forceDuration;
    s.restitution = std::exp(-std::numbers::pi * zeta / root);
    return s;
  }
  const double phi = std::atan2(2.0 * zeta * root, 1.0 - 2.0 * zeta * zeta);
  const double t = (std::numbers::pi - phi) / wd;
  const double decay = std::exp(-zeta * w0 * t);
  const double velocity = decay * (std::cos(wd * t) - zeta / root * std::sin(wd * t));  // δ'/v0
  const double overlap = decay * std::sin(wd * t) / wd;                                 // δ/v0
  s.forceDuration = t;
  s.restitution = -velocity;
  s.overlapDuration = t + overlap / s.restitution;
  return s;
}

}  // namespace rubble::sim
