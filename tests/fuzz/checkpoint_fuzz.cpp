// libFuzzer target: the checkpoint decoder (sim/io/checkpoint.h). The input is a checkpoint
// without its last 8 bytes; the harness appends the FNV-1a checksum a writer would, so the
// fuzzer explores the structure behind the checksum (absurd sizes, counts, clocks, states)
// instead of being stopped by it. A decoded world is stepped a few times: restore() must have
// refused any state a step cannot take. Seeds: checkpoints of real runs (scripts/fuzz.sh).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sim/io/checkpoint.h"
#include "sim/state_hash.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rubble::sim;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::uint64_t sum = fnv1a(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  auto cp = decodeCheckpoint(bytes, "<fuzz>");
  if (!cp) {
    if (cp.error().message.empty()) std::abort();
    return 0;
  }
  World& w = *cp->world;
  if (w.model().size() <= 200)
    for (int k = 0; k < 20 && w.step() != StepOutcome::Failed; ++k) {
    }
  (void)encodeCheckpoint(w, cp->seriesRows);
  return 0;
}
