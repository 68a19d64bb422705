#pragma once
// Frames in formats other tools read (docs/FORMATS.md): extended XYZ and LAMMPS dump text, both
// opened by OVITO (and ParaView through its readers). Pure functions of a frame and its model.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "sim/io/trajectory.h"
#include "sim/result.h"
#include "sim/snapshot.h"

namespace rubble::sim {

/// One extended-XYZ frame: a count line, a comment line with Lattice (a box holding the pile),
/// Properties=species:S:1:pos:R:3:radius:R:1:orientation:R:1 and Time/Quake/Psi, then one line
/// per grain ("L" large, "S" small; z = 0).
std::string toExtendedXyz(const PileModel& model, const Snapshot& snap);

/// One LAMMPS dump frame ("ITEM: TIMESTEP" = `timestep`, which the caller chooses; atoms
/// "id type x y z radius angle", type 1 small, 2 large; box: a square around the pile, z ±0.5).
std::string toLammpsDump(const PileModel& model, const Snapshot& snap, long long timestep);

enum class ExportFormat { Xyz, LammpsDump };

/// Writes `frames` of `run` to `path` in `format`, atomically (a killed export leaves no half
/// file under the name); `progress` hears (done, total) after each frame.
Status exportFrames(const TrajectoryReader& run, const std::vector<std::size_t>& frames,
                    ExportFormat format, const std::string& path,
                    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace rubble::sim
