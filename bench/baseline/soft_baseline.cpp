// BASELINE, NOT THE SOLVER: see soft_baseline.h. A frozen copy of sim/backends/soft and
// sim/neighbor_list as they were before the speed work (git: the commit that added this file),
// gathered into one file; only the Backend interface it implements may follow the solver's.

#include "baseline/soft_baseline.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/central_field.h"

namespace rubble::bench::baseline {
namespace {

using namespace rubble::sim;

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
inline double onsetTime(double delta, double vn, double dt) {
  return (vn > 0.0 && delta < vn * dt) ? delta / vn : dt;
}

/// Result of the Cundall tangential spring for one step.
struct Tangential {
  double force;  ///< F_t along t̂ = (-n_y, n_x) on grain i [N]
  double xi;     ///< updated tangential displacement ξ [m]
  bool sliding;  ///< at the Coulomb limit
};

/// Cundall spring with Coulomb cap (paper eq. 2 with min for max): trial F_t = -k_t ξ; if
/// |k_t ξ| >= μ f_n the contact slides, |F_t| = μ f_n and ξ is shortened to match. ξ lies along
/// the current tangent, so storing it as a scalar turns it with the contact normal.
inline Tangential cundall(const ContactParams& p, double xi, double fn) {
  const double trial = -p.kt * xi;
  const double limit = p.mu * fn;
  if (std::abs(trial) >= limit) {
    const double f = std::copysign(limit, trial);
    return {f, -f / p.kt, true};
  }
  return {trial, xi, false};
}

/// The pairs the kernel walks: a view of the neighbour list's arrays, each of length count.
struct PairArrays {
  std::size_t count = 0;                  ///< listed pairs (typ. 3 per grain at rest)
  const std::uint32_t* first = nullptr;   ///< grain i of each pair, i < j, sorted by (i, j)
  const std::uint32_t* second = nullptr;  ///< grain j of each pair
  double* history = nullptr;              ///< tangential displacement ξ [m], updated
  std::uint8_t* touching = nullptr;       ///< 1 if the pair overlapped at the last step, updated
};

/// The grain arrays the kernel reads, and the force sums it adds to; each of length n.
struct GrainArrays {
  const double* x = nullptr;          ///< position at t + dt [m]
  const double* y = nullptr;          ///< position at t + dt [m]
  const double* vx = nullptr;         ///< half-step velocity v(t + dt/2) [m/s] (tangential slip)
  const double* vy = nullptr;         ///< half-step velocity v(t + dt/2) [m/s]
  const double* omega = nullptr;      ///< half-step angular velocity [rad/s]
  const double* vpx = nullptr;        ///< predicted velocity v(t + dt) [m/s] (dashpot)
  const double* vpy = nullptr;        ///< predicted velocity v(t + dt) [m/s]
  const double* radius = nullptr;     ///< R_i [m]
  const double* invRadius = nullptr;  ///< 1/R_i [1/m]
  double* fx = nullptr;               ///< force sum [N], added to
  double* fy = nullptr;               ///< force sum [N], added to
  double* torque = nullptr;           ///< torque sum [N m], added to
};

/// Opening kick by dt/2, drift by dt, the predicted velocity v + a dt for the dashpot, and the
/// field force c m r at the new positions, which starts the new force sum (torque zeroed).
/// Returns nonzero if a grain is now more than √limit2 [m] from its position at the last list
/// build (xb, yb): then the neighbour list is stale. An OR reduction vectorises; a max would not.
inline int kickDriftField(std::size_t n, double dt, double c, double limit2,
                          const double* __restrict im, const double* __restrict ij,
                          const double* __restrict mass, const double* __restrict xb,
                          const double* __restrict yb, double* __restrict x, double* __restrict y,
                          double* __restrict th, double* __restrict vx, double* __restrict vy,
                          double* __restrict w, double* __restrict fx, double* __restrict fy,
                          double* __restrict tq, double* __restrict vpx, double* __restrict vpy) {
  const double h = 0.5 * dt;
  int stale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = fx[i] * im[i], ay = fy[i] * im[i], al = tq[i] * ij[i];
    vpx[i] = vx[i] + dt * ax;
    vpy[i] = vy[i] + dt * ay;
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

/// Closing kick by h = dt/2 with the forces and torques at t + dt.
inline void closingKick(std::size_t n, double h, const double* __restrict im,
                        const double* __restrict ij, const double* __restrict fx,
                        const double* __restrict fy, const double* __restrict tq,
                        double* __restrict vx, double* __restrict vy, double* __restrict w) {
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += h * fx[i] * im[i];
    vy[i] += h * fy[i] * im[i];
    w[i] += h * tq[i] * ij[i];
  }
}

class NeighborList {
 public:
  /// skin [m] (typ. 0.3); maxRadius = largest R_i [m], fixes the cell size 2 maxRadius + skin.
  void configure(double skin, double maxRadius, std::size_t grainCount);
  /// Squared displacement beyond which a grain may miss a pair: (skin/2)² [m²]. The backend
  /// tracks max |r - r_build|² while it drifts the grains and rebuilds past this.
  double staleLimit2() const { return 0.25 * skin_ * skin_; }
  /// Positions at the last build [m], length n.
  const double* xBuild() const { return xBuild_.data(); }
  const double* yBuild() const { return yBuild_.data(); }
  /// Rebuilds the pairs with |r_j - r_i| < R_i + R_j + skin, carrying each surviving pair's
  /// tangential history and touching flag over. Allocation-free once the buffers have grown to the
  /// pile's needs.
  void build(const GrainModel& model, const GrainState& state);
  /// Number of pairs.
  std::size_t size() const { return first_.size(); }
  /// Rebuilds since configure().
  std::int64_t builds() const { return builds_; }

  const std::uint32_t* first() const { return first_.data(); }
  const std::uint32_t* second() const { return second_.data(); }
  double* history() { return history_.data(); }
  const double* history() const { return history_.data(); }
  std::uint8_t* touching() { return touching_.data(); }
  const std::uint8_t* touching() const { return touching_.data(); }

 private:
  std::uint64_t bucketOf(std::int64_t cx, std::int64_t cy) const;

  double skin_ = 0.3;
  double cell_ = 1.0;
  std::int64_t builds_ = 0;
  std::vector<std::uint32_t> first_, second_;  // pair (i, j), i < j, sorted; length P
  std::vector<double> history_;                // tangential displacement ξ [m]; length P
  std::vector<std::uint8_t> touching_;         // 1 if the pair overlapped at the last step; P
  std::vector<std::uint32_t> oldFirst_, oldSecond_;
  std::vector<double> oldHistory_;
  std::vector<std::uint8_t> oldTouching_;
  std::vector<double> xBuild_, yBuild_;      // positions at the last build [m]; length n
  std::vector<std::int64_t> cellX_, cellY_;  // cell of each grain; length n
  std::vector<std::uint32_t> bucketStart_;   // CSR over hash buckets; length buckets + 1
  std::vector<std::uint32_t> bucketGrains_;  // grains sorted by bucket, ascending index; n
  std::vector<std::uint32_t> candidates_;    // scratch for one row
  unsigned shift_ = 60;                      // 64 - log2(bucket count)
};

std::int64_t cellIndex(double v, double cell) {
  const double c = std::floor(v / cell);
  // A non-finite or absurd coordinate goes to one far cell; the World's health check reports it.
  if (!(std::abs(c) < 4e15)) return 0x7fffffffffffLL;
  return static_cast<std::int64_t>(c);
}

void NeighborList::configure(double skin, double maxRadius, std::size_t grainCount) {
  skin_ = skin;
  cell_ = 2.0 * maxRadius + skin;
  builds_ = 0;
  std::uint64_t buckets = 16;
  shift_ = 60;
  while (buckets < 2 * grainCount) {
    buckets *= 2;
    --shift_;
  }
  bucketStart_.assign(buckets + 1, 0);
  bucketGrains_.assign(grainCount, 0);
  cellX_.assign(grainCount, 0);
  cellY_.assign(grainCount, 0);
  xBuild_.assign(grainCount, 0.0);
  yBuild_.assign(grainCount, 0.0);
  const std::size_t guess = 8 * grainCount;  // ~3 contacts + skin neighbours per grain
  for (auto* v : {&first_, &second_, &oldFirst_, &oldSecond_}) {
    v->clear();
    v->reserve(guess);
  }
  history_.clear();
  history_.reserve(guess);
  oldHistory_.clear();
  oldHistory_.reserve(guess);
  touching_.clear();
  touching_.reserve(guess);
  oldTouching_.clear();
  oldTouching_.reserve(guess);
  candidates_.reserve(64);
}

std::uint64_t NeighborList::bucketOf(std::int64_t cx, std::int64_t cy) const {
  // Fibonacci hashing: the top bits of a multiplicative hash are well mixed (the low and middle
  // bits of a product depend only on the low bits of its factors).
  const auto ux = static_cast<std::uint64_t>(cx), uy = static_cast<std::uint64_t>(cy);
  return ((ux * 0x9E3779B97F4A7C15ULL) ^ uy) * 0xC2B2AE3D27D4EB4FULL >> shift_;
}

void NeighborList::build(const GrainModel& model, const GrainState& state) {
  const std::size_t n = model.size();
  ++builds_;
  first_.swap(oldFirst_);
  second_.swap(oldSecond_);
  history_.swap(oldHistory_);
  touching_.swap(oldTouching_);
  first_.clear();
  second_.clear();
  history_.clear();
  touching_.clear();

  // Counting sort of grains into hash buckets; ascending index inside each bucket.
  std::fill(bucketStart_.begin(), bucketStart_.end(), 0u);
  for (std::size_t i = 0; i < n; ++i) {
    cellX_[i] = cellIndex(state.x[i], cell_);
    cellY_[i] = cellIndex(state.y[i], cell_);
    ++bucketStart_[bucketOf(cellX_[i], cellY_[i]) + 1];
    xBuild_[i] = state.x[i];
    yBuild_[i] = state.y[i];
  }
  for (std::size_t b = 1; b < bucketStart_.size(); ++b) bucketStart_[b] += bucketStart_[b - 1];
  {
    // bucketStart_[b] is used as a fill cursor, then restored by the shift below.
    for (std::size_t i = 0; i < n; ++i)
      bucketGrains_[bucketStart_[bucketOf(cellX_[i], cellY_[i])]++] = static_cast<std::uint32_t>(i);
    for (std::size_t b = bucketStart_.size() - 1; b > 0; --b) bucketStart_[b] = bucketStart_[b - 1];
    bucketStart_[0] = 0;
  }

  std::size_t old = 0;  // merge cursor into the previous (sorted) pair list
  const std::size_t oldSize = oldFirst_.size();
  for (std::size_t i = 0; i < n; ++i) {
    candidates_.clear();
    const double xi = state.x[i], yi = state.y[i], ri = model.radius[i];
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const std::int64_t cx = cellX_[i] + dx, cy = cellY_[i] + dy;
        const std::uint64_t b = bucketOf(cx, cy);
        for (std::uint32_t k = bucketStart_[b]; k < bucketStart_[b + 1]; ++k) {
          const std::uint32_t j = bucketGrains_[k];
          if (j <= i || cellX_[j] != cx || cellY_[j] != cy) continue;  // hash collisions
          const double ex = state.x[j] - xi, ey = state.y[j] - yi;
          const double cut = ri + model.radius[j] + skin_;
          if (ex * ex + ey * ey < cut * cut) candidates_.push_back(j);
        }
      }
    }
    std::sort(candidates_.begin(), candidates_.end());
    for (std::uint32_t j : candidates_) {
      while (old < oldSize && (oldFirst_[old] < i || (oldFirst_[old] == i && oldSecond_[old] < j)))
        ++old;
      const bool kept = old < oldSize && oldFirst_[old] == i && oldSecond_[old] == j;
      first_.push_back(static_cast<std::uint32_t>(i));
      second_.push_back(j);
      history_.push_back(kept ? oldHistory_[old] : 0.0);
      touching_.push_back(kept ? oldTouching_[old] : 0);
    }
  }
}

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

using Kernel = void (*)(const ContactParams&, const PairArrays&, const GrainArrays&, double,
                        ContactTotals&);

template <class Normal>
Kernel pick(bool rotation, bool sliding) {
  if (rotation)
    return sliding ? &contactForces<Normal, true, true> : &contactForces<Normal, true, false>;
  return sliding ? &contactForces<Normal, false, true> : &contactForces<Normal, false, false>;
}

class BaselineSoftBackend final : public Backend {
 public:
  explicit BaselineSoftBackend(const SceneDef& scene);
  std::string_view name() const override { return "soft-baseline"; }
  void attach(const GrainModel& model, GrainState& state, double c) override;
  void step(const StepInput& in, const GrainModel& model, GrainState& state) override;
  void contacts(const GrainModel& model, const GrainState& state,
                std::vector<ContactSample>& out) const override;
  ContactTotals totals() const override { return totals_; }
  void resetCounters() override;
  double contactEnergy(const GrainModel& model, const GrainState& state) const override;
  void saveContacts(std::vector<ContactHistoryEntry>& out) const override;
  Status restore(const GrainModel& model, const GrainState& state,
                 const std::vector<ContactHistoryEntry>& contacts,
                 const ContactTotals& counters) override;
  void setProfile(StepProfile*) override {}

 private:
  /// The pair kernel's view of the neighbour list.
  PairArrays pairs();
  /// The pair kernel's view of the grain arrays.
  GrainArrays grains(const GrainModel& model, GrainState& state) const;
  /// What attach() and restore() both derive from the grains: radii, kernel, neighbour list.
  void prepare(const GrainModel& model, const GrainState& state);

  ContactParams params_;
  bool attractive_ = false;
  bool trackSliding_ = true;
  double skin_ = 0.3;
  Kernel kernel_ = nullptr;
  NeighborList list_;
  ContactTotals totals_;
  std::vector<double> invRadius_;  // 1/R_i [1/m]; length n
  std::vector<double> vpx_, vpy_;  // predicted v(t+dt) for the dashpot [m/s]; length n
};

}  // namespace

BaselineSoftBackend::BaselineSoftBackend(const SceneDef& scene) {
  params_.kn = scene.contact.kn;
  params_.gamma = scene.contact.gamma;
  params_.kt = scene.kt();
  params_.mu = scene.contact.mu;
  attractive_ = scene.contact.attractiveDashpot;
  trackSliding_ = scene.soft.trackSliding;
  skin_ = scene.soft.skin;
}

PairArrays BaselineSoftBackend::pairs() {
  return {list_.size(), list_.first(), list_.second(), list_.history(), list_.touching()};
}

GrainArrays BaselineSoftBackend::grains(const GrainModel& model, GrainState& s) const {
  return {s.x.data(),        s.y.data(),  s.vx.data(), s.vy.data(),
          s.omega.data(),    vpx_.data(), vpy_.data(), model.radius.data(),
          invRadius_.data(), s.fx.data(), s.fy.data(), s.torque.data()};
}

void BaselineSoftBackend::attach(const GrainModel& model, GrainState& state, double c) {
  prepare(model, state);
  // Forces at the current positions; dt = 0: no slip accumulates at attach.
  std::fill(state.fx.begin(), state.fx.end(), 0.0);
  std::fill(state.fy.begin(), state.fy.end(), 0.0);
  std::fill(state.torque.begin(), state.torque.end(), 0.0);
  addCentralField(model, state, c);
  kernel_(params_, pairs(), grains(model, state), 0.0, totals_);
}

void BaselineSoftBackend::prepare(const GrainModel& model, const GrainState& state) {
  const std::size_t n = model.size();
  invRadius_.resize(n);
  for (std::size_t i = 0; i < n; ++i) invRadius_[i] = 1.0 / model.radius[i];
  const bool rotation =
      std::any_of(model.invInertia.begin(), model.invInertia.end(), [](double v) { return v > 0; });
  kernel_ = attractive_ ? pick<Attractive>(rotation, trackSliding_)
                        : pick<NeverAttractive>(rotation, trackSliding_);
  vpx_ = state.vx;
  vpy_ = state.vy;
  const double rMax = *std::max_element(model.radius.begin(), model.radius.end());
  list_.configure(skin_, rMax, n);
  list_.build(model, state);
}

void BaselineSoftBackend::step(const StepInput& in, const GrainModel& model, GrainState& s) {
  const std::size_t n = model.size();
  const int stale = kickDriftField(n, in.dt, in.fieldEnd, list_.staleLimit2(), model.invMass.data(),
                                   model.invInertia.data(), model.mass.data(), list_.xBuild(),
                                   list_.yBuild(), s.x.data(), s.y.data(), s.angle.data(),
                                   s.vx.data(), s.vy.data(), s.omega.data(), s.fx.data(),
                                   s.fy.data(), s.torque.data(), vpx_.data(), vpy_.data());
  if (stale) list_.build(model, s);
  kernel_(params_, pairs(), grains(model, s), in.dt, totals_);
  closingKick(n, 0.5 * in.dt, model.invMass.data(), model.invInertia.data(), s.fx.data(),
              s.fy.data(), s.torque.data(), s.vx.data(), s.vy.data(), s.omega.data());
}

void BaselineSoftBackend::resetCounters() {
  totals_.contactSteps = 0;
  totals_.slidingSteps = 0;
  totals_.maxOverlapRatio = 0.0;
}

// Snapshot of the touching pairs from the current geometry and history: f_n with the current
// velocities, F_t = -k_t ξ (already capped at the last step), sliding when at the cap.
void BaselineSoftBackend::contacts(const GrainModel& model, const GrainState& s,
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

double BaselineSoftBackend::contactEnergy(const GrainModel& model, const GrainState& s) const {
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

void BaselineSoftBackend::saveContacts(std::vector<ContactHistoryEntry>& out) const {
  out.clear();
  const double* hist = list_.history();
  for (std::size_t k = 0; k < list_.size(); ++k)
    if (list_.touching()[k]) out.push_back({list_.first()[k], list_.second()[k], hist[k]});
}

Status BaselineSoftBackend::restore(const GrainModel& model, const GrainState& state,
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

std::unique_ptr<Backend> makeBaselineSoftBackend(const SceneDef& scene) {
  return std::make_unique<BaselineSoftBackend>(scene);
}

}  // namespace rubble::bench::baseline
