#pragma once
// Checkpoints (format documented in docs/FORMATS.md): everything needed to continue a run with
// results bit-identical to an uninterrupted one: the resolved scene, the clock, every grain
// array (forces included, since Verlet's next half-kick uses them) and the backend's contact
// history. Versioned and checksummed; loading a damaged file is an error, never a crash.

#include <cstdint>
#include <memory>
#include <string>

#include "sim/result.h"
#include "sim/state_hash.h"
#include "sim/world.h"

namespace rubble::sim {

/// Current checkpoint format version.
inline constexpr std::uint32_t kCheckpointVersion = 1;

/// Serialises the world; `seriesRows` is how many series rows the run had written.
std::string encodeCheckpoint(const World& world, std::int64_t seriesRows);

/// A decoded checkpoint.
struct Checkpoint {
  std::unique_ptr<World> world;
  std::int64_t seriesRows = 0;
};
/// Decodes and rebuilds the world; `source` names the file in messages.
Result<Checkpoint> decodeCheckpoint(const std::string& bytes, const std::string& source);

}  // namespace rubble::sim
