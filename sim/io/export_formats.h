#pragma once
// Frames in formats other tools read (docs/FORMATS.md, "Exports"): extended XYZ (ASE, OVITO) and
// LAMMPS dump text (LAMMPS, OVITO, ASE). Pure functions of a snapshot and its step count.
// The species and types are chosen so that every reader agrees: LAMMPS type 1 = small, 2 =
// large, and the XYZ names them H and He, the elements ASE gives types 1 and 2 of a dump.

#include <cstdint>
#include <string>

#include "sim/snapshot.h"

namespace rubble::sim {

/// The frame's step count since t = 0 on its run's clock: quake × stepsPerPeriod + stepInPeriod,
/// so that t = step × dt (the TIMESTEP LAMMPS tools expect; 25000 at the paper's first period end).
std::int64_t absoluteStep(const Snapshot& snap, std::int64_t stepsPerPeriod);

/// LAMMPS type of a grain: 1 small, 2 large (also the XYZ size_class column).
inline int sizeClass(const Snapshot& snap, std::size_t i) { return snap.large[i] ? 2 : 1; }

/// One extended-XYZ frame: a count line, a comment line with Lattice (a box holding the pile),
/// Properties=species:S:1:pos:R:3:radius:R:1:size_class:I:1:angle:R:1 and
/// Step/Time/Quake/Psi, then one line per grain (species H small, He large; z = 0).
std::string toExtendedXyz(const Snapshot& snap, std::int64_t step);

/// One LAMMPS dump frame ("ITEM: TIMESTEP" = `step`; atoms "id type x y z radius angle",
/// type 1 small, 2 large; box: a square around the pile, z ±0.5).
std::string toLammpsDump(const Snapshot& snap, std::int64_t step);

}  // namespace rubble::sim
