#pragma once
// A scene as a LAMMPS input deck and data file that run rubble's soft model in stock LAMMPS
// (docs/BACKENDS.md, "LAMMPS"): pair granular hooke with velocity damping (never attractive by
// limit_damping, unless the scene allows it), linear_history with k_t and μ, the central field
// through fix addforce with its sign reversed during each quake, nve/sphere disc for J* = 1 and
// plain nve (rotation frozen) for J* = ∞. Its fix print writes rubble's series columns at every
// period end and its dump the period-end frames, which `rubble import` reads back.

#include <cstdint>
#include <string>

#include "sim/result.h"
#include "sim/scene.h"

namespace rubble::sim {

class World;

/// Files of a deck, written by the caller under one directory.
struct LammpsDeck {
  std::string input;  ///< in.rubble: the input deck
  std::string data;   ///< grains.data: atom_style sphere data file of the initial grains
};

/// File names the deck uses (inputs and the outputs LAMMPS writes beside them).
inline constexpr const char* kLammpsInput = "in.rubble";
inline constexpr const char* kLammpsData = "grains.data";
inline constexpr const char* kLammpsSeries = "series_lammps.csv";
inline constexpr const char* kLammpsDump = "frames.dump";

/// Why stock LAMMPS cannot run this scene as rubble does, or "" when it can: only J* = 1 and
/// J* = ∞ have a stock integrator.
std::string lammpsRefusal(const SceneDef& scene);

/// The deck of `scene` starting from `initial`'s grains (World::create's placement, relaxed),
/// run for `quakes` quakes after the collapse; frames dumped every `dumpEvery` periods (≥ 1).
/// Refused (lammpsRefusal) scenes are an error.
Result<LammpsDeck> makeLammpsDeck(const SceneDef& scene, const World& initial, std::int64_t quakes,
                                  std::int64_t dumpEvery);

}  // namespace rubble::sim
