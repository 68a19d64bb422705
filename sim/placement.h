#pragma once
// Initial state (paper §II): grains on concentric rings about O, without overlap, sizes shuffled,
// at rest, then shifted so that the centre of mass is exactly O.

#include "sim/grains.h"
#include "sim/scene.h"

namespace rubble::sim {

/// Draws the radii of the scene's two populations (seeded) and shuffles them into ring order.
GrainModel drawGrains(const SceneDef& scene);
/// Places model's grains on rings (in index order, ring 0 = the centre), at rest, centre of
/// mass at O. Orientations are drawn from the scene seed so orientation marks are not aligned.
GrainState placeOnRings(const SceneDef& scene, const GrainModel& model);
/// Shifts positions so that Σ m_i r_i = 0 (the centre of mass is O).
void centreOfMassToOrigin(const GrainModel& model, GrainState& state);

}  // namespace rubble::sim
