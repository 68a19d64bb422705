#pragma once
// Checkpoints (checkpoint.bin; format in docs/FORMATS.md): what a run needs to continue with
// results bit-identical to an uninterrupted one: the resolved scene, the grain model's radii and
// populations, and the World's whole mutable state (sim/world_state.h: clock, grain arrays with
// the forces Verlet's next half-kick uses, contact history, counters). Versioned and
// checksummed; every length is checked against the bytes left before it is used, so loading a
// damaged file is an error that names it, never a crash.

#include <cstdint>
#include <memory>
#include <string>

#include "sim/result.h"
#include "sim/world.h"

namespace rubble::sim {

/// Current checkpoint format version (2: the WorldState with its counters; 1 is refused).
inline constexpr std::uint32_t kCheckpointVersion = 2;

/// Serialises the world; `seriesRows` is how many series rows the run had written.
std::string encodeCheckpoint(const World& world, std::int64_t seriesRows);

/// A decoded checkpoint.
struct Checkpoint {
  std::unique_ptr<World> world;
  std::int64_t seriesRows = 0;
};
/// Decodes and rebuilds the world through World::fromState; `source` names the file in messages.
Result<Checkpoint> decodeCheckpoint(const std::string& bytes, const std::string& source);

}  // namespace rubble::sim
