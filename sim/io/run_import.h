#pragma once
// A run directory made from frames another program wrote (a LAMMPS deck's dump and series, or
// rubble's own exports), so that snap, movie, plot and report work on it beside rubble's runs
// (docs/FORMATS.md, "Imports"). It holds scene.toml, series.csv, trajectory.bin and log.txt.

#include <string>
#include <vector>

#include "sim/io/frame_import.h"
#include "sim/result.h"
#include "sim/scene.h"

namespace rubble::sim {

/// What to import and how to label it.
struct ImportSource {
  std::vector<ImportedFrame> frames;  ///< in time order; period ends are steps k S, k ≥ 1
  std::string seriesCsv;  ///< the deck's fix print output (quake, time, psi, Psi, kinetic,
                          ///< rotational, contacts), or "" to derive the series from frames
  std::string backend;    ///< label shown in pictures: "lammps"
  std::string origin;     ///< where it came from, for log.txt
};

/// Writes the run directory `dir` (created; files written atomically). The scene gives dt, T,
/// T_S, R_ast and the inertia; its grain count must match the frames'. Without a series file,
/// the series is derived from the period-end frames: ψ, Ψ, centre of mass, angular modes, and
/// kinetic energy and displacements when the frames allow (velocities; consecutive periods).
Status importRun(const SceneDef& scene, const ImportSource& source, const std::string& dir);

}  // namespace rubble::sim
