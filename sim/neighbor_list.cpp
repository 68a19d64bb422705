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
  buildSkin_ = skin;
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
  xBuild_.assign(grainCount, 0.0);
  yBuild_.assign(grainCount, 0.0);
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
  candidates_.reserve(64);
}

std::uint64_t NeighborList::bucketOf(std::int64_t cx, std::int64_t cy) const {
  // Fibonacci hashing: the top bits of a multiplicative hash are well mixed (the low and middle
  // bits of a product depend only on the low bits of its factors).
  const auto ux = static_cast<std::uint64_t>(cx), uy = static_cast<std::uint64_t>(cy);
  return ((ux * 0x9E3779B97F4A7C15ULL) ^ uy) * 0xC2B2AE3D27D4EB4FULL >> shift_;
}

void NeighborList::build(const GrainModel& model, const GrainState& state, double skin) {
  const std::size_t n = model.size();
  ++builds_;
  buildSkin_ = std::min(skin, skin_);
  first_.swap(oldFirst_);
  second_.swap(oldSecond_);
  history_.swap(oldHistory_);
  touching_.swap(oldTouching_);
  first_.clear();
  second_.clear();
  history_.clear();
  touching_.clear();

  // Counting sort of grains into hash buckets; ascending index inside each bucket.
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
    for (std::size_t i = 0; i < n; ++i)
      bucketGrains_[bucketStart_[bucketOf(cellX_[i], cellY_[i])]++] = static_cast<std::uint32_t>(i);
    for (std::size_t b = bucketStart_.size() - 1; b > 0; --b) bucketStart_[b] = bucketStart_[b - 1];
    bucketStart_[0] = 0;
  }

  std::size_t old = 0;  // merge cursor into the previous (sorted) pair list
  const std::size_t oldSize = oldFirst_.size();
  for (std::size_t i = 0; i < n; ++i) {
    candidates_.clear();
    const double xi = state.x[i], yi = state.y[i], ri = model.radius[i];
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const std::int64_t cx = cellX_[i] + dx, cy = cellY_[i] + dy;
        const std::uint64_t b = bucketOf(cx, cy);
        for (std::uint32_t k = bucketStart_[b]; k < bucketStart_[b + 1]; ++k) {
          const std::uint32_t j = bucketGrains_[k];
          if (j <= i || cellX_[j] != cx || cellY_[j] != cy) continue;  // hash collisions
          const double ex = state.x[j] - xi, ey = state.y[j] - yi;
          const double cut = ri + model.radius[j] + buildSkin_;
          if (ex * ex + ey * ey < cut * cut) candidates_.push_back(j);
        }
      }
    }
    std::sort(candidates_.begin(), candidates_.end());
    for (std::uint32_t j : candidates_) {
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
  for (const auto* v : {&history_, &oldHistory_, &xBuild_, &yBuild_})
    bytes += v->capacity() * sizeof(double);
  bytes += (touching_.capacity() + oldTouching_.capacity()) * sizeof(std::uint8_t);
  bytes += (cellX_.capacity() + cellY_.capacity()) * sizeof(std::int64_t);
  return bytes;
}

}  // namespace rubble::sim
