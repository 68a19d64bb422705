#pragma once
// Hashes of bytes and of grain state: FNV-1a 64, used as the checksum of every binary record
// (docs/FORMATS.md) and as the determinism tests' golden value. Kept in the core so that the
// file formats and the tests share one definition.

#include <cstddef>
#include <cstdint>

#include "sim/grains.h"

namespace rubble::sim {

/// FNV-1a offset basis (the hash of no bytes).
inline constexpr std::uint64_t kFnvBasis = 0xcbf29ce484222325ULL;

/// FNV-1a 64 over `size` bytes, continuing from `h`.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h = kFnvBasis);
/// Hash of the bits of x, y, vx, vy, angle, ω (forces left out: they follow from the rest).
std::uint64_t stateHash(const GrainState& state);

}  // namespace rubble::sim
