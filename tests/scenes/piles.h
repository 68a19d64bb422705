#pragma once
// Piles shared by tests and benchmarks (cf. Box2D's shared/): a small quick pile, the paper's
// reference pile, and squeezed rings whose contact structure is the same at every size.

#include <memory>
#include <string>

#include "sim/result.h"
#include "sim/scene.h"
#include "sim/world.h"

namespace rubble::scenes {

/// n grains (20 % large), J* = 1, μ = 0.5, short periods (T = 2 s, T_S = 0.2 s) so that it
/// collapses and quakes within a few thousand steps: for determinism and restart tests.
sim::SceneDef smallPileScene(int n, const std::string& backend = "soft");
/// smallPileScene(n, backend) placed on rings.
sim::Result<std::unique_ptr<sim::World>> smallPile(int n, const std::string& backend = "soft");

/// n grains as smallPileScene, under a long, strong quake that flings the surface grains far out
/// (g = 9, T = 3 s, T_S = 2.5 s: for 200 grains a grain at rest at R_ast reaches 2.5 R_ast
/// 2.2 s into quake 1): for tests of what happens when grains leave the pile (neighbour-list
/// rebuilds, far cells).
sim::SceneDef quakePileScene(int n, const std::string& backend = "soft");

/// The scene's ring placement stepped through the initial collapse to the end of period 0: a
/// settled pile at t = T (an error if a step fails).
sim::Result<std::unique_ptr<sim::World>> settledPile(const sim::SceneDef& scene);

/// The paper's reference scene, assets/scenes/reference.toml (1000 grains, μ = 0.8, J* = 1e4).
sim::Result<sim::SceneDef> referenceScene();
/// The reference scene placed on rings, with the given backend.
sim::Result<std::unique_ptr<sim::World>> referencePile(const std::string& backend = "soft");

/// n grains of the reference scene (20 % large) on rings placed touching (gap 0), then squeezed
/// towards O by the factor `squeeze` (typ. 0.995): every grain presses on its ring neighbours
/// (~1-2 % overlaps, ~0.6-1 contacts per grain) whatever n, the same structure at every size.
sim::Result<std::unique_ptr<sim::World>> squeezedRings(int n, double squeeze = 0.995,
                                                       const std::string& backend = "soft");

}  // namespace rubble::scenes
