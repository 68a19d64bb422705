#include "sim/relax.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/neighbor_list.h"

namespace rubble::sim {
namespace {

// Pairs within contact distance, from a neighbour list with no skin.
struct Overlaps {
  NeighborList list;
  void rebuild(const GrainModel& m, const GrainState& s) {
    const double rMax = *std::max_element(m.radius.begin(), m.radius.end());
    list.configure(1e-9, rMax, m.size());
    list.build(m, s);
  }
};

}  // namespace

double worstOverlap(const GrainModel& model, const GrainState& state) {
  if (model.size() == 0) return 0.0;
  Overlaps o;
  o.rebuild(model, state);
  double worst = 0.0;
  for (std::size_t k = 0; k < o.list.size(); ++k) {
    const std::uint32_t i = o.list.first()[k], j = o.list.second()[k];
    const double d = std::hypot(state.x[j] - state.x[i], state.y[j] - state.y[i]);
    worst = std::max(worst, (model.radius[i] + model.radius[j] - d) /
                                std::min(model.radius[i], model.radius[j]));
  }
  return worst;
}

RelaxReport relaxOverlaps(const SceneDef& scene, const GrainModel& model, GrainState& state,
                          double target) {
  RelaxReport rep;
  rep.initialOverlap = worstOverlap(model, state);
  rep.finalOverlap = rep.initialOverlap;
  if (target <= 0.0 || rep.initialOverlap <= target) return rep;
  const std::size_t n = model.size();
  std::vector<double> fx(n), fy(n);
  std::vector<int> z(n);
  Overlaps o;
  const double kn = scene.contact.kn;
  for (rep.iterations = 0; rep.iterations < 2000 && rep.finalOverlap > target; ++rep.iterations) {
    o.rebuild(model, state);
    std::fill(fx.begin(), fx.end(), 0.0);
    std::fill(fy.begin(), fy.end(), 0.0);
    std::fill(z.begin(), z.end(), 0);
    double worst = 0.0;
    for (std::size_t k = 0; k < o.list.size(); ++k) {
      const std::uint32_t i = o.list.first()[k], j = o.list.second()[k];
      const double dx = state.x[j] - state.x[i], dy = state.y[j] - state.y[i];
      const double d = std::hypot(dx, dy);
      const double delta = model.radius[i] + model.radius[j] - d;
      if (delta <= 0.0 || d == 0.0) continue;
      const double f = kn * delta;  // spring only: no dashpot, no friction
      fx[i] -= f * dx / d;
      fy[i] -= f * dy / d;
      fx[j] += f * dx / d;
      fy[j] += f * dy / d;
      ++z[i];
      ++z[j];
      worst = std::max(worst, delta / std::min(model.radius[i], model.radius[j]));
    }
    rep.finalOverlap = worst;
    if (worst <= target) break;
    for (std::size_t i = 0; i < n; ++i) {
      if (z[i] == 0) continue;
      double sx = fx[i] / (2.0 * z[i] * kn), sy = fy[i] / (2.0 * z[i] * kn);
      const double cap = 0.1 * model.radius[i], len = std::hypot(sx, sy);
      if (len > cap) {
        sx *= cap / len;
        sy *= cap / len;
      }
      state.x[i] += sx;
      state.y[i] += sy;
    }
  }
  rep.finalOverlap = worstOverlap(model, state);
  std::fill(state.vx.begin(), state.vx.end(), 0.0);
  std::fill(state.vy.begin(), state.vy.end(), 0.0);
  std::fill(state.omega.begin(), state.omega.end(), 0.0);
  return rep;
}

}  // namespace rubble::sim
