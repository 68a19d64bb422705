#include "sim/backends/soft/soft_backend.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "sim/backends/soft/departure_law.h"
#include "sim/backends/soft/sweeps.h"
#include "sim/backends/soft/verlet.h"
#include "sim/central_field.h"
#include "sim/step_profile.h"

namespace rubble::sim::soft {

SoftBackend::SoftBackend(const SceneDef& scene) {
  params_.kn = scene.contact.kn;
  params_.gamma = scene.contact.gamma;
  params_.kt = scene.kt();
  params_.mu = scene.contact.mu;
  attractive_ = scene.contact.attractiveDashpot;
  trackSliding_ = scene.soft.trackSliding;
  skin_ = scene.soft.skin;
  dt_ = scene.dt;
  threadsWanted_ = scene.soft.threads;
  torqueDamping_ = scene.departure.torqueDamping;
  forceDamping_ = scene.departure.forceDamping;
  departureLaw_ = std::make_unique<DepartureLaw>(departureLaw(scene));
  portableLaw_ = scene.departure.contactLaw();
}

SoftBackend::~SoftBackend() = default;

PairArrays SoftBackend::pairs() {
  return {list_.size(),     list_.first(),     list_.second(),      list_.history(),
          list_.touching(), radiusSum_.data(), invRadiusMax_.data()};
}

GrainArrays SoftBackend::grains(const GrainModel& model, GrainState& s) const {
  // The half-step velocities: the state's own during a step on one part (openPart), else ux_, uy_.
  const double* ux = inPlace() ? s.vx.data() : ux_.data();
  const double* uy = inPlace() ? s.vy.data() : uy_.data();
  return {s.x.data(),  s.y.data(),          ux,          uy,          uwr_.data(),    vpx_.data(),
          vpy_.data(), model.radius.data(), s.fx.data(), s.fy.data(), s.torque.data()};
}

void SoftBackend::attach(const GrainModel& model, GrainState& state, double c) {
  prepare(model, state);
  // Forces at the current positions; dt = 0: no slip accumulates at attach.
  std::fill(state.fx.begin(), state.fx.end(), 0.0);
  std::fill(state.fy.begin(), state.fy.end(), 0.0);
  std::fill(state.torque.begin(), state.torque.end(), 0.0);
  addCentralField(model, state, c);
  for (Part& part : parts_) snapshotIncoming(part);
  const PairArrays view = pairs();
  const GrainArrays g = grains(model, state);
  for (Part& part : parts_) {
    part.totals = totals_;
    pairLoop(part, view, g, 0.0);
  }
  combineTotals();
}

void SoftBackend::prepare(const GrainModel& model, const GrainState& state) {
  const std::size_t n = model.size();
  lookKnown_ = false;  // the state is new: no closing kick has looked at it
  invRadius_.resize(n);
  for (std::size_t i = 0; i < n; ++i) invRadius_[i] = 1.0 / model.radius[i];
  rotation_ =
      std::any_of(model.invInertia.begin(), model.invInertia.end(), [](double v) { return v > 0; });
  kernel_ = contactKernel(attractive_, rotation_, trackSliding_, isa_);
  // At attach the pair loop reads the velocities as they are: half-step = predicted = v.
  vpx_ = state.vx;
  vpy_ = state.vy;
  uwr_.resize(n);
  if (torqueDamping_ > 0.0) dtq_.resize(n);
  if (forceDamping_ > 0.0) {
    dfx_.resize(n);
    dfy_.resize(n);
  }
  for (std::size_t i = 0; i < n; ++i) uwr_[i] = state.omega[i] * model.radius[i];
  const double rMax = *std::max_element(model.radius.begin(), model.radius.end());
  list_.configure(skin_, rMax, n);
  margin_.resize(n);
  list_.build(model, state, margins(state.vx.data(), state.vy.data(), n));
  pairConstants(model);
  configureParts();
  if (!inPlace()) {  // the pair loop's half-step velocities at attach: v itself
    ux_ = state.vx;
    uy_ = state.vy;
    uw_ = state.omega;
  }
}

// The margins of a build (sim/neighbor_list.h): each grain's wide enough that at its speed now it
// does not cross it in kListSteps steps (|v_i| dt kListSteps), between kMinSkinShare of half the
// scene's soft.skin and half soft.skin itself. A pile at rest creeps while a few ejecta fly: thin
// margins for the creeping grains list far fewer pairs that do not touch, and the ejecta's wide
// ones (few neighbours out there) keep the list alive as long as one skin for all did. Any
// margins give the same bits: the list holds every pair that touches (a grain that outruns its
// margin triggers a rebuild) and keeps them in (i, j) order, and pairs that do not touch add
// nothing.
const double* SoftBackend::margins(const double* vx, const double* vy, std::size_t n) {
  constexpr double kListSteps = 1000.0;
  constexpr double kMinSkinShare = 0.2;
  const double largest = 0.5 * skin_, smallest = kMinSkinShare * largest;
  const double reach = dt_ * kListSteps;
  for (std::size_t i = 0; i < n; ++i)
    margin_[i] = std::clamp(std::sqrt(vx[i] * vx[i] + vy[i] * vy[i]) * reach, smallest, largest);
  return margin_.data();
}

void SoftBackend::useIsa(Isa isa) {
  isa_ = isaSupported(isa) ? isa : Isa::kSse2;
  kernel_ = contactKernel(attractive_, rotation_, trackSliding_, isa_);
}

void SoftBackend::usePortableLaw(bool on) {
  portableLaw_ = on || departureLaw_->gammaT > 0.0 || departureLaw_->muR > 0.0 ||
                 departureLaw_->slideReset;
}

// The one dispatch between the paper's kernels and the departures' portable pair loop.
void SoftBackend::pairLoop(Part& part, const PairArrays& view, const GrainArrays& g, double dt) {
  if (portableLaw_)
    departureForces(params_, *departureLaw_, attractive_, rotation_, view, part.view, g, dt,
                    part.totals);
  else
    kernel_(params_, view, part.view, g, dt, part.totals, part.scratch);
}

void SoftBackend::useBlockedStep(std::size_t fromGrains, std::size_t chunkGrains) {
  blockFrom_ = fromGrains;
  chunk_ = std::max<std::size_t>(1, chunkGrains);
  if (!parts_.empty() && !invRadius_.empty()) partition();  // the chunks for the new size
}

// The paper's law, no departure that acts in the sweeps, no drag, not profiling
// (the profile times the four stages), and parts large enough that their sweeps leave the cache.
bool SoftBackend::mayBlock(const StepInput& in) const {
  return partsBlockable() && !portableLaw_ && torqueDamping_ == 0.0 &&
         forceDamping_ == 0.0 && in.drag == 0.0 && !profile_;
}

bool SoftBackend::partsBlockable() const {
  return invRadius_.size() / std::max<std::size_t>(1, parts_.size()) >= blockFrom_;
}

void SoftBackend::useThreads(int threads) {
  threadsWanted_ = threads;
  partsWanted_ = 0;
  configureParts();
}

void SoftBackend::useParts(int parts, int threads) {
  partsWanted_ = std::max(1, parts);
  threadsWanted_ = std::clamp(threads, 1, partsWanted_);
  configureParts();
}

void SoftBackend::configureParts() {
  // Automatic (threads = 0): a part per 4000 grains at least. Below that a step is too short to
  // share: 2 threads measured 0.78-0.96x of one at 10^3 grains and 1.6-1.8x at 10^4
  // (docs/PERFORMANCE.md, session 5), so a 1000-grain pile steps on one.
  constexpr int kGrainsPerPart = 4000;
  const int useful = std::max<int>(1, static_cast<int>(invRadius_.size()) / kGrainsPerPart);
  const int threads = threadsWanted_ > 0 ? threadsWanted_ : resolveThreads(0, useful);
  const int parts = partsWanted_ > 0 ? partsWanted_ : threads;
  if (threads != this->threads())
    pool_ = threads > 1 ? std::make_unique<WorkerPool>(threads) : nullptr;
  parts_.resize(static_cast<std::size_t>(parts));
  // Separate half-step velocities only for several parts (openPart); at attach they hold v.
  if (inPlace()) {
    for (auto* u : {&ux_, &uy_, &uw_}) std::vector<double>().swap(*u);
  } else if (ux_.size() != invRadius_.size()) {
    ux_.assign(invRadius_.size(), 0.0);
    uy_.assign(invRadius_.size(), 0.0);
    uw_.assign(invRadius_.size(), 0.0);
  }
  if (!invRadius_.empty()) partition();
}

void SoftBackend::partition() {
  const std::size_t n = invRadius_.size(), count = list_.size(), parts = parts_.size();
  const std::uint32_t* first = list_.first();
  const std::uint32_t* second = list_.second();
  // Work of a part ~ its grains (the sweeps) + its pairs (the pair loop): cut where the sum of
  // both, counted in list order, crosses each part's share.
  const double total = static_cast<double>(n + count);
  std::vector<std::uint32_t>& bounds = bounds_;
  bounds.assign(parts + 1, 0);
  bounds[parts] = static_cast<std::uint32_t>(n);
  std::size_t k = 0;
  std::size_t t = 1;
  for (std::size_t i = 0; i < n && t < parts; ++i) {
    while (k < count && first[k] == i) ++k;
    if (static_cast<double>(i + 1 + k) >= total * static_cast<double>(t) / parts)
      bounds[t++] = static_cast<std::uint32_t>(i + 1);
  }
  for (; t < parts; ++t) bounds[t] = static_cast<std::uint32_t>(n);
  std::size_t pair = 0;
  for (std::size_t p = 0; p < parts; ++p) {
    Part& part = parts_[p];
    part.view.grainBegin = bounds[p];
    part.view.grainEnd = bounds[p + 1];
    part.view.pairBegin = pair;
    while (pair < count && first[pair] < part.view.grainEnd) ++pair;
    part.view.pairEnd = pair;
    part.incoming.clear();
  }
  if (parts > 1) {
    std::size_t owner = 0;  // the part holding first[k]: non-decreasing in k
    for (std::size_t q = 0; q < count; ++q) {
      while (first[q] >= bounds[owner + 1]) ++owner;
      if (second[q] < bounds[owner + 1]) continue;
      std::size_t target = owner + 1;
      while (second[q] >= bounds[target + 1]) ++target;
      parts_[target].incoming.push_back(static_cast<std::uint32_t>(q));
    }
  }
  for (Part& part : parts_)
    part.scratch.reserve(part.incoming.size() + part.view.pairEnd - part.view.pairBegin);
  if (partsBlockable()) chunkRows();  // blockedStep's chunks
}

void SoftBackend::pairConstants(const GrainModel& model) {
  const std::size_t count = list_.size();
  radiusSum_.resize(count);
  invRadiusMax_.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t i = list_.first()[k], j = list_.second()[k];
    radiusSum_[k] = model.radius[i] + model.radius[j];
    invRadiusMax_[k] = std::max(invRadius_[i], invRadius_[j]);
  }
}

void SoftBackend::snapshotIncoming(Part& part) {
  const std::size_t m = part.incoming.size();
  part.incomingHistory.resize(m);
  part.incomingTouching.resize(m);
  for (std::size_t s = 0; s < m; ++s) {
    part.incomingHistory[s] = list_.history()[part.incoming[s]];
    part.incomingTouching[s] = list_.touching()[part.incoming[s]];
  }
  part.view.incoming = part.incoming.data();
  part.view.incomingCount = m;
  part.view.incomingHistory = part.incomingHistory.data();
  part.view.incomingTouching = part.incomingTouching.data();
}

void SoftBackend::combineTotals() {
  std::int64_t contacts = 0, sliding = 0;
  for (const Part& part : parts_) {
    contacts += part.totals.contacts;
    sliding += part.totals.sliding;
  }
  totals_.contacts = contacts;
  totals_.contactSteps += contacts;
  if (trackSliding_) {
    totals_.sliding = sliding;
    totals_.slidingSteps += sliding;
  }
  for (const Part& part : parts_)  // in part order: the first pair in list order keeps the max
    if (part.totals.maxOverlapRatio > totals_.maxOverlapRatio) {
      totals_.maxOverlapRatio = part.totals.maxOverlapRatio;
      totals_.worstI = part.totals.worstI;
      totals_.worstJ = part.totals.worstJ;
    }
}

// Stage (1) of part p: opening kick, drift, the field force at the new positions; and the copy of
// the part's incoming pair state, which no part writes before stage (3).
void SoftBackend::openPart(int p, const StepInput& in, const GrainModel& model, GrainState& s) {
  Part& part = parts_[static_cast<std::size_t>(p)];
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = profile_ ? Clock::now() : Clock::time_point{};
  const std::size_t begin = part.view.grainBegin, end = part.view.grainEnd;
  const double* im = model.invMass.data() + begin;
  const double* ij = model.invInertia.data() + begin;
  const double* mass = model.mass.data() + begin;
  const double* xb = list_.xBuild() + begin;
  const double* yb = list_.yBuild() + begin;
  const double* rad = model.radius.data() + begin;
  const double* lim2 = list_.staleLimit2() + begin;
  if (torqueDamping_ > 0.0)  // eq. D2 on τ(t) with ω(t), in place: the kick zeroes τ after use
    dampTorques(end - begin, torqueDamping_, s.omega.data() + begin, s.torque.data() + begin,
                s.torque.data() + begin);
  if (forceDamping_ > 0.0) {  // eq. D7 on F(t) with v(t), in place: the sweep replaces F after use
    dampForces(end - begin, forceDamping_, s.vx.data() + begin, s.fx.data() + begin,
               s.fx.data() + begin);
    dampForces(end - begin, forceDamping_, s.vy.data() + begin, s.fy.data() + begin,
               s.fy.data() + begin);
  }
  // One part: the half-step velocities go into the state's (in place); several: into ux_, uy_,
  // uw_, so that v(t) -> v(t + dt) in one part's closing kick cannot meet another part's reads.
  const bool inPlace = this->inPlace();
  double* ux = inPlace ? nullptr : ux_.data() + begin;
  double* uy = inPlace ? nullptr : uy_.data() + begin;
  double* uw = inPlace ? nullptr : uw_.data() + begin;
  if (in.drag > 0.0) {
    auto* sweep = inPlace ? &kickDriftFieldDrag<true> : &kickDriftFieldDrag<false>;
    part.stale = sweep(end - begin, in.dt, in.fieldEnd, in.drag, lim2, im, ij, mass,
                       model.inertia.data() + begin, xb, yb, rad, s.vx.data() + begin,
                       s.vy.data() + begin, s.omega.data() + begin, s.x.data() + begin,
                       s.y.data() + begin, s.angle.data() + begin, ux, uy, uw,
                       uwr_.data() + begin, s.fx.data() + begin, s.fy.data() + begin,
                       s.torque.data() + begin, vpx_.data() + begin, vpy_.data() + begin);
  } else {
    const Sweep a = sweepArrays(list_, begin, end, in, model, s, ux, uy, uw, uwr_.data(),
                                vpx_.data(), vpy_.data());
    part.stale = openSweepFor(isa_, inPlace, a);
  }
  snapshotIncoming(part);
  if (profile_) part.openSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
}

// Stages (3) and (4) of part p: contact forces over the part's pairs, then the closing kick of
// its grains (their forces are complete: no other part adds to them).
void SoftBackend::closePart(int p, const StepInput& in, const GrainModel& model, GrainState& s) {
  Part& part = parts_[static_cast<std::size_t>(p)];
  // The clock only when profiling (3 reads a step were 0.7 % of a run's samples, perf).
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = profile_ ? Clock::now() : Clock::time_point{};
  part.totals = totals_;
  pairLoop(part, pairs(), grains(model, s), in.dt);
  const Clock::time_point t1 = profile_ ? Clock::now() : Clock::time_point{};
  const std::size_t begin = part.view.grainBegin, end = part.view.grainEnd;
  if (mayBlock(in))  // the next step may run blocked if it cannot rebuild: look ahead
    part.lookStale = closeRangeLooking(begin, end, in.dt, model, s);
  else
    kickRange(begin, end, in, model, s);
  if (profile_) {
    part.contactSeconds = std::chrono::duration<double>(t1 - t0).count();
    part.kickSeconds = std::chrono::duration<double>(Clock::now() - t1).count();
  }
}

// The closing kick of grains [begin, end) without the look-ahead (mayBlock false: damping, drag,
// departures, profiling or small parts).
void SoftBackend::kickRange(std::size_t begin, std::size_t end, const StepInput& in,
                            const GrainModel& model, GrainState& s) {
  // eq. D2 on τ(t + dt) with the half-step ω, into a copy: s.torque keeps the contacts' torque
  // (the next opening kick damps it with ω(t + dt); the energy ledger and contacts() read it)
  const double* torque = s.torque.data() + begin;
  const bool inPlace = this->inPlace();
  if (torqueDamping_ > 0.0) {
    const double* half = (inPlace ? s.omega.data() : uw_.data()) + begin;  // ω(t + dt/2)
    dampTorques(end - begin, torqueDamping_, half, torque, dtq_.data() + begin);
    torque = dtq_.data() + begin;
  }
  const double* forceX = s.fx.data() + begin;  // eq. D7 likewise, with the half-step velocity
  const double* forceY = s.fy.data() + begin;
  if (forceDamping_ > 0.0) {
    const double* hx = (inPlace ? s.vx.data() : ux_.data()) + begin;  // v(t + dt/2)
    const double* hy = (inPlace ? s.vy.data() : uy_.data()) + begin;
    dampForces(end - begin, forceDamping_, hx, forceX, dfx_.data() + begin);
    dampForces(end - begin, forceDamping_, hy, forceY, dfy_.data() + begin);
    forceX = dfx_.data() + begin;
    forceY = dfy_.data() + begin;
  }
  const Kick a{end - begin,
               0.5 * in.dt,
               model.invMass.data() + begin,
               model.invInertia.data() + begin,
               forceX,
               forceY,
               torque,
               inPlace ? nullptr : ux_.data() + begin,
               inPlace ? nullptr : uy_.data() + begin,
               inPlace ? nullptr : uw_.data() + begin,
               s.vx.data() + begin,
               s.vy.data() + begin,
               s.omega.data() + begin};
  closeSweepFor(isa_, inPlace, a);
}

// One velocity Verlet step (verlet.h) in its four stages, the parts of (1) and of (3)-(4) on the
// worker threads; or, when the last closing kick saw that no rebuild comes, the blocked step
// (blocked_step.cpp). With several threads, the wall time of (3)-(4) goes to the profile's
// contact and integration fields in the ratio of the parts' own times.
void SoftBackend::step(const StepInput& in, const GrainModel& model, GrainState& s) {
  if (mayBlock(in) && lookKnown_ && !lookStale_ && lookDt_ == in.dt) {
    blockedStep(in, model, s);
    combineTotals();
    noteLook(in);
    return;
  }
  {  // (1) opening kick, drift, the field force at the new positions
    StageTimer t(profile_ ? &profile_->integrateSeconds : nullptr);
    forEachPart([&](int p) { openPart(p, in, model, s); });
  }
  bool stale = false;
  for (const Part& part : parts_) stale = stale || part.stale;
  if (stale) {  // (2) rebuild the pairs once a grain has moved skin/2 since the last build
    StageTimer t(profile_ ? &profile_->neighborSeconds : nullptr);
    dt_ = in.dt;
    const double* ux = inPlace() ? s.vx.data() : ux_.data();  // v(t + dt/2)
    const double* uy = inPlace() ? s.vy.data() : uy_.data();
    list_.build(model, s, margins(ux, uy, model.size()));
    pairConstants(model);
    partition();
    for (Part& part : parts_) snapshotIncoming(part);
    if (profile_) ++profile_->neighborBuilds;
  }
  {  // (3) contact forces, (4) closing kick
    using Clock = std::chrono::steady_clock;
    const Clock::time_point t0 = profile_ ? Clock::now() : Clock::time_point{};
    forEachPart([&](int p) { closePart(p, in, model, s); });
    if (profile_) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      double contact = 0.0, kick = 0.0, busiest = 0.0;
      for (const Part& part : parts_) {
        contact += part.contactSeconds;
        kick += part.kickSeconds;
        busiest = std::max(busiest, part.openSeconds + part.contactSeconds + part.kickSeconds);
      }
      profile_->partBusySeconds += busiest;
      const double share = contact + kick > 0.0 ? contact / (contact + kick) : 1.0;
      profile_->contactSeconds += wall * share;
      profile_->integrateSeconds += wall * (1.0 - share);
    }
  }
  combineTotals();
  noteLook(in);
}

void SoftBackend::forEachPart(const std::function<void(int)>& job) {
  const int parts = static_cast<int>(parts_.size());
  if (pool_)
    pool_->forEach(parts, job);
  else
    for (int p = 0; p < parts; ++p) job(p);
}

// What the parts' closing kicks saw of the next drift (closePart, blockedStep).
void SoftBackend::noteLook(const StepInput& in) {
  lookKnown_ = mayBlock(in);
  lookStale_ = 0;
  for (const Part& part : parts_) lookStale_ |= part.lookStale;
  lookDt_ = in.dt;
}

std::size_t SoftBackend::memoryBytes() const {
  std::size_t bytes = list_.memoryBytes();
  for (const auto* v :
       {&invRadius_, &vpx_, &vpy_, &ux_, &uy_, &uw_, &uwr_, &margin_, &radiusSum_, &invRadiusMax_})
    bytes += v->capacity() * sizeof(double);
  for (const Part& part : parts_)
    bytes += part.incoming.capacity() * sizeof(std::uint32_t) +
             part.incomingHistory.capacity() * sizeof(double) + part.incomingTouching.capacity() +
             part.scratch.memoryBytes();
  return bytes;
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
    out.push_back({i, j, fn, ft, ft >= params_.mu * std::max(fn, 0.0) * (1.0 - 1e-12)});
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
