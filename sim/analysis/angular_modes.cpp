#include "sim/analysis/angular_modes.h"

#include <cmath>

#include "sim/observables.h"

namespace rubble::sim {

AngularModes surfaceLargeGrainModes(const GrainModel& model, const GrainState& state) {
  AngularModes out;
  double area = 0.0, areaR2 = 0.0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const double w = model.radius[i] * model.radius[i];
    area += w;
    areaR2 += w * (state.x[i] * state.x[i] + state.y[i] * state.y[i]);
  }
  if (area == 0.0) return out;
  const double rEq = std::sqrt(2.0 * areaR2 / area);
  out.shellRadius = std::sqrt(1.0 - largeAreaFraction(model)) * rEq;
  double sumW = 0.0, sumW2 = 0.0;
  std::array<double, kAngularModes + 1> re{}, im{};
  for (std::size_t i = 0; i < model.size(); ++i) {
    if (!model.large[i]) continue;
    if (std::hypot(state.x[i], state.y[i]) <= out.shellRadius) continue;
    const double w = model.radius[i] * model.radius[i];
    const double theta = std::atan2(state.y[i], state.x[i]);
    for (int k = 1; k <= kAngularModes; ++k) {
      re[k] += w * std::cos(k * theta);
      im[k] += w * std::sin(k * theta);
    }
    sumW += w;
    sumW2 += w * w;
    ++out.shellGrains;
  }
  if (out.shellGrains == 0) return out;
  out.noise = std::sqrt(sumW2) / sumW;
  double best = -1.0;
  for (int k = 1; k <= kAngularModes; ++k) {
    out.amplitude[k] = std::hypot(re[k], im[k]) / sumW;
    if (out.amplitude[k] > best) {
      best = out.amplitude[k];
      out.dominant = k;
    }
  }
  out.significance = best / out.noise;
  out.lobes = out.significance >= kLobeSignificance ? out.dominant : 0;
  return out;
}

}  // namespace rubble::sim
