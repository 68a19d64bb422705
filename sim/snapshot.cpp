#include "sim/snapshot.h"

#include <cmath>

#include "sim/observables.h"
#include "sim/world.h"

namespace rubble::sim {

bool PileModel::shaking(double time, bool periodEnd) const {
  if (periodEnd || quakePeriod <= 0.0) return false;
  const double n = std::floor(time / quakePeriod);
  return n >= 1.0 && time - n * quakePeriod < quakeDuration;
}

PileModel pileModelOf(const World& world) {
  PileModel m;
  m.scene = world.scene().name;
  m.backend = world.scene().backend;
  m.rAst = world.rAst();
  m.quakePeriod = world.scene().quake.period;
  m.quakeDuration = world.scene().quake.duration;
  m.radius = world.model().radius;
  m.large = world.model().large;
  return m;
}

Snapshot takeSnapshot(const World& world, bool withContacts) {
  Snapshot s;
  s.quake = world.period();
  s.stepInPeriod = world.stepInPeriod();
  s.periodEnd = world.stepInPeriod() >= world.stepsPerPeriod();
  s.time = world.time();
  s.bigPsi = normalizedPsi(world.model(), world.state());
  s.x = world.state().x;
  s.y = world.state().y;
  s.angle = world.state().angle;
  if (withContacts) {
    std::vector<ContactSample> samples;
    world.backend().contacts(world.model(), world.state(), samples);
    s.hasContacts = true;
    s.contacts.reserve(samples.size());
    for (const ContactSample& c : samples) s.contacts.push_back({c.i, c.j, c.fn});
  }
  return s;
}

}  // namespace rubble::sim
