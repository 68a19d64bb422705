#include "sim/neighbor_list.h"

#include <algorithm>
#include <cmath>

namespace rubble::sim {
namespace {

std::int64_t cellIndex(double v, double cell) {
  const double c = std::floor(v / cell);
  // A non-finite or absurd coordinate goes to one far cell; the World's health check reports it.
  if (!(std::abs(c) < 4e15)) return 0x7fffffffffffLL;
  return static_cast<std::int64_t>(c);
}

}  // namespace

void NeighborList::configure(double skin, double maxRadius, std::size_t grainCount) {
  skin_ = skin;
  cell_ = 2.0 * maxRadius + skin;
  builds_ = 0;
  std::uint64_t buckets = 16;
  shift_ = 60;
  while (buckets < 2 * grainCount) {
    buckets *= 2;
    --shift_;
  }
  bucketStart_.assign(buckets + 1, 0);
  bucketGrains_.assign(grainCount, 0);
  cellX_.assign(grainCount, 0);
  cellY_.assign(grainCount, 0);
  sortedCellX_.assign(grainCount, 0);
  sortedCellY_.assign(grainCount, 0);
  sortedX_.assign(grainCount, 0.0);
  sortedY_.assign(grainCount, 0.0);
  sortedReach_.assign(grainCount, 0.0);
  xBuild_.assign(grainCount, 0.0);
  yBuild_.assign(grainCount, 0.0);
  margin_.assign(grainCount, 0.5 * skin);
  limit2_.assign(grainCount, 0.25 * skin * skin);
  const std::size_t guess = 8 * grainCount;  // ~3 contacts + skin neighbours per grain
  for (auto* v : {&first_, &second_, &oldFirst_, &oldSecond_}) {
    v->clear();
    v->reserve(guess);
  }
  history_.clear();
  history_.reserve(guess);
  oldHistory_.clear();
  oldHistory_.reserve(guess);
  touching_.clear();
  touching_.reserve(guess);
  oldTouching_.clear();
  oldTouching_.reserve(guess);
  candidates_.resize(64);
}

std::uint64_t NeighborList::bucketOf(std::int64_t cx, std::int64_t cy) const {
  // Fibonacci hashing: the top bits of a multiplicative hash are well mixed (the low and middle
  // bits of a product depend only on the low bits of its factors).
  const auto ux = static_cast<std::uint64_t>(cx), uy = static_cast<std::uint64_t>(cy);
  return ((ux * 0x9E3779B97F4A7C15ULL) ^ uy) * 0xC2B2AE3D27D4EB4FULL >> shift_;
}

void NeighborList::build(const GrainModel& model, const GrainState& state) {
  std::fill(margin_.begin(), margin_.end(), 0.5 * skin_);
  buildWithMargins(model, state);
}

void NeighborList::build(const GrainModel& model, const GrainState& state, const double* margin) {
  const double largest = 0.5 * skin_;
  for (std::size_t i = 0; i < margin_.size(); ++i) {
    const double h = margin[i];
    margin_[i] = !(h <= largest) ? largest : h > 0.0 ? h : 0.0;
  }
  buildWithMargins(model, state);
}

void NeighborList::buildWithMargins(const GrainModel& model, const GrainState& state) {
  const std::size_t n = model.size();
  ++builds_;
  for (std::size_t i = 0; i < n; ++i) limit2_[i] = margin_[i] * margin_[i];
  first_.swap(oldFirst_);
  second_.swap(oldSecond_);
  history_.swap(oldHistory_);
  touching_.swap(oldTouching_);
  first_.clear();
  second_.clear();
  history_.clear();
  touching_.clear();

  // Counting sort of grains into hash buckets; ascending index inside each bucket. What the scan
  // below reads of a grain is copied in bucket order (index, cell, position, R + h), so that
  // the scan runs over contiguous memory.
  std::fill(bucketStart_.begin(), bucketStart_.end(), 0u);
  for (std::size_t i = 0; i < n; ++i) {
    cellX_[i] = cellIndex(state.x[i], cell_);
    cellY_[i] = cellIndex(state.y[i], cell_);
    ++bucketStart_[bucketOf(cellX_[i], cellY_[i]) + 1];
    xBuild_[i] = state.x[i];
    yBuild_[i] = state.y[i];
  }
  for (std::size_t b = 1; b < bucketStart_.size(); ++b) bucketStart_[b] += bucketStart_[b - 1];
  {
    // bucketStart_[b] is used as a fill cursor, then restored by the shift below.
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t k = bucketStart_[bucketOf(cellX_[i], cellY_[i])]++;
      bucketGrains_[k] = static_cast<std::uint32_t>(i);
      sortedCellX_[k] = cellX_[i];
      sortedCellY_[k] = cellY_[i];
      sortedX_[k] = state.x[i];
      sortedY_[k] = state.y[i];
      sortedReach_[k] = model.radius[i] + margin_[i];
    }
    for (std::size_t b = bucketStart_.size() - 1; b > 0; --b) bucketStart_[b] = bucketStart_[b - 1];
    bucketStart_[0] = 0;
  }

  const std::uint32_t* start = bucketStart_.data();
  const std::uint32_t* grains = bucketGrains_.data();
  const std::int64_t* sortedCx = sortedCellX_.data();
  const std::int64_t* sortedCy = sortedCellY_.data();
  const double* sx = sortedX_.data();
  const double* sy = sortedY_.data();
  const double* reach = sortedReach_.data();
  std::size_t old = 0;  // merge cursor into the previous (sorted) pair list
  const std::size_t oldSize = oldFirst_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t ci = cellX_[i], cj = cellY_[i];
    std::uint64_t cellBucket[9];
    std::size_t room = 0;
    for (int c = 0; c < 9; ++c) {
      cellBucket[c] = bucketOf(ci + c % 3 - 1, cj + c / 3 - 1);
      room += start[cellBucket[c] + 1] - start[cellBucket[c]];
    }
    if (candidates_.size() < room) candidates_.resize(room);
    std::uint32_t* cand = candidates_.data();
    std::size_t m = 0;
    const double xi = state.x[i], yi = state.y[i], ri = model.radius[i] + margin_[i];
    for (int c = 0; c < 9; ++c) {
      const std::int64_t cx = ci + c % 3 - 1, cy = cj + c / 3 - 1;
      const std::uint64_t b = cellBucket[c];
      // No branch per grain (which of them pass follows no pattern): every one is written and
      // counted if it is a later grain of this very cell (not a hash collision) within reach.
      for (std::uint32_t k = start[b]; k < start[b + 1]; ++k) {
        const std::uint32_t j = grains[k];
        const double ex = sx[k] - xi, ey = sy[k] - yi;
        const double cut = ri + reach[k];
        cand[m] = j;
        m += (j > i) & (sortedCx[k] == cx) & (sortedCy[k] == cy) & (ex * ex + ey * ey < cut * cut);
      }
    }
    std::sort(cand, cand + m);
    for (std::size_t c = 0; c < m; ++c) {
      const std::uint32_t j = cand[c];
      while (old < oldSize && (oldFirst_[old] < i || (oldFirst_[old] == i && oldSecond_[old] < j)))
        ++old;
      const bool kept = old < oldSize && oldFirst_[old] == i && oldSecond_[old] == j;
      first_.push_back(static_cast<std::uint32_t>(i));
      second_.push_back(j);
      history_.push_back(kept ? oldHistory_[old] : 0.0);
      touching_.push_back(kept ? oldTouching_[old] : 0);
    }
  }
}

std::size_t NeighborList::memoryBytes() const {
  std::size_t bytes = 0;
  for (const auto* v :
       {&first_, &second_, &oldFirst_, &oldSecond_, &bucketStart_, &bucketGrains_, &candidates_})
    bytes += v->capacity() * sizeof(std::uint32_t);
  for (const auto* v : {&history_, &oldHistory_, &xBuild_, &yBuild_, &margin_, &limit2_,
                        &sortedX_, &sortedY_, &sortedReach_})
    bytes += v->capacity() * sizeof(double);
  bytes += (touching_.capacity() + oldTouching_.capacity()) * sizeof(std::uint8_t);
  bytes += (cellX_.capacity() + cellY_.capacity() + sortedCellX_.capacity() +
            sortedCellY_.capacity()) *
           sizeof(std::int64_t);
  return bytes;
}

}  // namespace rubble::sim
