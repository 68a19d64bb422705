#include "sim/analysis/energy_ledger.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "sim/backends/soft/contact_law.h"

namespace rubble::sim {

double LedgerSpin::flywheelTime() const {
  return brakeTorque > 0.0 ? absSpin / brakeTorque : std::numeric_limits<double>::infinity();
}

double LedgerSpin::gearing() const {
  return spinSpeed2 > 0.0 ? spinSlip2 / spinSpeed2 : std::numeric_limits<double>::quiet_NaN();
}

double stepFieldCoefficient(const World& world, double t) {
  const double h = 0.5 * world.dt();
  return -world.schedule().meanSign(t - h, t + h) * world.scene().field.g / world.rAst();
}

EnergyLedger::EnergyLedger(const World& world) {
  assert(world.scene().backend == "soft");
  const SceneDef& s = world.scene();
  kn_ = s.contact.kn;
  gamma_ = s.contact.gamma;
  kt_ = s.kt();
  mu_ = s.contact.mu;
  attractive_ = s.contact.attractiveDashpot;
  dt_ = world.dt();
  const GrainModel& m = world.model();
  std::size_t light = 0;
  for (std::size_t i = 1; i < m.size(); ++i)
    if (m.mass[i] < m.mass[light]) light = i;
  const double r2OverJ = m.invInertia[light] * m.radius[light] * m.radius[light];
  omegaMax_ = std::max(std::sqrt(2.0 * kn_ / m.mass[light]),
                       std::sqrt(kt_ * (2.0 / m.mass[light] + 2.0 * r2OverJ)));
  restart(world);
}

void EnergyLedger::restart(const World& world) {
  flows_ = LedgerFlows{};
  steps_ = 0;
  measure(world, true);
  start_ = now_;
  offsetStart_ = offsetNow_;
  movingMax_ = 0.0;
  noteMoving();
}

void EnergyLedger::noteMoving() {
  const double moving =
      now_.translational + now_.rotational + now_.normalSpring + now_.tangentialSpring;
  movingMax_ = std::max(movingMax_, moving);
}

double EnergyLedger::bound() const {
  const double wdt = omegaMax_ * dt_;
  return 0.25 * wdt * wdt * (movingMax_ + flows_.dissipated()) + offsetNow_ + offsetStart_;
}

void EnergyLedger::record(const World& world) {
  if (world.stepsTaken() != stepsTaken_ + 1) {  // a rest skip or a restore: start again here
    restart(world);
    return;
  }
  measure(world, false);
  noteMoving();
  ++steps_;
}

double EnergyLedger::closure() const {
  return now_.total() + flows_.dissipated() - flows_.quake - start_.total();
}

// One step from k (prev_, pairs_) to k + 1 (the world now). The velocities the kernel used follow
// from the state at k exactly as sim/backends/soft/verlet.h computes them: the half-step
// v + (dt/2) F/m for the slip and the predicted v + dt F/m for the dashpot.
void EnergyLedger::measure(const World& world, bool first) {
  const GrainModel& m = world.model();
  const GrainState& s = world.state();
  const std::size_t n = m.size();
  const double dt = world.dt();
  const double h = 0.5 * dt;
  const double c = stepFieldCoefficient(world, world.time());
  const soft::ContactParams law{kn_, gamma_, kt_, mu_};
  auto normalForce = [&](double delta, double vn) {
    return attractive_ ? soft::Attractive::force(law, delta, vn)
                       : soft::NeverAttractive::force(law, delta, vn);
  };

  // Grains: energies, spin, the Verlet offset; and the flows that need only grain data.
  LedgerEnergy e;
  LedgerSpin sp;
  double offset = 0.0, mr2 = 0.0, crossField = 0.0, rotationWork = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double im = m.invMass[i], ij = m.invInertia[i];
    e.translational += 0.5 * m.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
    mr2 += m.mass[i] * (s.x[i] * s.x[i] + s.y[i] * s.y[i]);
    sp.orbital += m.mass[i] * (s.x[i] * s.vy[i] - s.y[i] * s.vx[i]);
    offset += (s.fx[i] * s.fx[i] + s.fy[i] * s.fy[i]) * im;
    if (ij > 0.0) {
      e.rotational += 0.5 * m.inertia[i] * s.omega[i] * s.omega[i];
      sp.spin += m.inertia[i] * s.omega[i];
      sp.absSpin += m.inertia[i] * std::abs(s.omega[i]);
      offset += s.torque[i] * s.torque[i] * ij;
    }
    if (!first) {
      crossField += m.mass[i] * (prev_.x[i] * s.x[i] + prev_.y[i] * s.y[i]);
      if (ij > 0.0)
        rotationWork += 0.5 * (prev_.torque[i] + s.torque[i]) * (s.angle[i] - prev_.angle[i]);
    }
  }
  e.field = -0.5 * c * mr2;
  offsetNow_ = 0.125 * dt * dt * offset;
  if (!first) {
    // Verlet's work identity for F = c m r: Σ F̄·Δr = -ΔU exactly while c is constant; a switch
    // of c between the two samples adds ½ (c_k - c_{k+1}) Σ m r_k·r_{k+1} (docs/ENERGY_LEDGER.md).
    flows_.quake += 0.5 * (c_ - c) * crossField;
    flows_.rotation += rotationWork;
  }

  // Pairs: merge the touching pairs at k (pairs_) with those at k + 1 (the backend's history).
  world.backend().saveContacts(history_);
  next_.clear();
  const bool rotation =
      std::any_of(m.invInertia.begin(), m.invInertia.end(), [](double v) { return v > 0.0; });
  std::size_t a = 0;  // index into pairs_
  auto before = [](std::uint32_t i1, std::uint32_t j1, std::uint32_t i2, std::uint32_t j2) {
    return i1 < i2 || (i1 == i2 && j1 < j2);
  };
  auto overlapAt = [&](const GrainState& g, std::uint32_t i, std::uint32_t j) {
    return m.radius[i] + m.radius[j] - std::hypot(g.x[j] - g.x[i], g.y[j] - g.y[i]);
  };
  // A pair that touched at k and no longer does: its force ends (the attractive law's parting pull
  // is the kernel's last sample), its tangential spring is dropped.
  auto parted = [&](const Pair& p) {
    const std::uint32_t i = p.i, j = p.j;
    const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
    const double d = std::hypot(dx, dy);
    const double delta = m.radius[i] + m.radius[j] - d;
    double fn = 0.0;
    if (attractive_) {
      const double nx = dx / d, ny = dy / d;
      const double vpi_x = prev_.vx[i] + dt * (prev_.fx[i] * m.invMass[i]);
      const double vpi_y = prev_.vy[i] + dt * (prev_.fy[i] * m.invMass[i]);
      const double vpj_x = prev_.vx[j] + dt * (prev_.fx[j] * m.invMass[j]);
      const double vpj_y = prev_.vy[j] + dt * (prev_.fy[j] * m.invMass[j]);
      const double vn = (vpi_x - vpj_x) * nx + (vpi_y - vpj_y) * ny;
      const double after = soft::onsetTime(-delta, -vn, dt);
      fn = gamma_ * vn * (0.5 - after / dt);
    }
    flows_.normal += 0.5 * (p.fn + fn) * (delta - p.delta) + 0.5 * kn_ * p.delta * p.delta;
    flows_.parting += 0.5 * kt_ * p.xi * p.xi;
  };
  for (const ContactHistoryEntry& hc : history_) {
    const std::uint32_t i = hc.i, j = hc.j;
    if (!first)
      while (a < pairs_.size() && before(pairs_[a].i, pairs_[a].j, i, j)) parted(pairs_[a++]);
    const bool fresh = first || a >= pairs_.size() || pairs_[a].i != i || pairs_[a].j != j;
    const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
    const double d = std::hypot(dx, dy);
    const double nx = dx / d, ny = dy / d;
    const double delta = m.radius[i] + m.radius[j] - d;
    Pair now{i, j, delta, 0.0, hc.xi};
    if (first) {
      // The force at the start is not needed for any flow; f_n at the current velocities.
      const double vn = (s.vx[i] - s.vx[j]) * nx + (s.vy[i] - s.vy[j]) * ny;
      now.fn = normalForce(delta, vn);
    } else {
      const double imi = m.invMass[i], imj = m.invMass[j];
      const double vpn =
          (prev_.vx[i] + dt * (prev_.fx[i] * imi) - prev_.vx[j] - dt * (prev_.fx[j] * imj)) * nx +
          (prev_.vy[i] + dt * (prev_.fy[i] * imi) - prev_.vy[j] - dt * (prev_.fy[j] * imj)) * ny;
      double slipTime = dt, weight = 1.0;
      if (fresh) {
        slipTime = soft::onsetTime(delta, vpn, dt);
        weight = slipTime / dt + 0.5;
      }
      now.fn = normalForce(delta, weight * vpn);
      // Slip over the step with the half-step velocities, as the kernel accumulated it.
      const double uxi = prev_.vx[i] + h * (prev_.fx[i] * imi);
      const double uyi = prev_.vy[i] + h * (prev_.fy[i] * imi);
      const double uxj = prev_.vx[j] + h * (prev_.fx[j] * imj);
      const double uyj = prev_.vy[j] + h * (prev_.fy[j] * imj);
      double vt = (uyi - uyj) * nx - (uxi - uxj) * ny;
      if (rotation) {  // as the kernel: spin enters the slip once any grain can turn
        const double wi = prev_.omega[i] + h * (prev_.torque[i] * m.invInertia[i]);
        const double wj = prev_.omega[j] + h * (prev_.torque[j] * m.invInertia[j]);
        vt += wi * m.radius[i] + wj * m.radius[j];
      }
      const double xiOld = fresh ? 0.0 : pairs_[a].xi;
      const double fnOld = fresh ? 0.0 : pairs_[a].fn;
      const double deltaOld = fresh ? overlapAt(prev_, i, j) : pairs_[a].delta;
      const double springOld = fresh ? 0.0 : 0.5 * kn_ * deltaOld * deltaOld;
      // ∫ f_n dδ by the trapezoid rule minus the spring's share: the normal law's loss.
      flows_.normal +=
          0.5 * (fnOld + now.fn) * (delta - deltaOld) - (0.5 * kn_ * delta * delta - springOld);
      // Sticking, ξ_new = ξ_old + slip and nothing is lost; at the cap the spring is shortened.
      flows_.sliding += kt_ * 0.5 * (xiOld + hc.xi) * (xiOld + vt * slipTime - hc.xi);
      if (!fresh) ++a;
    }
    e.normalSpring += 0.5 * kn_ * delta * delta;
    e.tangentialSpring += 0.5 * kt_ * hc.xi * hc.xi;
    sp.brakeTorque += mu_ * now.fn * (m.radius[i] + m.radius[j]);
    if (rotation) {
      const double ui = s.omega[i] * m.radius[i], uj = s.omega[j] * m.radius[j];
      sp.spinSlip2 += (ui + uj) * (ui + uj);
      sp.spinSpeed2 += ui * ui + uj * uj;
    }
    ++sp.contacts;
    if (std::abs(kt_ * hc.xi) >= mu_ * now.fn * (1.0 - 1e-12)) ++sp.sliding;
    next_.push_back(now);
  }
  if (!first)
    while (a < pairs_.size()) parted(pairs_[a++]);
  pairs_.swap(next_);
  now_ = e;
  spin_ = sp;
  c_ = c;
  prev_ = s;
  stepsTaken_ = world.stepsTaken();
}

}  // namespace rubble::sim
