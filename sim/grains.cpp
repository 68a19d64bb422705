#include "sim/grains.h"

#include <cmath>

namespace rubble::sim {

void GrainModel::add(double r, bool isLarge, double massScale, double inertiaScale) {
  const double m = massScale * r * r;  // m_i = m* (R_i/R*)^2 with R* = 1 (paper §II)
  radius.push_back(r);
  mass.push_back(m);
  invMass.push_back(1.0 / m);
  if (std::isinf(inertiaScale)) {  // J* = inf: rotation frozen (paper Figs. 9-10 dashed line)
    inertia.push_back(INFINITY);
    invInertia.push_back(0.0);
  } else {
    const double j = inertiaScale * m * r * r / 2.0;  // J_i = J* m_i R_i^2 / 2 (paper §II)
    inertia.push_back(j);
    invInertia.push_back(1.0 / j);
  }
  large.push_back(isLarge ? 1 : 0);
}

void GrainState::resize(std::size_t n) {
  for (auto* v : {&x, &y, &vx, &vy, &angle, &omega, &fx, &fy, &torque}) v->assign(n, 0.0);
}

namespace {
template <class T>
std::size_t held(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
}  // namespace

std::size_t memoryBytes(const GrainModel& m, const GrainState& s) {
  return held(m.radius) + held(m.mass) + held(m.invMass) + held(m.inertia) + held(m.invInertia) +
         held(m.large) + held(s.x) + held(s.y) + held(s.vx) + held(s.vy) + held(s.angle) +
         held(s.omega) + held(s.fx) + held(s.fy) + held(s.torque);
}

}  // namespace rubble::sim
