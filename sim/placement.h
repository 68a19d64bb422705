#pragma once
// Initial state (paper §II): grains on concentric rings about O, without overlap, sizes shuffled,
// at rest, then shifted so that the centre of mass is exactly O.

#include "sim/grains.h"
#include "sim/scene.h"

namespace rubble::sim {

/// Appends a grain of radius r with the scene's m* and J* (GrainModel::add), its inertia by the
/// scene's departure.inertia_rule: "grain" (the paper, J_i = J* m_i R_i²/2) or "reference"
/// (J_i = J* m* R*²/2 with R* = 1 m, the same for every grain; docs/FLYWHEELS.md eq. D8).
void addGrain(GrainModel& model, const SceneDef& scene, double r, bool isLarge);
/// Draws the radii of the scene's two populations (seeded) and shuffles them into ring order.
GrainModel drawGrains(const SceneDef& scene);
/// Places model's grains on rings (in index order, ring 0 = the centre), at rest, centre of
/// mass at O. Orientations are drawn from the scene seed so orientation marks are not aligned.
GrainState placeOnRings(const SceneDef& scene, const GrainModel& model);
/// Shifts positions so that Σ m_i r_i = 0 (the centre of mass is O).
void centreOfMassToOrigin(const GrainModel& model, GrainState& state);

}  // namespace rubble::sim
