#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/central_field.h"
#include "sim/observables.h"
#include "sim/placement.h"

namespace rubble::sim {
namespace {

constexpr std::int64_t kHealthEvery = 16;    // steps between finite/overlap checks
constexpr std::int64_t kEnergyEvery = 2000;  // steps between energy-growth checks
constexpr std::int64_t kRestEvery = 100;     // steps between rest checks

std::string describeStep(const World& w) {
  std::ostringstream os;
  os << "step " << w.stepsTaken() << " (t = " << w.time() << " s, period " << w.period() << ")";
  return os.str();
}

}  // namespace

std::int64_t stepsPerPeriodOf(const SceneDef& scene) {
  const BackendInfo* backend = findBackend(scene.backend);
  const double wanted = backend ? backend->timeStep(scene) : scene.dt;
  // Whole steps per period so that every quake starts on a step boundary.
  return std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::ceil(scene.quake.period / wanted - 1e-9)));
}

double autoAsteroidRadius(const GrainModel& model, double packingFraction) {
  double area = 0.0;
  for (double r : model.radius) area += r * r;
  return std::sqrt(area / packingFraction);
}

Result<std::unique_ptr<World>> World::create(const SceneDef& scene) {
  GrainModel model = drawGrains(scene);
  GrainState state = placeOnRings(scene, model);
  return create(scene, std::move(model), std::move(state));
}

Result<std::unique_ptr<World>> World::build(const SceneDef& scene, GrainModel model,
                                            GrainState state, std::unique_ptr<Backend> backend) {
  if (model.size() != state.size() || model.size() == 0)
    return Error{"the world needs at least one grain and a state for every grain"};
  if (scene.departure.spinDrag > 0.0 && scene.backend != "soft")
    return Error{"departure.spin_drag is implemented for the soft backend only (backend '" +
                 scene.backend + "' keeps its own spins)"};
  if (scene.departure.torqueDamping > 0.0 && scene.backend != "soft")
    return Error{"departure.torque_damping is implemented for the soft backend only (backend '" +
                 scene.backend + "' integrates its own spins)"};
  {  // the other departures (docs/FLYWHEELS.md D3-D8) live in the soft backend and World too
    const DepartureDef& d = scene.departure;
    const char* on = d.tangentialDamping > 0.0 ? "departure.tangential_damping"
                     : d.rollingFriction > 0.0 ? "departure.rolling_friction"
                     : d.slideReset            ? "departure.slide_reset"
                     : d.spinReset             ? "departure.spin_reset"
                     : d.forceDamping > 0.0    ? "departure.force_damping"
                     : d.inertiaRule != "grain" ? "departure.inertia_rule"
                                                : nullptr;
    if (on && scene.backend != "soft")
      return Error{std::string(on) + " is implemented for the soft backend only (backend '" +
                   scene.backend + "' has its own contact law and integrator)"};
    if (d.inertiaRule != "grain" && d.inertiaRule != "reference")
      return Error{"departure.inertia_rule must be \"grain\" or \"reference\", not \"" +
                   d.inertiaRule + "\""};
  }
  if (!backend) {
    auto made = createBackend(scene);
    if (!made) return made.error();
    backend = std::move(made.value());
  } else if (!findBackend(scene.backend)) {
    return Error{"unknown backend '" + scene.backend + "': its time step is not known"};
  }
  std::unique_ptr<World> w(
      new World(scene, std::move(model), std::move(state), std::move(backend)));
  return w;
}

Result<std::unique_ptr<World>> World::create(const SceneDef& scene, GrainModel model,
                                             GrainState state) {
  return create(scene, std::move(model), std::move(state), nullptr);
}

Result<std::unique_ptr<World>> World::create(const SceneDef& scene, GrainModel model,
                                             GrainState state, std::unique_ptr<Backend> backend) {
  auto w = build(scene, std::move(model), std::move(state), std::move(backend));
  if (w) (*w)->stateChanged();
  return w;
}

Result<std::unique_ptr<World>> World::fromState(const SceneDef& scene, GrainModel model,
                                                const WorldState& state) {
  if (state.grains.size() != model.size())
    return Error{"the saved state holds " + std::to_string(state.grains.size()) +
                 " grains, the model " + std::to_string(model.size())};
  // The model must be one the scene could have drawn (sim/placement.h): its populations and
  // radius ranges. A saved state of 3 grains must not continue a 1000-grain scene.
  std::size_t large = 0;
  for (std::size_t i = 0; i < model.size(); ++i) {
    const bool isLarge = model.large[i] != 0;
    large += isLarge ? 1 : 0;
    const double lo = isLarge ? scene.grains.largeMin : scene.grains.smallMin;
    const double hi = isLarge ? scene.grains.largeMax : scene.grains.smallMax;
    if (!(model.radius[i] >= lo && model.radius[i] <= hi))
      return Error{"the saved grain " + std::to_string(i) + " has radius " +
                   std::to_string(model.radius[i]) + ", outside its scene's range [" +
                   std::to_string(lo) + ", " + std::to_string(hi) + "]"};
  }
  if (model.size() != static_cast<std::size_t>(scene.grainCount()) ||
      large != static_cast<std::size_t>(scene.grains.nLarge))
    return Error{"the saved state holds " + std::to_string(model.size()) + " grains (" +
                 std::to_string(large) + " large), its scene " +
                 std::to_string(scene.grainCount()) +
                 " (grains.n_large = " + std::to_string(scene.grains.nLarge) + ")"};
  auto w = build(scene, std::move(model), state.grains, nullptr);
  if (!w) return w;
  if (Status s = (*w)->restore(state); !s) return s.error();
  return w;
}

WorldState World::save() const {
  WorldState s;
  s.clock = {period_, stepInPeriod_, stepsTaken_, integratedInPeriod_, skippedRest_};
  s.grains = state_;
  backend_->saveContacts(s.contacts);
  s.counters = backend_->totals();
  return s;
}

Status World::restore(const WorldState& s) {
  const std::size_t n = model_.size();
  const GrainState& g = s.grains;
  for (const auto* v : {&g.x, &g.y, &g.vx, &g.vy, &g.angle, &g.omega, &g.fx, &g.fy, &g.torque})
    if (v->size() != n)
      return Error{"the saved state has an array of " + std::to_string(v->size()) +
                   " grains where the world has " + std::to_string(n)};
  // A saved state comes from a file: whatever its checksum says, it must be one a World can be
  // in (every value finite; the counters' worst pair a pair of this world, since the health
  // check indexes the grains with it).
  for (const auto* v : {&g.x, &g.y, &g.vx, &g.vy, &g.angle, &g.omega, &g.fx, &g.fy, &g.torque})
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite((*v)[i]))
        return Error{"the saved state of grain " + std::to_string(i) + " is not finite"};
  const ContactTotals& t = s.counters;
  if (t.worstI >= n || t.worstJ >= n || !(t.maxOverlapRatio >= 0.0) || t.contacts < 0 ||
      t.sliding < 0 || t.contactSteps < 0 || t.slidingSteps < 0)
    return Error{"the saved contact counters do not fit this world of " + std::to_string(n) +
                 " grains"};
  const WorldClock& c = s.clock;
  if (c.period < 0 || c.stepInPeriod < 0 || c.stepInPeriod > stepsPerPeriod_ ||
      c.integratedInPeriod < 0 || c.integratedInPeriod > c.stepInPeriod || c.stepsTaken < 0)
    return Error{"the saved clock (period " + std::to_string(c.period) + ", step " +
                 std::to_string(c.stepInPeriod) + ") does not fit this world's " +
                 std::to_string(stepsPerPeriod_) + " steps per period"};
  const WorldState before = save();
  if (Status st = backend_->restore(model_, g, s.contacts, s.counters); !st) {
    (void)backend_->restore(model_, before.grains, before.contacts, before.counters);
    return st.error();
  }
  state_ = g;
  period_ = c.period;
  stepInPeriod_ = c.stepInPeriod;
  stepsTaken_ = c.stepsTaken;
  integratedInPeriod_ = c.integratedInPeriod;
  skippedRest_ = c.skippedRest;
  energyCheckArmed_ = false;  // the growth check compares two samples of one stretch of stepping
  failure_.clear();
  return okStatus();
}

World::World(const SceneDef& scene, GrainModel model, GrainState state, std::unique_ptr<Backend> b)
    : scene_(scene),
      model_(std::move(model)),
      state_(std::move(state)),
      backend_(std::move(b)),
      schedule_(scene.quake.period, scene.quake.duration) {
  if (scene_.field.rAst > 0.0) {
    rAst_ = scene_.field.rAst;
    rAstRule_ = "scene value";
  } else {
    rAst_ = autoAsteroidRadius(model_, scene_.field.packingFraction);
    std::ostringstream os;
    os << "auto: sqrt(sum R_i^2 / " << scene_.field.packingFraction << ")";
    rAstRule_ = os.str();
  }
  gain_ = scene_.field.g / rAst_;
  stepsPerPeriod_ = stepsPerPeriodOf(scene_);
  dt_ = scene_.quake.period / static_cast<double>(stepsPerPeriod_);
}

double World::time() const {
  return static_cast<double>(period_) * scene_.quake.period +
         static_cast<double>(stepInPeriod_) * dt_;
}

double World::fieldCoefficient(double t) const {
  if (t <= 0.0) return -schedule_.sign(0.0) * gain_;
  return -schedule_.meanSign(std::max(0.0, t - 0.5 * dt_), t) * gain_;
}

double World::fieldSample(double t) const {
  return -schedule_.meanSign(t - 0.5 * dt_, t + 0.5 * dt_) * gain_;
}

void World::stateChanged() {
  backend_->attach(model_, state_, fieldSample(time()));
  energyCheckArmed_ = false;
}

RelaxReport World::relaxInitialOverlaps() {
  const RelaxReport r = relaxOverlaps(scene_, model_, state_, scene_.init.relaxOverlap);
  if (r.iterations > 0) stateChanged();
  return r;
}

void World::setClock(std::int64_t period, std::int64_t stepInPeriod, std::int64_t stepsTaken) {
  period_ = period;
  stepInPeriod_ = stepInPeriod;
  integratedInPeriod_ = stepInPeriod;
  stepsTaken_ = stepsTaken;
  energyCheckArmed_ = false;
}

void World::setProfiling(bool on) {
  profiling_ = on;
  if (on) profile_ = StepProfile{};
  backend_->setProfile(on ? &profile_ : nullptr);
}

StepOutcome World::step() {
  const StageTimer whole(profiling_ ? &profile_.stepSeconds : nullptr);
  if (stepInPeriod_ >= stepsPerPeriod_) {  // (1) open the next period
    ++period_;
    stepInPeriod_ = 0;
    skippedRest_ = false;
    integratedInPeriod_ = 0;
    backend_->resetCounters();
    backend_->beginPeriod(model_, state_);
    energyCheckArmed_ = false;
    if (scene_.departure.spinReset && scene_.quake.duration > 0.0)  // a quake starts: eq. D6
      std::fill(state_.omega.begin(), state_.omega.end(), 0.0);
    if (scene_.field.towardCentreOfMass() && !removeCentreOfMassMode()) return StepOutcome::Failed;
  }
  const double t = time();
  if (scene_.rest.detect && stepInPeriod_ % kRestEvery == 0 && atRest()) {  // (2) rest skip
    stepInPeriod_ = stepsPerPeriod_;
    skippedRest_ = true;
    return StepOutcome::PeriodEnd;
  }
  StepInput in;  // (3) the field for this step, -s g/R_ast averaged as each scheme samples it
  in.dt = dt_;
  in.fieldEnd = fieldSample(t + dt_);
  in.fieldMean = -schedule_.meanSign(t, t + dt_) * gain_;
  in.drag = period_ == 0 ? scene_.init.collapseDamping : 0.0;
  backend_->step(in, model_, state_);  // (4)
  if (scene_.departure.spinDrag > 0.0) {  // departure.spin_drag: ω ← ω e^{-c dt} (FLYWHEELS.md D1)
    const double decay = std::exp(-scene_.departure.spinDrag * dt_);
    for (double& w : state_.omega) w *= decay;
  }
  if (profiling_) ++profile_.steps;
  ++stepInPeriod_;  // (5)
  ++stepsTaken_;
  ++integratedInPeriod_;
  if (stepsTaken_ % kHealthEvery == 0 || stepInPeriod_ == stepsPerPeriod_) {  // (6)
    if (!checkHealth()) return StepOutcome::Failed;
  }
  return stepInPeriod_ == stepsPerPeriod_ ? StepOutcome::PeriodEnd : StepOutcome::Advanced;
}

// field.centre = "com": a field toward the pile's centre of mass, m_i r̈_i = c m_i (r_i − r_cm)
// + contacts, gives the relative motion q_i = r_i − r_cm the same equation as the field toward O
// (r̈_cm = c r_cm there, and the contacts cancel in the sum), so the two differ only in the
// centre-of-mass mode (docs/PHYSICS.md). That mode is removed here: the pile is moved so that its
// centre of mass is at O and at rest, and the field part of each stored force, c m_i r_i, follows
// the move (c = the field sample the forces were computed with). Positions, velocities and forces
// change by the mode's size only (rounding, 1e-14 m), the contact history not at all.
bool World::removeCentreOfMassMode() {
  WorldState s = save();
  const CentreOfMass com = centreOfMass(model_, s.grains);
  const double c = fieldSample(time());
  GrainState& g = s.grains;
  for (std::size_t i = 0; i < model_.size(); ++i) {
    g.x[i] -= com.x;
    g.y[i] -= com.y;
    g.vx[i] -= com.vx;
    g.vy[i] -= com.vy;
    g.fx[i] -= c * model_.mass[i] * com.x;
    g.fy[i] -= c * model_.mass[i] * com.y;
  }
  // The arrays, clock and history save() gave, so restore() should not refuse them; if a backend
  // ever does, the run stops with its reason rather than stepping on a state it did not take.
  if (Status r = restore(s); !r) {
    failure_ = describeStep(*this) + ": field.centre = com could not move the pile to O: " +
               r.error().message;
    return false;
  }
  return true;
}

bool World::atRest() const {
  const double sinceQuake =
      static_cast<double>(stepInPeriod_) * dt_ - (period_ >= 1 ? scene_.quake.duration : 0.0);
  if (sinceQuake < scene_.rest.minSettle) return false;
  const double n = static_cast<double>(model_.size());
  // Translation only: grains with a large J* keep spinning in place long after the pile is still.
  return translationalEnergy(model_, state_) / n < scene_.rest.keThreshold &&
         maxSpeed(state_) < scene_.rest.speedThreshold;
}

bool World::checkHealth() {
  // Non-finite state: one reduction over positions and velocities (NaN and inf propagate).
  double sum = 0.0;
  for (std::size_t i = 0; i < model_.size(); ++i)
    sum += state_.x[i] + state_.y[i] + state_.vx[i] + state_.vy[i] + state_.omega[i];
  if (!std::isfinite(sum)) {
    std::size_t bad = 0;
    while (bad < model_.size() && std::isfinite(state_.x[bad] + state_.y[bad] + state_.vx[bad] +
                                                state_.vy[bad] + state_.omega[bad]))
      ++bad;
    std::ostringstream os;
    os << describeStep(*this) << ": grain " << bad << " has a non-finite position or velocity; "
       << "likely cause: dt = " << dt_ << " s is past a stability limit (rubble check SCENE)";
    failure_ = os.str();
    return false;
  }
  const ContactTotals totals = backend_->totals();
  if (totals.maxOverlapRatio > scene_.health.maxOverlap) {
    std::ostringstream os;
    const std::uint32_t i = totals.worstI, j = totals.worstJ;
    const double closing = std::hypot(state_.vx[i] - state_.vx[j], state_.vy[i] - state_.vy[j]);
    os << describeStep(*this) << ": grains " << i << " and " << j << " overlap by "
       << totals.maxOverlapRatio
       << " of the smaller radius (limit health.max_overlap = " << scene_.health.maxOverlap
       << "), relative speed " << closing << " m/s; likely cause: ";
    // A field radius far inside the pile's own makes the field (g/R_ast per metre from O)
    // throw the grains together at speeds no k_n holds: name it before k_n and dt.
    const double own = autoAsteroidRadius(model_, scene_.field.packingFraction);
    if (scene_.field.rAst > 0.0 && rAst_ < 0.5 * own)
      os << "field.r_ast = " << rAst_ << " m is far below the pile's own radius, " << own
         << " m (sqrt(sum R_i^2 / field.packing_fraction)): the field F = m g r / R_ast throws "
            "the grains together faster than k_n can stop them (leave field.r_ast = \"auto\" "
            "or raise it)";
    else
      os << "an impact too fast for k_n (the overlap of a collision at speed v is "
            "v sqrt(m_eff/k_n)), or dt past its limit (rubble check SCENE)";
    failure_ = os.str();
    return false;
  }
  // Energy growth: outside quakes the field is constant and contacts only dissipate, so the
  // mechanical energy may only fall (up to the integrator's bounded fluctuation).
  const double t = time();
  const bool calm = schedule_.sign(t) > 0.0 && schedule_.sign(t - kEnergyEvery * dt_) > 0.0 &&
                    t >= kEnergyEvery * dt_;
  if (stepsTaken_ % kEnergyEvery == 0) {
    if (!calm) {
      energyCheckArmed_ = false;
    } else {
      const Energies e = energies();
      const double scale = e.kinetic() + e.contact;
      if (energyCheckArmed_ &&
          e.total() - energyAtCheck_ >
              scene_.health.energyGrowth * (scaleAtCheck_ + scale) + 1e-9 * std::abs(e.field)) {
        std::ostringstream os;
        os << describeStep(*this) << ": mechanical energy grew from " << energyAtCheck_ << " to "
           << e.total() << " J outside a quake; likely cause: dt past the rotational or "
           << "normal stability limit (rubble check SCENE)";
        failure_ = os.str();
        return false;
      }
      energyAtCheck_ = e.total();
      scaleAtCheck_ = scale;
      energyCheckArmed_ = true;
    }
  }
  return true;
}

Energies World::energies() const {
  Energies e;
  e.translational = translationalEnergy(model_, state_);
  e.rotational = rotationalEnergy(model_, state_);
  e.field = centralFieldEnergy(model_, state_, fieldCoefficient(time()));
  e.contact = backend_->contactEnergy(model_, state_);
  return e;
}

}  // namespace rubble::sim
