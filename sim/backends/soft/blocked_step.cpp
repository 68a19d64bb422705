// The blocked step of the soft backend (soft_backend.h): one step's stages chunk by chunk.

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "sim/backends/soft/soft_backend.h"
#include "sim/backends/soft/sweeps.h"

namespace rubble::sim::soft {

// The chunks of blockedStep: each chunk_ grains, its rows, and how far its rows reach.
void SoftBackend::chunkRows() {
  const std::size_t n = invRadius_.size(), count = list_.size();
  const std::size_t chunks = (n + chunk_ - 1) / chunk_;
  chunkRows_.assign(chunks + 1, 0);
  chunkReach_.assign(chunks, 0);
  std::size_t k = 0;
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t end = std::min(n, (c + 1) * chunk_);
    std::size_t reach = end;
    for (; k < count && list_.first()[k] < end; ++k)
      reach = std::max<std::size_t>(reach, list_.second()[k] + 1);
    chunkRows_[c + 1] = k;
    chunkReach_[c] = reach;
  }
}

// One step on one part whose list the last closing kick showed to stay valid (closingKickLook):
// no rebuild can come, so the stages run chunk by chunk while a chunk's grains are in the cache —
// the opening sweep as far as the chunk's rows reach, the pair loop over its rows, the closing
// kick of its grains (their forces are complete: every pair that adds to a grain lies in its row
// or an earlier one). The same operations on the same values in the same order as the four
// stages one after the other, so the same bits.
void SoftBackend::blockedStep(const StepInput& in, const GrainModel& model, GrainState& s) {
  Part& part = parts_[0];
  const std::size_t n = model.size();
  const PairArrays view = pairs();
  const GrainArrays g = grains(model, s);
  ContactTotals sum = totals_;
  std::int64_t contacts = 0, sliding = 0;
  PairPart rows;
  rows.grainBegin = 0;
  rows.grainEnd = static_cast<std::uint32_t>(n);
  std::size_t opened = 0;
  int stale = 0, lookStale = 0;
  for (std::size_t c = 0, chunks = chunkRows_.size() - 1; c < chunks; ++c) {
    if (chunkReach_[c] > opened) {
      stale |= openSweepFor(isa_, true,
                            sweepArrays(list_, opened, chunkReach_[c], in, model, s, nullptr,
                                        nullptr, nullptr, uwr_.data(), vpx_.data(), vpy_.data()));
      opened = chunkReach_[c];
    }
    rows.pairBegin = chunkRows_[c];
    rows.pairEnd = chunkRows_[c + 1];
    ContactTotals t = sum;
    kernel_(params_, view, rows, g, in.dt, t, part.scratch);
    contacts += t.contacts;
    sliding += t.sliding;
    sum.maxOverlapRatio = t.maxOverlapRatio;
    sum.worstI = t.worstI;
    sum.worstJ = t.worstJ;
    const std::size_t begin = c * chunk_, end = std::min(n, begin + chunk_);
    lookStale |= closeLookFor(isa_, lookArrays(list_, begin, end, in.dt, model, s));
  }
  if (stale) {  // the look-ahead saw what the sweep sees: only a broken invariant gets here
    std::fprintf(stderr, "soft backend: a grain outran its list in a blocked step (state edited "
                         "without World::stateChanged?)\n");
    std::abort();
  }
  part.totals = sum;
  part.totals.contacts = contacts;
  part.totals.sliding = sliding;
  lookStale_ = lookStale;
  ++blockedSteps_;
}

}  // namespace rubble::sim::soft
