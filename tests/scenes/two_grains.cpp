#include "scenes/two_grains.h"

namespace rubble::scenes {

sim::Result<std::unique_ptr<sim::World>> loneGrain(const sim::SceneDef& base, double x0,
                                                   double omega0) {
  sim::SceneDef s = base;
  s.quake.duration = 0.0;
  sim::GrainModel m;
  m.add(0.5, false, 1.0, 1.0);
  sim::GrainState st;
  st.resize(1);
  st.x = {x0};
  st.omega = {omega0};
  return sim::World::create(s, std::move(m), std::move(st));
}

sim::Result<std::unique_ptr<sim::World>> headOnPair(const sim::SceneDef& base, const HeadOn& h) {
  sim::SceneDef s = base;
  s.field.g = 0.0;
  s.field.rAst = 1.0;
  s.quake.duration = 0.0;
  sim::GrainModel m;
  m.add(h.ri, h.ri > 0.7, 1.0, h.inertiaScale);
  m.add(h.rj, h.rj > 0.7, 1.0, h.inertiaScale);
  sim::GrainState st;
  st.resize(2);
  st.x = {-h.ri - h.gap - h.shift, h.rj};
  st.vx = {h.v0, 0.0};
  return sim::World::create(s, std::move(m), std::move(st));
}

Rebound measureRestitution(const sim::SceneDef& base, const HeadOn& h, int maxSteps) {
  Rebound out;
  auto created = headOnPair(base, h);
  if (!created) {
    out.failure = created.error().message;
    return out;
  }
  sim::World& w = **created;
  const double kn = w.scene().contact.kn, gamma = w.scene().contact.gamma;
  const bool attractive = w.scene().contact.attractiveDashpot;
  auto gap = [&] { return w.state().x[1] - w.state().x[0] - h.ri - h.rj; };  // -δ
  auto force = [&] {
    const double vn = w.state().vx[0] - w.state().vx[1];
    return kn * -gap() + gamma * vn;
  };
  double tStart = -1, tEnd = -1;
  double prevGap = gap(), prevForce = 0, prevT = 0;
  for (int k = 0; k < maxSteps && gap() < 0.02; ++k) {
    if (w.step() == sim::StepOutcome::Failed) {
      out.failure = w.failure();
      return out;
    }
    const double t = w.time(), g = gap(), f = force();
    if (tStart < 0 && g < 0) tStart = prevT + (t - prevT) * prevGap / (prevGap - g);
    if (tStart >= 0 && tEnd < 0 && prevGap < 0) {
      if (attractive && g >= 0) tEnd = prevT + (t - prevT) * -prevGap / (g - prevGap);
      if (!attractive && f <= 0) tEnd = prevT + (t - prevT) * prevForce / (prevForce - f);
    }
    prevGap = g;
    prevForce = f;
    prevT = t;
  }
  out.touched = tStart >= 0;
  out.restitution = (w.state().vx[1] - w.state().vx[0]) / h.v0;
  if (tStart >= 0 && tEnd >= 0) out.forceDuration = tEnd - tStart;
  return out;
}

sim::Result<std::unique_ptr<sim::World>> restingPair(const sim::SceneDef& base, RestingPair& pair) {
  sim::SceneDef scene = base;
  scene.field.g = 10.0;
  scene.field.rAst = 10.0;  // field coefficient g/R_ast = 1 /s²
  scene.quake.duration = 0.0;
  scene.contact.mu = pair.mu;
  sim::GrainModel m;
  m.add(0.5, false, 1.0, INFINITY);
  m.add(1.0, true, 1e12, INFINITY);
  pair.mass = m.mass[0];
  pair.fn = m.mass[0] * 1.0 * 1.5;  // m g r / R_ast at r ≈ 1.5
  pair.kt = scene.kt();
  const double deltaEq = pair.fn / scene.contact.kn;
  sim::GrainState s;
  s.resize(2);
  s.y = {1.5 - deltaEq, 0.0};
  s.vx = {pair.pushSpeed, 0.0};
  return sim::World::create(scene, std::move(m), std::move(s));
}

}  // namespace rubble::scenes
