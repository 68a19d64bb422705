#pragma once
// Frames in formats other tools read (docs/FORMATS.md, "Exports"): extended XYZ (ASE, OVITO),
// LAMMPS dump text (LAMMPS, OVITO, ASE) and VTK PolyData (ParaView, sim/io/vtk_export.h). The
// species and types are chosen so that every reader agrees: LAMMPS type 1 = small, 2 = large,
// and the XYZ names them H and He, the elements ASE gives types 1 and 2 of a dump.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/io/trajectory.h"
#include "sim/result.h"
#include "sim/snapshot.h"

namespace rubble::sim {

/// The frame's step count since t = 0 on its run's clock: quake × stepsPerPeriod + stepInPeriod,
/// so that t = step × dt (the TIMESTEP LAMMPS tools expect; 25000 at the paper's first period end).
std::int64_t absoluteStep(const Snapshot& snap, std::int64_t stepsPerPeriod);

/// One extended-XYZ frame: a count line, a comment line with Lattice (a box holding the pile),
/// Properties=species:S:1:pos:R:3:radius:R:1:size_class:I:1:angle:R:1 and
/// Step/Time/Quake/Psi, then one line per grain (species H small, He large; z = 0).
std::string toExtendedXyz(const PileModel& model, const Snapshot& snap, std::int64_t step);

/// One LAMMPS dump frame ("ITEM: TIMESTEP" = `step`; atoms "id type x y z radius angle",
/// type 1 small, 2 large; box: a square around the pile, z ±0.5).
std::string toLammpsDump(const PileModel& model, const Snapshot& snap, std::int64_t step);

/// Xyz and LammpsDump hold any number of frames, Vtp exactly one (a .pvd collection of many is
/// exportVtkCollection, sim/io/vtk_export.h).
enum class ExportFormat { Xyz, LammpsDump, Vtp };

/// Writes `frames` of `run` to `path` in `format`, atomically (a killed export leaves no half
/// file under the name); `progress` hears (done, total) after each frame.
Status exportFrames(const TrajectoryReader& run, const std::vector<std::size_t>& frames,
                    ExportFormat format, const std::string& path,
                    const std::function<void(std::size_t, std::size_t)>& progress = {});

/// Writes the checkpoint of run directory `runDir` (its last period end, exact positions) to
/// `path` as one frame in `format`, with velocities in Vtp; `quake` and `step` say which.
Status exportCheckpointState(const std::string& runDir, ExportFormat format,
                             const std::string& path, std::int64_t& quake, std::int64_t& step);

}  // namespace rubble::sim
