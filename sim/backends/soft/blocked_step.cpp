// The blocked step of the soft backend (soft_backend.h): one step's stages chunk by chunk.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "sim/backends/soft/soft_backend.h"
#include "sim/backends/soft/sweeps.h"

namespace rubble::sim::soft {

// Each part's chunks of chunk_ grains with their rows and how far those rows reach, and the
// part's borders: the grains that other parts' pairs read during the pair loop — its first
// grains, the second grains of its incoming pairs (rows of earlier parts), and its last grains,
// the first grains of later parts' incoming pairs.
void SoftBackend::chunkRows() {
  const std::uint32_t* first = list_.first();
  const std::uint32_t* second = list_.second();
  for (Part& part : parts_) {
    const std::size_t begin = part.view.grainBegin, end = part.view.grainEnd;
    part.lowEnd = begin;
    for (std::uint32_t k : part.incoming)
      part.lowEnd = std::max<std::size_t>(part.lowEnd, second[k] + 1);
    part.highBegin = end;
    const std::size_t chunks = (end - begin + chunk_ - 1) / chunk_;
    part.chunkRows.assign(chunks + 1, part.view.pairEnd);
    part.chunkReach.assign(chunks, end);
    std::size_t k = part.view.pairBegin;
    for (std::size_t c = 0; c < chunks; ++c) {
      const std::size_t last = std::min(end, begin + (c + 1) * chunk_);
      std::size_t reach = last;
      part.chunkRows[c] = k;
      for (; k < part.view.pairEnd && first[k] < last; ++k)
        reach = std::max<std::size_t>(reach, second[k] + 1);
      part.chunkReach[c] = reach;
    }
  }
  for (std::size_t t = 1; t < parts_.size(); ++t)  // a later part's incoming pair reads first[k]
    for (std::uint32_t k : parts_[t].incoming) {
      std::size_t owner = 0;
      while (first[k] >= parts_[owner].view.grainEnd) ++owner;
      parts_[owner].highBegin = std::min<std::size_t>(parts_[owner].highBegin, first[k]);
    }
}

int SoftBackend::openRange(std::size_t begin, std::size_t end, const StepInput& in,
                           const GrainModel& model, GrainState& s) {
  if (begin >= end) return 0;
  const bool inPlace = this->inPlace();
  return openSweepFor(isa_, inPlace,
                      sweepArrays(list_, begin, end, in, model, s,
                                  inPlace ? nullptr : ux_.data() + begin,
                                  inPlace ? nullptr : uy_.data() + begin,
                                  inPlace ? nullptr : uw_.data() + begin, uwr_.data(),
                                  vpx_.data(), vpy_.data()));
}

int SoftBackend::closeRangeLooking(std::size_t begin, std::size_t end, double dt,
                                   const GrainModel& model, GrainState& s) {
  const bool inPlace = this->inPlace();
  return closeLookFor(isa_, inPlace,
                      lookArrays(list_, begin, end, dt, model, s, inPlace ? nullptr : ux_.data(),
                                 inPlace ? nullptr : uy_.data(), inPlace ? nullptr : uw_.data()));
}

// One step whose list the last closing kicks showed to stay valid (closingKickLook): no rebuild
// can come, so each part runs its stages chunk by chunk while a chunk's grains are in the cache
// — the opening sweep as far as the chunk's rows reach, the pair loop over its rows (its
// incoming pairs first, with the first chunk), the closing kick of its grains (complete: every
// pair that adds to a grain lies in the part's incoming pairs, in its row or in an earlier one).
// With several parts, each first opens its borders, the grains other parts read, and all wait
// for all. The same operations on the same values in the same order as the four stages one after
// the other, so the same bits.
void SoftBackend::blockedStep(const StepInput& in, const GrainModel& model, GrainState& s) {
  const int parts = static_cast<int>(parts_.size());
  if (parts > 1)
    forEachPart([&](int p) {
      Part& part = parts_[static_cast<std::size_t>(p)];
      const std::size_t lowEnd = std::min<std::size_t>(part.lowEnd, part.view.grainEnd);
      part.stale = openRange(part.view.grainBegin, lowEnd, in, model, s) |
                   openRange(std::max(part.highBegin, lowEnd), part.view.grainEnd, in, model, s);
      snapshotIncoming(part);
    });
  const PairArrays view = pairs();
  const GrainArrays g = grains(model, s);
  forEachPart([&](int p) {
    Part& part = parts_[static_cast<std::size_t>(p)];
    const std::size_t begin = part.view.grainBegin, end = part.view.grainEnd;
    // What is open: [begin, opened) and, with several parts, [stop, end).
    std::size_t opened = parts > 1 ? std::min(part.lowEnd, end) : begin;
    const std::size_t stop = parts > 1 ? std::max(part.highBegin, opened) : end;
    if (parts == 1) part.stale = 0;
    ContactTotals sum = totals_;
    std::int64_t contacts = 0, sliding = 0;
    PairPart rows = part.view;
    part.lookStale = 0;
    for (std::size_t c = 0, chunks = part.chunkReach.size(); c < chunks; ++c) {
      const std::size_t reach = std::min(part.chunkReach[c], stop);
      if (reach > opened) {
        part.stale |= openRange(opened, reach, in, model, s);
        opened = reach;
      }
      rows.pairBegin = part.chunkRows[c];
      rows.pairEnd = part.chunkRows[c + 1];
      if (c > 0) rows.incomingCount = 0;  // the incoming pairs go with the first chunk
      ContactTotals t = sum;
      kernel_(params_, view, rows, g, in.dt, t, part.scratch);
      contacts += t.contacts;
      sliding += t.sliding;
      sum.maxOverlapRatio = t.maxOverlapRatio;
      sum.worstI = t.worstI;
      sum.worstJ = t.worstJ;
      const std::size_t from = begin + c * chunk_, to = std::min(end, from + chunk_);
      part.lookStale |= closeRangeLooking(from, to, in.dt, model, s);
    }
    part.totals = sum;
    part.totals.contacts = contacts;
    part.totals.sliding = sliding;
  });
  for (const Part& part : parts_)
    if (part.stale) {  // the look-ahead saw what the sweep sees: only a broken invariant gets here
      std::fprintf(stderr, "soft backend: a grain outran its list in a blocked step (state "
                           "edited without World::stateChanged?)\n");
      std::abort();
    }
  ++blockedSteps_;
}

}  // namespace rubble::sim::soft
