#pragma once
// One- and two-grain scenes shared by tests and benchmarks (cf. Box2D's shared/): a lone grain in
// the field, a head-on collision and its measured restitution, and a grain resting on a heavy one
// under the central field.

#include <cmath>
#include <memory>
#include <string>

#include "sim/result.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace rubble::scenes {

/// One grain (R = 0.5, m = 0.25, J* = 1) at (x0, 0) spinning at omega0 [rad/s], in the base
/// scene's field (g, R_ast, backend) without quakes.
sim::Result<std::unique_ptr<sim::World>> loneGrain(const sim::SceneDef& base, double x0,
                                                   double omega0 = 0.0);

/// A head-on collision of two grains on the x axis, in an empty field.
struct HeadOn {
  double ri = 0.5;            ///< radius of the moving grain 0 [m]; 0.4-1.2
  double rj = 0.5;            ///< radius of grain 1, at rest at x = rj [m]
  double gap = 0.01;          ///< clearance between them at the start [m]
  double shift = 0.0;         ///< grain 0 starts this much further back [m]: moves the contact's
                              ///< start against the step grid (typ. a fraction of v0 dt)
  double v0 = 0.5;            ///< approach speed of grain 0 [m/s]
  double inertiaScale = 1.0;  ///< J* of both grains (INFINITY freezes rotation)
};

/// The base scene (backend, contact law, dt) without field or quake, and the two grains of
/// `h`: grain 0 at x = -ri - gap - shift moving right at v0, grain 1 at x = rj at rest.
sim::Result<std::unique_ptr<sim::World>> headOnPair(const sim::SceneDef& base, const HeadOn& h);

/// What one head-on collision measured.
struct Rebound {
  double restitution = NAN;    ///< relative speed after the collision / v0
  double forceDuration = NAN;  ///< from δ = 0 to the end of the soft law's force (k_n δ + γ v_n
                               ///< = 0; δ = 0 again with the attractive dashpot), interpolated
                               ///< linearly between steps [s]; soft backend only
  bool touched = false;        ///< the grains did overlap
  std::string failure;         ///< why the world could not be built or a step failed; "" if fine
};

/// Steps headOnPair(base, h) until the grains are 0.02 m apart again (at most maxSteps steps).
/// Once apart, no force acts on them: the restitution does not depend on when it stops.
Rebound measureRestitution(const sim::SceneDef& base, const HeadOn& h, int maxSteps = 200000);

/// A small grain (R = 0.5, mass 0.25) resting on a heavy one (R = 1, m* = 1e12, at O where the
/// field vanishes), pressed by the field (g = 10, R_ast = 10: f_n = 0.375 N at r = 1.5) at its
/// equilibrium overlap f_n / k_n, pushed sideways at pushSpeed [m/s]; rotations frozen, no quake.
struct RestingPair {
  double mu = 0.5;         ///< Coulomb friction
  double pushSpeed = 0.0;  ///< initial tangential speed of the small grain [m/s]
  double fn = 0.0;         ///< the normal load on the contact [N] (set by restingPair)
  double mass = 0.25;      ///< mass of the pushed grain [kg]
  double kt = 0.0;         ///< the scene's tangential stiffness [N/m] (set by restingPair)
};
sim::Result<std::unique_ptr<sim::World>> restingPair(const sim::SceneDef& base, RestingPair& pair);

}  // namespace rubble::scenes
