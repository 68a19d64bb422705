#include "sim/snapshot.h"

#include <cmath>

#include "sim/observables.h"
#include "sim/world.h"

namespace rubble::sim {

bool Snapshot::shaking() const {
  // A period-end frame sits at t = (N + 1) T, just before quake N + 1 starts: not shaking.
  if (periodEnd || quakePeriod <= 0.0) return false;
  const double n = std::floor(time / quakePeriod);
  return n >= 1.0 && time - n * quakePeriod < quakeDuration;
}

Snapshot takeSnapshot(const World& world, bool withContacts) {
  Snapshot s;
  s.scene = world.scene().name;
  s.backend = world.scene().backend;
  s.quake = world.period();
  s.stepInPeriod = world.stepInPeriod();
  s.periodEnd = world.stepInPeriod() >= world.stepsPerPeriod();
  s.time = world.time();
  s.bigPsi = normalizedPsi(world.model(), world.state());
  s.rAst = world.rAst();
  s.quakePeriod = world.scene().quake.period;
  s.quakeDuration = world.scene().quake.duration;
  s.radius = world.model().radius;
  s.large = world.model().large;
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
