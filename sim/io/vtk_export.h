#pragma once
// Frames as VTK XML PolyData (.vtp) for ParaView, and a ParaView collection (.pvd) listing a
// series of them with their times (docs/FORMATS.md, "Exports"). One vertex cell per grain, so
// ParaView draws the grains as points; per-point arrays radius, size_class, angle and, when the
// source has them, velocity and angular_velocity. Pure functions: the caller writes the files.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/snapshot.h"

namespace rubble::sim {

/// Velocities of every grain, for sources that have them (a checkpoint; not a trajectory).
struct GrainVelocities {
  std::vector<double> vx, vy;  ///< velocity [m/s], length n; ~0.01 at a period end
  std::vector<double> omega;   ///< angular velocity [rad/s], length n
};

/// One frame as a VTK XML PolyData document (ASCII): points (x, y, 0), one vertex per grain,
/// point data radius [m], size_class (1 small, 2 large), angle [rad], and velocity [m/s]
/// (3 components) + angular_velocity [rad/s] when `velocities` is given; field data TimeValue,
/// Step, Quake, Psi.
std::string toVtkPolyData(const Snapshot& snap, std::int64_t step,
                          const GrainVelocities* velocities = nullptr);

/// One entry of a collection: the frame's time [s] and its file, relative to the .pvd.
struct VtkCollectionEntry {
  double time = 0.0;
  std::string file;
};

/// A ParaView collection (.pvd) of the given frames, in the order given.
std::string toVtkCollection(const std::vector<VtkCollectionEntry>& entries);

}  // namespace rubble::sim
