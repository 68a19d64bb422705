#pragma once
// The quake schedule of paper §II: the field is reversed, s(t) = -1, on [N T, N T + T_S] for
// every integer N >= 1, and s(t) = +1 otherwise. The first period [0, T) is the initial collapse.

#include <cstdint>

namespace rubble::sim {

class QuakeSchedule {
 public:
  /// period = T [s] (paper 12.5), duration = T_S [s] (paper 1.25), 0 <= T_S < T.
  QuakeSchedule(double period, double duration) : period_(period), duration_(duration) {}

  double period() const { return period_; }
  double duration() const { return duration_; }
  /// s(t): -1 inside a quake, +1 outside.
  double sign(double t) const;
  /// Mean of s over [t0, t1] (exact integral of the step function / (t1 - t0)); t1 > t0.
  /// Integrators sample this instead of s(t) so that a quake delivers its exact impulse even
  /// when its edges fall inside a step.
  double meanSign(double t0, double t1) const;
  /// Start of quake N (N >= 1) [s].
  double quakeStart(std::int64_t n) const { return static_cast<double>(n) * period_; }

 private:
  double period_;
  double duration_;
};

}  // namespace rubble::sim
