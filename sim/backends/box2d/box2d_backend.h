#pragma once
// The Box2D 2.4 cross-check backend (docs/BACKENDS.md): the scene's grains as
// rigid Box2D circles, the World's central field applied as a force every step, restitution
// mapped per pair from the soft contact law. This header is Box2D-free: <box2d/box2d.h> is
// included only by box2d_backend.cpp.

#include <memory>

#include "sim/backend.h"

namespace rubble::sim::box2d {

/// Factory used by the backend table (sim/backend_registry.cpp).
std::unique_ptr<Backend> createBox2dBackend(const SceneDef& scene);

/// Restitution Box2D is given for a pair of masses mi, mj [kg]: the exact restitution of the
/// scene's linear spring-dashpot contact with its contact-end rule (sim/contact_restitution.h);
/// typically 0.3–0.6 in the paper's scene.
double pairRestitution(const SceneDef& scene, double mi, double mj);

/// Tolerance of the sliding rule: a contact slides when |λ_t| >= (1 - kSlidingTolerance) μ λ_n
/// (Box2D clamps friction against the normal impulse of the previous iteration).
inline constexpr double kSlidingTolerance = 1e-2;

}  // namespace rubble::sim::box2d
