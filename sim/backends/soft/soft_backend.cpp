#include "sim/backends/soft/soft_backend.h"

#include <algorithm>
#include <cmath>

#include "sim/backends/soft/verlet.h"
#include "sim/central_field.h"

namespace rubble::sim::soft {

SoftBackend::SoftBackend(const SceneDef& scene) {
  params_.kn = scene.contact.kn;
  params_.gamma = scene.contact.gamma;
  params_.kt = scene.kt();
  params_.mu = scene.contact.mu;
  attractive_ = scene.contact.attractiveDashpot;
  trackSliding_ = scene.soft.trackSliding;
  skin_ = scene.soft.skin;
}

PairArrays SoftBackend::pairs() {
  return {list_.size(), list_.first(), list_.second(), list_.history(), list_.touching()};
}

GrainArrays SoftBackend::grains(const GrainModel& model, GrainState& s) const {
  return {s.x.data(),        s.y.data(),  s.vx.data(), s.vy.data(),
          s.omega.data(),    vpx_.data(), vpy_.data(), model.radius.data(),
          invRadius_.data(), s.fx.data(), s.fy.data(), s.torque.data()};
}

void SoftBackend::attach(const GrainModel& model, GrainState& state, double c) {
  prepare(model, state);
  // Forces at the current positions; dt = 0: no slip accumulates at attach.
  std::fill(state.fx.begin(), state.fx.end(), 0.0);
  std::fill(state.fy.begin(), state.fy.end(), 0.0);
  std::fill(state.torque.begin(), state.torque.end(), 0.0);
  addCentralField(model, state, c);
  kernel_(params_, pairs(), grains(model, state), 0.0, totals_);
}

void SoftBackend::prepare(const GrainModel& model, const GrainState& state) {
  const std::size_t n = model.size();
  invRadius_.resize(n);
  for (std::size_t i = 0; i < n; ++i) invRadius_[i] = 1.0 / model.radius[i];
  const bool rotation =
      std::any_of(model.invInertia.begin(), model.invInertia.end(), [](double v) { return v > 0; });
  kernel_ = contactKernel(attractive_, rotation, trackSliding_);
  vpx_ = state.vx;
  vpy_ = state.vy;
  const double rMax = *std::max_element(model.radius.begin(), model.radius.end());
  list_.configure(skin_, rMax, n);
  list_.build(model, state);
}

// One velocity Verlet step (verlet.h), in its four stages.
void SoftBackend::step(const StepInput& in, const GrainModel& model, GrainState& s) {
  const std::size_t n = model.size();
  const bool timed = profile_ != nullptr;
  int stale = 0;
  {  // (1) opening kick, drift, the field force at the new positions
    StageTimer t(timed ? &profile_->integrateSeconds : nullptr);
    stale = kickDriftField(n, in.dt, in.fieldEnd, list_.staleLimit2(), model.invMass.data(),
                           model.invInertia.data(), model.mass.data(), list_.xBuild(),
                           list_.yBuild(), s.x.data(), s.y.data(), s.angle.data(), s.vx.data(),
                           s.vy.data(), s.omega.data(), s.fx.data(), s.fy.data(), s.torque.data(),
                           vpx_.data(), vpy_.data());
  }
  if (stale) {  // (2) rebuild the pairs once a grain has moved skin/2 since the last build
    StageTimer t(timed ? &profile_->neighborSeconds : nullptr);
    list_.build(model, s);
    if (timed) ++profile_->neighborBuilds;
  }
  {  // (3) contact forces over the listed pairs
    StageTimer t(timed ? &profile_->contactSeconds : nullptr);
    kernel_(params_, pairs(), grains(model, s), in.dt, totals_);
  }
  {  // (4) closing kick with the forces at t + dt
    StageTimer t(timed ? &profile_->integrateSeconds : nullptr);
    closingKick(n, 0.5 * in.dt, model.invMass.data(), model.invInertia.data(), s.fx.data(),
                s.fy.data(), s.torque.data(), s.vx.data(), s.vy.data(), s.omega.data());
  }
}

void SoftBackend::resetCounters() {
  totals_.contactSteps = 0;
  totals_.slidingSteps = 0;
  totals_.maxOverlapRatio = 0.0;
}

// Snapshot of the touching pairs from the current geometry and history: f_n with the current
// velocities, F_t = -k_t ξ (already capped at the last step), sliding when at the cap.
void SoftBackend::contacts(const GrainModel& model, const GrainState& s,
                           std::vector<ContactSample>& out) const {
  out.clear();
  const double* hist = list_.history();
  for (std::size_t k = 0; k < list_.size(); ++k) {
    const std::uint32_t i = list_.first()[k], j = list_.second()[k];
    const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
    const double d = std::hypot(dx, dy);
    const double delta = model.radius[i] + model.radius[j] - d;
    if (delta <= 0.0) continue;
    const double nx = dx / d, ny = dy / d;
    const double vn = (s.vx[i] - s.vx[j]) * nx + (s.vy[i] - s.vy[j]) * ny;
    const double fn = attractive_ ? Attractive::force(params_, delta, vn)
                                  : NeverAttractive::force(params_, delta, vn);
    const double ft = std::abs(params_.kt * hist[k]);
    out.push_back({i, j, fn, ft, ft >= params_.mu * fn * (1.0 - 1e-12)});
  }
}

double SoftBackend::contactEnergy(const GrainModel& model, const GrainState& s) const {
  // Springs store ½ k_n δ² + ½ k_t ξ² per touching pair.
  double e = 0.0;
  const double* hist = list_.history();
  for (std::size_t k = 0; k < list_.size(); ++k) {
    const std::uint32_t i = list_.first()[k], j = list_.second()[k];
    const double d = std::hypot(s.x[j] - s.x[i], s.y[j] - s.y[i]);
    const double delta = model.radius[i] + model.radius[j] - d;
    if (delta > 0.0) e += 0.5 * params_.kn * delta * delta + 0.5 * params_.kt * hist[k] * hist[k];
  }
  return e;
}

void SoftBackend::saveContacts(std::vector<ContactHistoryEntry>& out) const {
  out.clear();
  const double* hist = list_.history();
  for (std::size_t k = 0; k < list_.size(); ++k)
    if (list_.touching()[k]) out.push_back({list_.first()[k], list_.second()[k], hist[k]});
}

Status SoftBackend::restore(const GrainModel& model, const GrainState& state,
                            const std::vector<ContactHistoryEntry>& contacts,
                            const ContactTotals& counters) {
  // The touching flags and ξ are exactly what the saved list held: a pair touched at the last
  // force evaluation iff it overlapped at the saved positions, which are the positions here.
  prepare(model, state);
  double* hist = list_.history();
  std::size_t k = 0;
  for (const ContactHistoryEntry& c : contacts) {
    while (k < list_.size() &&
           (list_.first()[k] < c.i || (list_.first()[k] == c.i && list_.second()[k] < c.j)))
      ++k;
    if (k == list_.size() || list_.first()[k] != c.i || list_.second()[k] != c.j)
      return Error{"soft contact history names pair (" + std::to_string(c.i) + ", " +
                   std::to_string(c.j) + "), which is not near in the saved state"};
    hist[k] = c.xi;
    list_.touching()[k] = 1;
  }
  totals_ = counters;
  return okStatus();
}

std::unique_ptr<Backend> createSoftBackend(const SceneDef& scene) {
  return std::make_unique<SoftBackend>(scene);
}

}  // namespace rubble::sim::soft
