#include "sim/state_hash.h"

namespace rubble::sim {

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;  // the 64-bit FNV prime
  }
  return h;
}

std::uint64_t stateHash(const GrainState& state) {
  std::uint64_t h = kFnvBasis;
  for (const auto* v : {&state.x, &state.y, &state.vx, &state.vy, &state.angle, &state.omega})
    h = fnv1a(v->data(), v->size() * sizeof(double), h);
  return h;
}

}  // namespace rubble::sim
