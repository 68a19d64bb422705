#pragma once
// Time-step limits of a scene, computed before it runs; derivations in docs/STABILITY.md.
// Velocity Verlet with the dashpot taken from the predicted velocity is a central-difference
// scheme; for ẍ = -ω² x - 2ζω ẋ it is stable for dt < (2/ω)(√(1+ζ²) - ζ) (Belytschko, Liu &
// Moran, Nonlinear Finite Elements, §6.3).

#include <string>
#include <vector>

#include "sim/grains.h"
#include "sim/scene.h"

namespace rubble::sim {

/// One oscillation mode of the scene and the largest dt velocity Verlet integrates stably.
struct StabilityMode {
  std::string name;      ///< "normal contact, pair", ...
  std::string detail;    ///< which grains and what formula
  double omega = 0.0;    ///< undamped angular frequency [rad/s]
  double zeta = 0.0;     ///< damping ratio
  double dtLimit = 0.0;  ///< largest stable dt [s]
};

/// The centre-of-mass mode of the field toward O (docs/PHYSICS.md, "The centre-of-mass mode").
/// Whatever the contacts do, the centre of mass obeys r̈ = −s (g/R_ast) r: over one period it is
/// pushed out (s = −1, eq. 1 reversed) for T_S and pulled back for T − T_S, so one period maps
/// (r, ṙ) by H(ω T_S) then R(ω (T − T_S)), ω = √(g/R_ast), H and R the hyperbolic and circular
/// rotations; the product has determinant 1 and trace 2x, x = cos(ω (T − T_S)) cosh(ω T_S).
/// For |x| > 1 the mode grows by |x| + √(x² − 1) a quake (a parametric resonance): rounding
/// errors of 1e-15 m reach the pile's size in a hundred quakes or so.
struct CentreOfMassMode {
  double x = 1.0;           ///< half the trace of the one-period map
  double multiplier = 1.0;  ///< growth of the mode per quake (1 when |x| ≤ 1: it only sloshes)
  bool removed = false;     ///< field.centre = "com": the World removes the mode every period
  bool unstable() const { return !removed && multiplier > 1.0; }
  /// "centre-of-mass mode: ..." one sentence for check, run logs and warnings.
  std::string verdict() const;
};
CentreOfMassMode centreOfMassMode(const SceneDef& scene, double rAst);

struct StabilityReport {
  std::vector<StabilityMode> modes;
  double dt = 0.0;            ///< the scene's dt [s]
  std::size_t limiting = 0;   ///< index of the mode with the smallest dtLimit
  double margin = 0.0;        ///< dtLimit(limiting) / dt (> 1 is stable)
  double contactSteps = 0.0;  ///< steps per force duration of the stiffest pair
  bool pastLimit = false;     ///< dt > dtLimit of some mode: refuse unless allowed
  bool closeToLimit = false;  ///< dt > kWarnFraction × the limit
  CentreOfMassMode centreOfMass;  ///< not a dt limit: the field's centre-of-mass mode (any backend)
  /// A one-paragraph verdict naming the mode and the largest stable dt.
  std::string verdict() const;
  /// The table of modes as text lines, the centre-of-mass mode's verdict last.
  std::string table() const;
};

/// Fraction of a limit beyond which a dt is "close" and warned about.
inline constexpr double kWarnFraction = 0.8;
/// Contacts per grain assumed for the dense-packing bounds (hexagonal packing).
inline constexpr int kDenseContacts = 6;

/// Limits for the scene's backend, from its row of the backend table (BackendInfo::stability);
/// a backend without a stiffness limit (rigid contacts) gives an empty list of modes.
StabilityReport analyzeStability(const SceneDef& scene, const GrainModel& model, double rAst);

/// Limits of velocity Verlet with the linear spring-dashpot and the Cundall spring at dt (the
/// soft backend's integrator): pair and dense bounds of the normal and tangential modes, the
/// field. The soft backend's stability column.
StabilityReport velocityVerletLimits(const SceneDef& scene, const GrainModel& model, double rAst);


/// (2/ω)(√(1+ζ²) - ζ): the central-difference limit of a damped oscillator.
double dampedCentralDifferenceLimit(double omega, double zeta);

}  // namespace rubble::sim
