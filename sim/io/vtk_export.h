#pragma once
// Frames as VTK XML PolyData (.vtp) for ParaView, and a ParaView collection (.pvd) listing a
// series of them with their times (docs/FORMATS.md, "Exports"). One vertex cell per grain, so
// ParaView draws the grains as points; per-point arrays radius, size_class, angle and, when the
// source has them, velocity and angular_velocity. Pure functions: the caller writes the files.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/io/trajectory.h"
#include "sim/result.h"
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
std::string toVtkPolyData(const PileModel& model, const Snapshot& snap, std::int64_t step,
                          const GrainVelocities* velocities = nullptr);

/// One entry of a collection: the frame's time [s] and its file, relative to the .pvd.
struct VtkCollectionEntry {
  double time = 0.0;
  std::string file;
};

/// A ParaView collection (.pvd) of the given frames, in the order given.
std::string toVtkCollection(const std::vector<VtkCollectionEntry>& entries);

/// Writes `frames` of `run` as NAME_vtp/step_<step>.vtp beside `pvdPath` (NAME.pvd; never
/// NAME/, which may be the run directory itself), then the collection; every file atomically.
/// `folder` receives the frames' folder; `progress` hears (done, total).
Status exportVtkCollection(const TrajectoryReader& run, const std::vector<std::size_t>& frames,
                           const std::string& pvdPath, std::string& folder,
                           const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace rubble::sim
