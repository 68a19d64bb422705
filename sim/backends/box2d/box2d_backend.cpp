#include "sim/backends/box2d/box2d_backend.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "sim/central_field.h"
#include "sim/contact_restitution.h"

namespace rubble::sim::box2d {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Angle in [-π, π] equal to a modulo 2π.
double wrapAngle(double a) { return a - kTwoPi * std::round(a / kTwoPi); }

std::uint32_t grainOf(b2Fixture* f) {  // b2Body::GetUserData has no const overload in 2.4.1
  return static_cast<std::uint32_t>(f->GetBody()->GetUserData().pointer);
}

// Box2D mixes restitution by max() and takes it from the fixtures; the scene's restitution is a
// property of the pair (it depends on m_eff), so it is set on each contact when it starts to
// touch. BeginContact rather than PreSolve: the value depends on the pair's masses only, it
// persists on the contact (b2Contact::SetRestitution), and BeginContact runs in Collide before
// the solver reads it, so once per touch is enough.
class RestitutionListener final : public b2ContactListener {
 public:
  void configure(const SceneDef& scene, const std::vector<double>& mass) {
    scene_ = &scene;
    mass_ = &mass;
  }
  void BeginContact(b2Contact* contact) override {
    const std::uint32_t i = grainOf(contact->GetFixtureA());
    const std::uint32_t j = grainOf(contact->GetFixtureB());
    contact->SetRestitution(static_cast<float>(pairRestitution(*scene_, (*mass_)[i], (*mass_)[j])));
  }

 private:
  const SceneDef* scene_ = nullptr;
  const std::vector<double>* mass_ = nullptr;
};

class Box2dBackend final : public Backend {
 public:
  explicit Box2dBackend(const SceneDef& scene) : scene_(scene) {}
  std::string_view name() const override { return "box2d"; }
  void attach(const GrainModel& model, GrainState& state, double c) override;
  void step(const StepInput& in, const GrainModel& model, GrainState& state) override;
  void contacts(const GrainModel&, const GrainState&,
                std::vector<ContactSample>& out) const override {
    out = samples_;
  }
  ContactTotals totals() const override { return totals_; }
  void resetCounters() override;
  void beginPeriod(const GrainModel& model, GrainState& state) override { build(model, state); }
  void setProfile(StepProfile* profile) override { profile_ = profile; }
  double contactEnergy(const GrainModel&, const GrainState&) const override { return 0.0; }
  void saveContacts(std::vector<ContactHistoryEntry>& out) const override { out.clear(); }
  Status restore(const GrainModel& model, const GrainState& state,
                 const std::vector<ContactHistoryEntry>& contacts,
                 const ContactTotals& counters) override;

 private:
  void build(const GrainModel& model, const GrainState& state);
  void readContacts(const GrainModel& model, GrainState& state, double dt);

  SceneDef scene_;
  std::vector<double> mass_;      // m_i [kg] for the listener; length n
  RestitutionListener listener_;  // declared before world_: it must outlive it
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> bodies_;         // body of grain i; length n
  std::vector<float> lastAngle_;        // Box2D's angle of grain i after the last step [rad]
  std::vector<ContactSample> samples_;  // touching contacts after the last step
  ContactTotals totals_;
  StepProfile* profile_ = nullptr;  // stage times go here when profiling is on
};

// At creation and whenever the state was edited: a fresh b2World, forces and counters.
void Box2dBackend::attach(const GrainModel& model, GrainState& state, double c) {
  build(model, state);
  samples_.clear();
  std::fill(state.fx.begin(), state.fx.end(), 0.0);
  std::fill(state.fy.begin(), state.fy.end(), 0.0);
  std::fill(state.torque.begin(), state.torque.end(), 0.0);
  addCentralField(model, state, c);  // no contact impulses before the first step
  totals_ = ContactTotals{};
}

// A fresh b2World from the canonical state alone. Box2D's own state (contacts, warm-starting
// impulses, broad-phase tree) is then a function of the GrainState, so rebuilding at every
// period start (beginPeriod) makes a run resumed from a period-end checkpoint bit-identical to
// the uninterrupted one. The cost: each period's first step starts without warm starting, as
// the quake begins (a rebuild in the 1000-grain reference pile at t = 11.7 s left its largest
// overlap at 0.0119 R and its kinetic-energy trend unchanged over the next steps).
// The contact samples and counts of the last step are kept: they describe this configuration.
void Box2dBackend::build(const GrainModel& model, const GrainState& state) {
  const std::size_t n = model.size();
  mass_ = model.mass;
  bodies_.assign(n, nullptr);
  lastAngle_.assign(n, 0.0f);
  world_.reset();  // bodies and contacts of the old world go before the new one is built
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));  // the field comes from the World
  world_->SetAllowSleeping(false);      // a sleeping body drops applied forces (ApplyForce)
  world_->SetContinuousPhysics(false);  // TOI only acts on bullets/static pairs: none here
  world_->SetWarmStarting(true);
  listener_.configure(scene_, mass_);
  world_->SetContactListener(&listener_);
  for (std::size_t i = 0; i < n; ++i) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(static_cast<float>(state.x[i]), static_cast<float>(state.y[i]));
    // Box2D's angle is a float that accumulates; keep it within [-π, π] and accumulate the
    // World's angle in double (see step()).
    bd.angle = static_cast<float>(wrapAngle(state.angle[i]));
    bd.linearVelocity.Set(static_cast<float>(state.vx[i]), static_cast<float>(state.vy[i]));
    bd.angularVelocity = static_cast<float>(state.omega[i]);
    bd.allowSleep = false;
    bd.fixedRotation = model.invInertia[i] == 0.0;  // J* = ∞
    bd.userData.pointer = static_cast<uintptr_t>(i);
    b2Body* body = world_->CreateBody(&bd);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(model.radius[i]);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density =
        static_cast<float>(model.mass[i] / (std::numbers::pi * model.radius[i] * model.radius[i]));
    fd.friction = static_cast<float>(scene_.contact.mu);  // mixed as √(μ μ) = μ
    fd.restitution = 0.0f;  // the pair's value is set per contact (RestitutionListener)
    fd.restitutionThreshold = static_cast<float>(scene_.box2d.restitutionThreshold);
    body->CreateFixture(&fd);
    // Mass data after the fixture (CreateFixture recomputes it from density): m_i and J_i of
    // the scene exactly, about the centre. A fixed-rotation body ignores I.
    b2MassData md;
    md.mass = static_cast<float>(model.mass[i]);
    md.center.SetZero();
    md.I = bd.fixedRotation ? 0.0f : static_cast<float>(model.inertia[i]);
    body->SetMassData(&md);
    bodies_[i] = body;
    lastAngle_[i] = body->GetAngle();
  }
}

// One b2World::Step (semi-implicit Euler: v += h F/m, contact impulses, x += h v, position
// correction). Phases: (1) the field at the start positions through the shared kernel, with
// the step's mean coefficient (first-order scheme); (2) Box2D step; (3) copy positions,
// velocities and angle increments back into the canonical state; (4) contact statistics.
void Box2dBackend::step(const StepInput& in, const GrainModel& model, GrainState& s) {
  const std::size_t n = model.size();
  const bool timed = profile_ != nullptr;
  {
    StageTimer t(timed ? &profile_->integrateSeconds : nullptr);
    std::fill(s.fx.begin(), s.fx.end(), 0.0);
    std::fill(s.fy.begin(), s.fy.end(), 0.0);
    addCentralField(model, s, in.fieldMean);  // (1)
    if (in.drag > 0.0)  // the damped initial collapse: -β m v at the step's start
      for (std::size_t i = 0; i < n; ++i) {
        s.fx[i] -= in.drag * model.mass[i] * s.vx[i];
        s.fy[i] -= in.drag * model.mass[i] * s.vy[i];
      }
    for (std::size_t i = 0; i < n; ++i)
      bodies_[i]->ApplyForceToCenter(
          b2Vec2(static_cast<float>(s.fx[i]), static_cast<float>(s.fy[i])), false);
  }
  {
    double solver = 0.0;
    {
      StageTimer t(timed ? &solver : nullptr);
      world_->Step(static_cast<float>(in.dt), scene_.box2d.velocityIterations,  // (2)
                   scene_.box2d.positionIterations);
    }
    if (timed) {  // Box2D's own profile [ms] splits its step: pair finding, then the solver
      const b2Profile& p = world_->GetProfile();
      const double pairs = std::min(solver, 1e-3 * (p.collide + p.broadphase));
      profile_->neighborSeconds += pairs;
      profile_->contactSeconds += solver - pairs;
    }
  }
  {
    StageTimer t(timed ? &profile_->integrateSeconds : nullptr);
    for (std::size_t i = 0; i < n; ++i) {  // (3)
      b2Body* b = bodies_[i];
      const b2Vec2 p = b->GetPosition();
      const b2Vec2 v = b->GetLinearVelocity();
      s.x[i] = p.x;
      s.y[i] = p.y;
      s.vx[i] = v.x;
      s.vy[i] = v.y;
      s.omega[i] = b->GetAngularVelocity();
      const float a = b->GetAngle();
      s.angle[i] += static_cast<double>(a) - static_cast<double>(lastAngle_[i]);
      if (std::abs(a) > std::numbers::pi_v<float>) {
        // Rewind Box2D's angle by whole turns so its float keeps ~1e-7 rad resolution; for a
        // circle this moves nothing (AABB and contacts unchanged).
        b->SetTransform(p, static_cast<float>(wrapAngle(a)));
        lastAngle_[i] = b->GetAngle();
      } else {
        lastAngle_[i] = a;
      }
    }
    std::fill(s.fx.begin(), s.fx.end(), 0.0);
    std::fill(s.fy.begin(), s.fy.end(), 0.0);
    std::fill(s.torque.begin(), s.torque.end(), 0.0);
    addCentralField(model, s, in.fieldEnd);  // the field at the new positions, as state.fx means
  }
  StageTimer t(timed ? &profile_->contactSeconds : nullptr);
  readContacts(model, s, in.dt);  // (4), adds the contact forces
}

// Contact statistics from Box2D's own contact data after the step. Only touching contacts
// count (Box2D keeps a contact for every overlapping AABB pair). The impulses read from the
// manifold are those the solver stored for warm starting and reported to PostSolve
// (b2Island::Solve: StoreImpulses, then Report). Per contact:
//   overlap δ = -separation of the world manifold at the new positions, ratio δ / min(R_i, R_j);
//   forces f_n = λ_n / dt, F_t = λ_t / dt (impulse over the step);
//   sliding when λ_n > 0 and |λ_t| >= (1 - kSlidingTolerance) μ λ_n: Box2D clamps the friction
//   impulse to μ λ_n, with λ_n from the previous iteration, so a sliding contact sits at that
//   bound to within the last iteration's change of λ_n.
void Box2dBackend::readContacts(const GrainModel& model, GrainState& s, double dt) {
  samples_.clear();
  const double mu = scene_.contact.mu;
  const double invDt = 1.0 / dt;
  std::int64_t touching = 0, sliding = 0;
  double maxRatio = totals_.maxOverlapRatio;
  for (b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    const b2Manifold* m = c->GetManifold();
    if (m->pointCount < 1) continue;
    b2WorldManifold wm;
    c->GetWorldManifold(&wm);
    const std::uint32_t a = grainOf(c->GetFixtureA());
    const std::uint32_t b = grainOf(c->GetFixtureB());
    const double ln = m->points[0].normalImpulse;
    const double lt = m->points[0].tangentImpulse;
    const bool slides = ln > 0.0 && std::abs(lt) >= (1.0 - kSlidingTolerance) * mu * ln;
    // Impulse on B: P = λ_n n + λ_t t with t = (n_y, -n_x) (Box2D's b2Cross(n, 1)); A gets -P.
    const double nx = wm.normal.x, ny = wm.normal.y;
    const double px = (ln * nx + lt * ny) * invDt, py = (ln * ny - lt * nx) * invDt;
    const b2Vec2 ca = c->GetFixtureA()->GetBody()->GetPosition();
    const b2Vec2 cb = c->GetFixtureB()->GetBody()->GetPosition();
    const double rax = wm.points[0].x - ca.x, ray = wm.points[0].y - ca.y;
    const double rbx = wm.points[0].x - cb.x, rby = wm.points[0].y - cb.y;
    s.fx[a] -= px;
    s.fy[a] -= py;
    s.torque[a] -= rax * py - ray * px;
    s.fx[b] += px;
    s.fy[b] += py;
    s.torque[b] += rbx * py - rby * px;
    ++touching;
    sliding += slides;
    const double ratio =
        -static_cast<double>(wm.separations[0]) / std::min(model.radius[a], model.radius[b]);
    if (ratio > maxRatio) {
      maxRatio = ratio;
      totals_.worstI = std::min(a, b);
      totals_.worstJ = std::max(a, b);
    }
    samples_.push_back({std::min(a, b), std::max(a, b), ln * invDt, std::abs(lt) * invDt, slides});
  }
  totals_.contacts = touching;
  totals_.sliding = sliding;
  totals_.contactSteps += touching;
  totals_.slidingSteps += sliding;
  totals_.maxOverlapRatio = maxRatio;
}

void Box2dBackend::resetCounters() {
  totals_.contactSteps = 0;
  totals_.slidingSteps = 0;
  totals_.maxOverlapRatio = 0.0;
}

Status Box2dBackend::restore(const GrainModel& model, const GrainState& state,
                             const std::vector<ContactHistoryEntry>& contacts,
                             const ContactTotals& counters) {
  // Box2D's contacts and warm-start impulses are rebuilt from the grains at every period start
  // (beginPeriod), so only a period-end state continues bit for bit; nothing else is kept.
  if (!contacts.empty())
    return Error{"the box2d backend keeps no contact history, but the saved state holds " +
                 std::to_string(contacts.size()) + " contacts of it"};
  build(model, state);
  samples_.clear();  // as after attach: the next step samples the contacts again
  totals_ = counters;
  return okStatus();
}

}  // namespace

double pairRestitution(const SceneDef& scene, double mi, double mj) {
  const double e = linearContact(scene.contact.kn, scene.contact.gamma, effectiveMass(mi, mj),
                                 scene.contact.attractiveDashpot)
                       .restitution;
  // linearContact() covers underdamped pairs, γ < 2√(k_n m_eff) (every pair of the paper's
  // scene); an overdamped pair barely bounces, so it is mapped to a dead contact.
  return std::isfinite(e) ? std::clamp(e, 0.0, 1.0) : 0.0;
}

std::unique_ptr<Backend> createBox2dBackend(const SceneDef& scene) {
  return std::make_unique<Box2dBackend>(scene);
}

}  // namespace rubble::sim::box2d
