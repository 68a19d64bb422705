#pragma once
// A snapshot: what a picture of the pile needs, and nothing of the physics state (no velocities,
// no forces, no contact history). It is the one sim header the renderer reads (DESIGN.md §1):
// taken from a live World, or read back from a run's trajectory file (sim/trajectory.h).

#include <cstdint>
#include <string>
#include <vector>

namespace rubble::sim {

class World;

/// One grain-grain contact in a snapshot (force chains).
struct SnapshotContact {
  std::uint32_t i = 0, j = 0;  ///< grain indices, i < j
  double fn = 0.0;             ///< normal force magnitude [N]; ~1 at rest in the paper's scene
};

/// The pile at one instant.
struct Snapshot {
  std::string scene;                ///< scene name, e.g. "reference"
  std::string backend;              ///< physics backend name, "soft" or "box2d"
  std::int64_t quake = 0;           ///< period index: quakes done at a period end, else the
                                    ///< quake whose period is in progress
  std::int64_t stepInPeriod = 0;    ///< steps into that period (stepsPerPeriod at a period end)
  bool periodEnd = true;            ///< taken at a period end (just before the next quake)
  double time = 0.0;                ///< t [s]
  double bigPsi = 0.0;              ///< Ψ, paper eq. 4 (0 mixed, 1 segregated)
  double rAst = 0.0;                ///< R_ast [m]; ~22 for the paper's 1000 grains
  double quakePeriod = 12.5;        ///< T [s]
  double quakeDuration = 1.25;      ///< T_S [s]
  std::vector<double> radius;       ///< R_i [m], length n
  std::vector<std::uint8_t> large;  ///< 1 for the large population, length n
  std::vector<double> x, y;         ///< position relative to O [m], length n
  std::vector<double> angle;        ///< orientation [rad] (in [0, 2π) when read from a file)
  bool hasContacts = false;         ///< whether `contacts` was recorded (empty may mean none)
  std::vector<SnapshotContact> contacts;  ///< touching pairs, when recorded

  std::size_t size() const { return radius.size(); }
  /// True while the field is reversed (t in [N T, N T + T_S), N ≥ 1), never at a period end.
  bool shaking() const;
};

/// Copies what a picture needs out of the world; contacts too when `withContacts`.
Snapshot takeSnapshot(const World& world, bool withContacts);

}  // namespace rubble::sim
