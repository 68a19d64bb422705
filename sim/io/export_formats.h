#pragma once
// Frames in formats other tools read (DESIGN.md §5): extended XYZ and LAMMPS dump text, both
// opened by OVITO (and ParaView through its readers). Pure functions of a snapshot.

#include <string>

#include "sim/snapshot.h"

namespace rubble::sim {

/// One extended-XYZ frame: a count line, a comment line with Lattice (a box holding the pile),
/// Properties=species:S:1:pos:R:3:radius:R:1:orientation:R:1 and Time/Quake/Psi, then one line
/// per grain ("L" large, "S" small; z = 0).
std::string toExtendedXyz(const Snapshot& snap);

/// One LAMMPS dump frame ("ITEM: TIMESTEP" = `timestep`, which the caller chooses; atoms
/// "id type x y z radius angle", type 1 small, 2 large; box: a square around the pile, z ±0.5).
std::string toLammpsDump(const Snapshot& snap, long long timestep);

}  // namespace rubble::sim
