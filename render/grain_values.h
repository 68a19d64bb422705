#pragma once
// What the grain colours show besides their radius (the viewer's colour modes): speed, rotation
// rate, displacement since a chosen instant, and the population. GL-free, like scene_builder.
//
// A recorded frame holds positions and angles only (sim/snapshot.h), so speed and rotation rate
// of a recorded run are differences between two recorded frames: the mean over the interval
// between them, which is a whole period when only period ends are recorded. A live world has
// the velocities themselves, and the viewer passes them in instead.

#include <optional>
#include <string>
#include <vector>

#include "render/colormap.h"
#include "render/scene_builder.h"
#include "sim/result.h"
#include "sim/snapshot.h"

namespace rubble::render {

/// What the grain colours show.
enum class ColorBy {
  Size,          ///< radius (the paper's look)
  Speed,         ///< |v| [m/s]
  Spin,          ///< angular velocity ω [rad/s], counter-clockwise positive
  Displacement,  ///< distance from where the grain was at a reference instant [m]
  Population,    ///< large (1) or small (0)
};
/// "size", "speed", "spin", "displacement", "population"; nullopt for anything else.
std::optional<ColorBy> parseColorBy(const std::string& name);
/// The name parseColorBy reads.
const char* colorByName(ColorBy mode);

/// What one panel's values are computed from.
struct ValueInputs {
  const sim::PileModel* model = nullptr;
  const sim::Snapshot* now = nullptr;          ///< the frame shown
  const sim::Snapshot* before = nullptr;       ///< an earlier frame: rates by difference
  const std::vector<double>* speed = nullptr;  ///< exact |v| (a live world), per grain
  const std::vector<double>* spin = nullptr;   ///< exact ω (a live world), per grain
  const sim::Snapshot* reference = nullptr;    ///< where displacements are measured from
  std::string referenceName = "quake 0";       ///< the reference instant, for the title
};

/// The values, scale and colour-bar title of every panel for `mode` (not Size, which colours by
/// radius). Scales are shared by the panels: [0, the 99th percentile rounded up] for speed and
/// displacement, symmetric about 0 for spin, [0, 1] for the population (whose colour bar is two
/// swatches, large and small). Errors: a rate without an
/// earlier frame or velocities, a displacement without a reference.
sim::Result<GrainValues> grainValues(ColorBy mode, const std::vector<ValueInputs>& panels);

/// |r_b − r_a| / (t_b − t_a) per grain [m/s]: the mean speed between two frames.
std::vector<double> speedBetween(const sim::Snapshot& a, const sim::Snapshot& b);
/// The angle change wrapped to (−π, π], over t_b − t_a [rad/s]: stored angles are taken modulo
/// a turn, so a grain that turned more than half a turn between the frames is misread.
std::vector<double> spinBetween(const sim::Snapshot& a, const sim::Snapshot& b);
/// |r_b − r_a| per grain [m].
std::vector<double> displacementBetween(const sim::Snapshot& a, const sim::Snapshot& b);
/// The smallest 1, 2, 2.5 or 5 × 10^k not below v (v > 0); 1 for v ≤ 0.
double roundUp(double v);

}  // namespace rubble::render
