#pragma once
// Verlet neighbour list over an unbounded plane (grains fly far out during quakes): a spatial
// hash of square cells. Each grain i has a margin h_i of its own at a build (at most skin/2): the
// list holds every pair with |r_j - r_i| < R_i + R_j + h_i + h_j, so it stays complete while
// every grain is within its margin of where it was at the build (a listed-out pair is then still
// apart: |r_j - r_i| > R_i + R_j); it is rebuilt once some grain has moved past its margin.
// Pairs are kept sorted by (i, j), i < j, so the order in which contact forces are summed does not
// depend on when the list was built: results are bit-identical across rebuild schedules (and
// thus across checkpoint restarts). Users: the soft backend (contact pairs with their history)
// and the overlap relaxation (sim/relax.cpp, with no skin).

#include <cstdint>
#include <vector>

#include "sim/grains.h"

namespace rubble::sim {

class NeighborList {
 public:
  /// skin [m] (typ. 0.3), the largest a build may use; maxRadius = largest R_i [m], fixes the
  /// cell size 2 maxRadius + skin.
  void configure(double skin, double maxRadius, std::size_t grainCount);
  /// Per grain, the squared displacement beyond which it may miss a pair: h_i² [m²] for its
  /// margin h_i at the last build (length n). The backend compares |r_i - r_build,i|² with it
  /// while it drifts the grains and rebuilds past it.
  const double* staleLimit2() const { return limit2_.data(); }
  /// Positions at the last build [m], length n.
  const double* xBuild() const { return xBuild_.data(); }
  const double* yBuild() const { return yBuild_.data(); }
  /// Rebuilds the pairs with |r_j - r_i| < R_i + R_j + skin (every margin skin/2), carrying each
  /// surviving pair's tangential history and touching flag over. Allocation-free once the buffers
  /// have grown to the pile's needs.
  void build(const GrainModel& model, const GrainState& state);
  /// The same with margin[i] [m] for grain i (clamped to [0, skin/2]; NaN: skin/2): a thin margin for a slow
  /// grain lists fewer pairs, a wide one for a fast grain keeps the build alive longer (the
  /// cells stay as configured).
  void build(const GrainModel& model, const GrainState& state, const double* margin);
  /// Number of pairs.
  std::size_t size() const { return first_.size(); }
  /// Rebuilds since configure().
  std::int64_t builds() const { return builds_; }
  /// Bytes its buffers hold (capacity).
  std::size_t memoryBytes() const;

  const std::uint32_t* first() const { return first_.data(); }
  const std::uint32_t* second() const { return second_.data(); }
  double* history() { return history_.data(); }
  const double* history() const { return history_.data(); }
  std::uint8_t* touching() { return touching_.data(); }
  const std::uint8_t* touching() const { return touching_.data(); }

 private:
  std::uint64_t bucketOf(std::int64_t cx, std::int64_t cy) const;

  void buildWithMargins(const GrainModel& model, const GrainState& state);

  double skin_ = 0.3;  // the configured (largest) skin [m]
  double cell_ = 1.0;
  std::int64_t builds_ = 0;
  std::vector<std::uint32_t> first_, second_;  // pair (i, j), i < j, sorted; length P
  std::vector<double> history_;                // tangential displacement ξ [m]; length P
  std::vector<std::uint8_t> touching_;         // 1 if the pair overlapped at the last step; P
  std::vector<std::uint32_t> oldFirst_, oldSecond_;
  std::vector<double> oldHistory_;
  std::vector<std::uint8_t> oldTouching_;
  std::vector<double> xBuild_, yBuild_;      // positions at the last build [m]; length n
  std::vector<double> margin_, limit2_;      // h_i and h_i² of the last build [m], [m²]; n
  std::vector<std::int64_t> cellX_, cellY_;  // cell of each grain; length n
  std::vector<std::uint32_t> bucketStart_;   // CSR over hash buckets; length buckets + 1
  std::vector<std::uint32_t> bucketGrains_;  // grains sorted by bucket, ascending index; n
  std::vector<std::int64_t> sortedCellX_, sortedCellY_;  // their cells, in that order; n
  std::vector<double> sortedX_, sortedY_, sortedReach_;  // their positions, R + h [m]; n
  std::vector<std::uint32_t> candidates_;    // scratch for one row (grows, never shrinks)
  unsigned shift_ = 60;                      // 64 - log2(bucket count)
};

}  // namespace rubble::sim
