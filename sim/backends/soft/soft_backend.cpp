#include "sim/backends/soft/soft_backend.h"

#include <algorithm>
#include <cmath>

#include "sim/central_field.h"

namespace rubble::sim::soft {

// Contact forces over the neighbour list, added to state.fx/fy/torque. dt = 0 at attach (no
// slip accumulates, contacts found then count as established).
//
// Geometry: n = (r_j - r_i)/|r_j - r_i|, t̂ = (-n_y, n_x), overlap δ = R_i + R_j - |r_j - r_i|.
// Normal: approach speed v_n = (v_i - v_j)·n from the predicted velocities v(t+dt) ≈
// v(t+dt/2) + a(t) dt/2 (second-order accurate, where the half-step velocity would lag the
// dashpot by dt/2). Tangential: relative contact-point velocity
// v_t = (v_i - v_j)·t̂ + ω_i R_i + ω_j R_j at the half step, the velocity that moved the grains,
// so ξ += v_t dt is the slip over the step. Forces on i: -f_n n + F_t t̂; on j the opposite;
// torques R_i F_t on i and R_j F_t on j (both signs follow from r × F with levers ±R n).
// Contact start and (attractive law) end are sampled impulse-exactly: see onsetTime().
template <class Normal, bool kRotation, bool kSliding>
void contactForces(SoftBackend& b, const GrainModel& model, GrainState& s, double dt) {
  const ContactParams p = b.params_;
  const std::size_t pairs = b.list_.size();
  const std::uint32_t* first = b.list_.first();
  const std::uint32_t* second = b.list_.second();
  double* hist = b.list_.history();
  std::uint8_t* touch = b.list_.touching();
  const double* x = s.x.data();
  const double* y = s.y.data();
  const double* vx = s.vx.data();
  const double* vy = s.vy.data();
  const double* w = s.omega.data();
  const double* vpx = b.vpx_.data();
  const double* vpy = b.vpy_.data();
  const double* rad = model.radius.data();
  const double* invR = b.invRadius_.data();
  double* fx = s.fx.data();
  double* fy = s.fy.data();
  double* tq = s.torque.data();
  const bool stepping = dt > 0.0;
  const double invDt = stepping ? 1.0 / dt : 0.0;
  std::int64_t touching = 0, sliding = 0;
  double maxRatio = b.totals_.maxOverlapRatio;
  for (std::size_t k = 0; k < pairs; ++k) {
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
      b.totals_.worstI = i;
      b.totals_.worstJ = j;
    }
  }
  b.totals_.contacts = touching;
  b.totals_.contactSteps += touching;
  if constexpr (kSliding) {
    b.totals_.sliding = sliding;
    b.totals_.slidingSteps += sliding;
  }
  b.totals_.maxOverlapRatio = maxRatio;
}

namespace {

// The kernel table: normal law × rotation on/off × sliding bookkeeping on/off.
template <class Normal>
SoftBackend::ForceKernel pick(bool rotation, bool sliding) {
  if (rotation)
    return sliding ? &contactForces<Normal, true, true> : &contactForces<Normal, true, false>;
  return sliding ? &contactForces<Normal, false, true> : &contactForces<Normal, false, false>;
}

}  // namespace

SoftBackend::SoftBackend(const SceneDef& scene) {
  params_.kn = scene.contact.kn;
  params_.gamma = scene.contact.gamma;
  params_.kt = scene.kt();
  params_.mu = scene.contact.mu;
  attractive_ = scene.contact.attractiveDashpot;
  trackSliding_ = scene.soft.trackSliding;
  skin_ = scene.soft.skin;
}

void SoftBackend::attach(const GrainModel& model, GrainState& state, double c) {
  prepare(model, state);
  computeForces(model, state, c, 0.0);  // no slip accumulates at attach
}

void SoftBackend::prepare(const GrainModel& model, const GrainState& state) {
  const std::size_t n = model.size();
  invRadius_.resize(n);
  for (std::size_t i = 0; i < n; ++i) invRadius_[i] = 1.0 / model.radius[i];
  const bool rotation =
      std::any_of(model.invInertia.begin(), model.invInertia.end(), [](double v) { return v > 0; });
  kernel_ = attractive_ ? pick<Attractive>(rotation, trackSliding_)
                        : pick<NeverAttractive>(rotation, trackSliding_);
  vpx_ = state.vx;
  vpy_ = state.vy;
  vpw_ = state.omega;
  const double rMax = *std::max_element(model.radius.begin(), model.radius.end());
  list_.configure(skin_, rMax, n);
  list_.build(model, state);
}

void SoftBackend::computeForces(const GrainModel& model, GrainState& state, double c, double dt) {
  std::fill(state.fx.begin(), state.fx.end(), 0.0);
  std::fill(state.fy.begin(), state.fy.end(), 0.0);
  std::fill(state.torque.begin(), state.torque.end(), 0.0);
  addCentralField(model, state, c);
  kernel_(*this, model, state, dt);
}

namespace {

// The O(n) sweeps of one velocity Verlet step, as functions of restrict-qualified arrays so the
// compiler vectorises them (GCC honours restrict reliably on parameters, not on locals).

// Kick by dt/2, drift by dt, predicted velocity v + a dt for the dashpot, and the field force
// c m r at the new positions that starts the new force sum. Returns whether a grain has moved
// more than the list's skin/2 (an OR reduction vectorises; a max over doubles would not).
int kickDriftField(std::size_t n, double dt, double c, double limit2, const double* __restrict im,
                   const double* __restrict ij, const double* __restrict mass,
                   const double* __restrict xb, const double* __restrict yb, double* __restrict x,
                   double* __restrict y, double* __restrict th, double* __restrict vx,
                   double* __restrict vy, double* __restrict w, double* __restrict fx,
                   double* __restrict fy, double* __restrict tq, double* __restrict vpx,
                   double* __restrict vpy, double* __restrict vpw) {
  const double h = 0.5 * dt;
  int stale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = fx[i] * im[i], ay = fy[i] * im[i], al = tq[i] * ij[i];
    vpx[i] = vx[i] + dt * ax;
    vpy[i] = vy[i] + dt * ay;
    vpw[i] = w[i] + dt * al;
    const double ux = vx[i] + h * ax, uy = vy[i] + h * ay, uw = w[i] + h * al;
    vx[i] = ux;
    vy[i] = uy;
    w[i] = uw;
    const double nx = x[i] + dt * ux, ny = y[i] + dt * uy;
    x[i] = nx;
    y[i] = ny;
    th[i] += dt * uw;
    const double ex = nx - xb[i], ey = ny - yb[i];
    stale |= ex * ex + ey * ey > limit2;
    fx[i] = centralFieldForce(c, mass[i], nx);
    fy[i] = centralFieldForce(c, mass[i], ny);
    tq[i] = 0.0;
  }
  return stale;
}

// Closing kick by dt/2 with the new forces.
void closingKick(std::size_t n, double h, const double* __restrict im, const double* __restrict ij,
                 const double* __restrict fx, const double* __restrict fy,
                 const double* __restrict tq, double* __restrict vx, double* __restrict vy,
                 double* __restrict w) {
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += h * fx[i] * im[i];
    vy[i] += h * fy[i] * im[i];
    w[i] += h * tq[i] * ij[i];
  }
}

}  // namespace

// Velocity Verlet (paper §II): v(t+dt/2) = v + a dt/2; r(t+dt) = r + v(t+dt/2) dt; forces at
// r(t+dt); v(t+dt) = v(t+dt/2) + a(t+dt) dt/2. Rotation likewise with α = τ/J.
void SoftBackend::step(const StepInput& in, const GrainModel& model, GrainState& s) {
  const std::size_t n = model.size();
  const int stale = kickDriftField(
      n, in.dt, in.fieldEnd, list_.staleLimit2(), model.invMass.data(), model.invInertia.data(),
      model.mass.data(), list_.xBuild(), list_.yBuild(), s.x.data(), s.y.data(), s.angle.data(),
      s.vx.data(), s.vy.data(), s.omega.data(), s.fx.data(), s.fy.data(), s.torque.data(),
      vpx_.data(), vpy_.data(), vpw_.data());
  if (stale) list_.build(model, s);
  kernel_(*this, model, s, in.dt);
  closingKick(n, 0.5 * in.dt, model.invMass.data(), model.invInertia.data(), s.fx.data(),
              s.fy.data(), s.torque.data(), s.vx.data(), s.vy.data(), s.omega.data());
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
