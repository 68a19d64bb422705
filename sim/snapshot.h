#pragma once
// What a picture of the pile needs, split as MuJoCo splits mjModel from mjData: a PileModel holds
// what every frame of a run shares (names, radii, the populations, R_ast, T, T_S), a Snapshot the
// one instant (clock, Ψ, positions, angles, contacts). Nothing of the physics state (velocities,
// forces, contact history). These are the sim headers the renderer reads: taken from a live World,
// or read back from a run's trajectory (sim/io/trajectory.h), whose header holds the PileModel.

#include <cstdint>
#include <string>
#include <vector>

namespace rubble::sim {

class World;

/// The constants of one run's frames.
struct PileModel {
  std::string scene;                ///< scene name, e.g. "reference"
  std::string backend;              ///< physics backend name, "soft" or "box2d"
  double rAst = 0.0;                ///< R_ast [m]; ~22 for the paper's 1000 grains
  double quakePeriod = 12.5;        ///< T [s]
  double quakeDuration = 1.25;      ///< T_S [s]
  std::vector<double> radius;       ///< R_i [m], length n
  std::vector<std::uint8_t> large;  ///< 1 for the large population, length n

  std::size_t size() const { return radius.size(); }
  /// True while the field is reversed at `time` (t in [N T, N T + T_S), N ≥ 1); never at a
  /// period end, which sits at (N + 1) T just before the next quake.
  bool shaking(double time, bool periodEnd) const;
};

/// One grain-grain contact in a snapshot (force chains).
struct SnapshotContact {
  std::uint32_t i = 0, j = 0;  ///< grain indices, i < j
  double fn = 0.0;             ///< normal force magnitude [N]; ~1 at rest in the paper's scene
};

/// The pile at one instant.
struct Snapshot {
  std::int64_t quake = 0;         ///< period index: quakes done at a period end, else the
                                  ///< quake whose period is in progress
  std::int64_t stepInPeriod = 0;  ///< steps into that period (stepsPerPeriod at a period end)
  bool periodEnd = true;          ///< taken at a period end (just before the next quake)
  double time = 0.0;              ///< t [s]
  double bigPsi = 0.0;            ///< Ψ, paper eq. 4 (0 mixed, 1 segregated)
  std::vector<double> x, y;       ///< position relative to O [m], length n
  std::vector<double> angle;      ///< orientation [rad] (in [0, 2π) when read from a file)
  bool hasContacts = false;       ///< whether `contacts` was recorded (empty may mean none)
  std::vector<SnapshotContact> contacts;  ///< touching pairs, when recorded

  std::size_t size() const { return x.size(); }
};

/// A frame with the model it belongs to: what one panel of a picture shows.
struct PileFrame {
  const PileModel* model = nullptr;
  const Snapshot* frame = nullptr;
  bool shaking() const { return model->shaking(frame->time, frame->periodEnd); }
};

/// The constants of the world's frames.
PileModel pileModelOf(const World& world);
/// Copies the instant out of the world; contacts too when `withContacts`.
Snapshot takeSnapshot(const World& world, bool withContacts);

}  // namespace rubble::sim
