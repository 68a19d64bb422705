#include "sim/stability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sim/backend.h"
#include "sim/contact_restitution.h"

namespace rubble::sim {

double dampedCentralDifferenceLimit(double omega, double zeta) {
  if (omega <= 0.0) return std::numeric_limits<double>::infinity();
  return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

StabilityReport analyzeStability(const SceneDef& scene, const GrainModel& model, double rAst) {
  const BackendInfo* backend = findBackend(scene.backend);
  StabilityReport r;
  if (backend && backend->stability)
    r = backend->stability(scene, model, rAst);
  else
    r.dt = scene.dt;
  r.centreOfMass = centreOfMassMode(scene, rAst);
  return r;
}

StabilityReport velocityVerletLimits(const SceneDef& scene, const GrainModel& model, double rAst) {
  StabilityReport r;
  r.dt = scene.dt;
  if (model.size() == 0) return r;
  // The stiffest grains: the lightest one (smallest radius) and, for rotation, the one with the
  // largest R²/J (every grain has R²/J = 2/(J* m), so again the lightest).
  std::size_t light = 0;
  for (std::size_t i = 1; i < model.size(); ++i)
    if (model.mass[i] < model.mass[light]) light = i;
  const double m = model.mass[light], R = model.radius[light];
  const double r2OverJ = model.invInertia[light] * R * R;  // 0 when rotation is frozen
  const double kn = scene.contact.kn, kt = scene.kt(), gamma = scene.contact.gamma;
  const double z = kDenseContacts;
  char buf[256];
  auto add = [&](const char* name, const std::string& detail, double omega, double zeta) {
    r.modes.push_back({name, detail, omega, zeta, dampedCentralDifferenceLimit(omega, zeta)});
  };

  // Normal, pair: relative motion of two lightest grains, m_eff = m/2.
  const double mEff = m / 2.0;
  const double wPair = std::sqrt(kn / mEff);
  std::snprintf(buf, sizeof buf, "two R = %.3g grains: ω = √(k_n/m_eff), ζ = γ/(2√(k_n m_eff))", R);
  add("normal contact, pair", buf, wPair, gamma / (2.0 * std::sqrt(kn * mEff)));
  // Normal, dense: Gershgorin bound on M⁻¹K for a grain with z contacts to equal grains:
  // ω² ≤ 2 z k_n / m; the damping matrix bounds the same way, 2ζω ≤ 2 z γ / m.
  const double wDense = std::sqrt(2.0 * z * kn / m);
  std::snprintf(buf, sizeof buf, "R = %.3g grain with %d contacts (Gershgorin): ω² = 2 z k_n/m", R,
                kDenseContacts);
  add("normal contact, dense", buf, wDense, z * gamma / (m * wDense));
  // Tangential/rotational, pair: ξ̇ couples both translations and both rotations, so
  // ω² = k_t (1/m_i + 1/m_j + R_i²/J_i + R_j²/J_j) (no tangential dashpot: ζ = 0).
  if (kt > 0.0) {
    const double wt = std::sqrt(kt * (2.0 / m + 2.0 * r2OverJ));
    std::snprintf(buf, sizeof buf, "two R = %.3g grains, J* = %g: ω² = k_t (2/m + 2R²/J)", R,
                  scene.grains.inertiaScale);
    add("tangential/rotation, pair", buf, wt, 0.0);
    // Dense: Gershgorin over a grain's rotation and translation rows with z contacts:
    // ω² ≤ 2 z k_t (R²/J + 1/m).
    const double wtDense = std::sqrt(2.0 * z * kt * (r2OverJ + 1.0 / m));
    std::snprintf(buf, sizeof buf,
                  "R = %.3g grain, J* = %g, %d contacts: ω² = 2 z k_t (R²/J + 1/m)", R,
                  scene.grains.inertiaScale, kDenseContacts);
    add("tangential/rotation, dense", buf, wtDense, 0.0);
  }
  // The field: ω = √(g/R_ast), never limiting in practice.
  if (scene.field.g > 0.0) {
    std::snprintf(buf, sizeof buf, "central field: ω = √(g/R_ast), R_ast = %.4g", rAst);
    add("field", buf, std::sqrt(scene.field.g / rAst), 0.0);
  }
  for (std::size_t i = 1; i < r.modes.size(); ++i)
    if (r.modes[i].dtLimit < r.modes[r.limiting].dtLimit) r.limiting = i;
  r.margin = r.modes[r.limiting].dtLimit / r.dt;
  r.pastLimit = r.margin < 1.0;
  r.closeToLimit = !r.pastLimit && r.margin < 1.0 / kWarnFraction;
  r.contactSteps =
      linearContact(kn, gamma, mEff, scene.contact.attractiveDashpot).forceDuration / r.dt;
  return r;
}

CentreOfMassMode centreOfMassMode(const SceneDef& scene, double rAst) {
  CentreOfMassMode m;
  m.removed = scene.field.towardCentreOfMass();
  const double omega = std::sqrt(scene.field.g / rAst);
  const double ts = std::min(scene.quake.duration, scene.quake.period);
  m.x = std::cos(omega * (scene.quake.period - ts)) * std::cosh(omega * ts);
  m.multiplier = std::abs(m.x) > 1.0 ? std::abs(m.x) + std::sqrt(m.x * m.x - 1.0) : 1.0;
  return m;
}

std::string CentreOfMassMode::verdict() const {
  char buf[512];
  if (removed)
    std::snprintf(buf, sizeof buf,
                  "centre-of-mass mode: removed at every period start (field.centre = com; its "
                  "growth toward O would be %.4g a quake)",
                  multiplier);
  else if (multiplier > 1.0)
    std::snprintf(buf, sizeof buf,
                  "centre-of-mass mode: unstable, it grows %.4g times a quake (cos(w (T - T_S)) "
                  "cosh(w T_S) = %.4f, w = sqrt(g/R_ast)), so rounding errors of 1e-15 m reach 1 m "
                  "by quake %.0f and the pile flies off O; set field.centre = com (the paper's "
                  "field toward the centre of mass) or change g, T or T_S",
                  multiplier, x, std::ceil(std::log(1e15) / std::log(multiplier)));
  else
    std::snprintf(buf, sizeof buf,
                  "centre-of-mass mode: stable (cos(w (T - T_S)) cosh(w T_S) = %.4f, |.| <= 1)", x);
  return buf;
}

std::string StabilityReport::verdict() const {
  if (modes.empty()) return "no stiffness limit for this backend";
  const StabilityMode& m = modes[limiting];
  char buf[512];
  if (pastLimit)
    std::snprintf(buf, sizeof buf,
                  "dt = %.3g s is past the stability limit of the %s mode (%s): the largest "
                  "stable dt is %.3g s. Lower dt, or set allow_unstable_dt = true to run anyway.",
                  dt, m.name.c_str(), m.detail.c_str(), m.dtLimit);
  else if (closeToLimit)
    std::snprintf(buf, sizeof buf,
                  "dt = %.3g s is within %.0f %% of the %s limit %.3g s (margin %.2f): expect "
                  "energy errors; consider a smaller dt.",
                  dt, 100.0 * (1.0 - kWarnFraction), m.name.c_str(), m.dtLimit, margin);
  else
    std::snprintf(buf, sizeof buf,
                  "dt = %.3g s is stable: limiting mode %s, limit %.3g s, margin %.2f", dt,
                  m.name.c_str(), m.dtLimit, margin);
  return buf;
}

std::string StabilityReport::table() const {
  std::string out = "mode                          omega[rad/s]   zeta   dt limit[s]   limit/dt\n";
  char buf[512];
  for (const StabilityMode& m : modes) {
    std::snprintf(buf, sizeof buf, "%-28s %12.4g %7.3f %13.4g %10.2f   %s\n", m.name.c_str(),
                  m.omega, m.zeta, m.dtLimit, m.dtLimit / dt, m.detail.c_str());
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "steps per contact (force duration of the stiffest pair): %.1f\n",
                contactSteps);
  out += buf;
  return out + centreOfMass.verdict() + "\n";
}

}  // namespace rubble::sim
