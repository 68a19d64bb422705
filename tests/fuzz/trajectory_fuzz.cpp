// libFuzzer target: the trajectory reader (sim/io/trajectory.h) and what reads its frames
// (frame selection, the XYZ and LAMMPS exports). The first input byte picks a mode: odd, the
// rest is the file as is; even, the harness first writes the checksums a writer would (the
// header's after its stated length, each record's after its stated length), so the fuzzer
// reaches the decoding behind them. The file lives in memory (memfd). Seeds: trajectories of
// real runs (scripts/fuzz.sh).

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "sim/io/binary_codec.h"
#include "sim/io/export_formats.h"
#include "sim/io/frame_select.h"
#include "sim/io/trajectory.h"
#include "sim/state_hash.h"

namespace {

// Rewrites the checksums a writer would have written, walking the stated lengths.
void fixChecksums(std::string& b) {
  auto seal = [&](std::size_t begin, std::size_t end) {  // checksum of [begin, end) at end
    if (end + 8 > b.size() || end < begin) return false;
    const std::uint64_t sum = rubble::sim::fnv1a(b.data() + begin, end - begin);
    std::memcpy(b.data() + end, &sum, 8);
    return true;
  };
  if (b.size() < 16) return;
  std::uint32_t bodyLen = 0;
  std::memcpy(&bodyLen, b.data() + 12, 4);
  std::size_t at = 16 + std::size_t{bodyLen};
  if (!seal(0, at)) return;
  at += 8;
  while (at + 8 <= b.size()) {  // records: u32 tag, u32 payload length, payload, checksum
    std::uint32_t length = 0;
    std::memcpy(&length, b.data() + at + 4, 4);
    const std::size_t end = at + 8 + std::size_t{length};
    if (!seal(at, end)) return;
    at = end + 8;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rubble::sim;
  if (size < 1) return 0;
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 0) fixChecksums(bytes);
  UniqueFd fd(::memfd_create("trajectory", MFD_CLOEXEC));
  if (!fd.valid() || !writeAll(fd.get(), bytes.data(), bytes.size())) return 0;
  const std::string path = "/proc/self/fd/" + std::to_string(fd.get());
  auto reader = TrajectoryReader::open(path);
  if (!reader) {
    if (reader.error().message.empty()) std::abort();
    return 0;
  }
  const TrajectoryHeader& h = reader->header();
  for (std::size_t i = 0; i < reader->frames().size() && i < 64; ++i) {
    auto frame = reader->read(i);
    if (!frame) continue;
    if (frame->size() != h.size()) std::abort();
    (void)toExtendedXyz(h.pile, *frame, absoluteStep(*frame, h.stepsPerPeriod));
    (void)toLammpsDump(h.pile, *frame, absoluteStep(*frame, h.stepsPerPeriod));
  }
  std::string note;
  (void)periodEndFrame(*reader, 1, note);
  (void)nearestTimeFrame(*reader, 12.5, note);
  (void)framesInRange(*reader, 0, 1000, 1);
  return 0;
}
