#pragma once
// Verlet neighbour list over an unbounded plane (grains fly far out during quakes): a spatial
// hash of square cells, rebuilt when some grain has moved half the skin since the last build.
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
  /// Squared displacement beyond which a grain may miss a pair: (s/2)² [m²] for the skin s of
  /// the last build. The backend tracks max |r - r_build|² while it drifts the grains and
  /// rebuilds past this.
  double staleLimit2() const { return 0.25 * buildSkin_ * buildSkin_; }
  /// The skin of the last build [m].
  double buildSkin() const { return buildSkin_; }
  /// Positions at the last build [m], length n.
  const double* xBuild() const { return xBuild_.data(); }
  const double* yBuild() const { return yBuild_.data(); }
  /// Rebuilds the pairs with |r_j - r_i| < R_i + R_j + skin, carrying each surviving pair's
  /// tangential history and touching flag over. Allocation-free once the buffers have grown to the
  /// pile's needs.
  void build(const GrainModel& model, const GrainState& state) { build(model, state, skin_); }
  /// The same with a smaller skin for this build, min(skin, configured skin) [m]: fewer pairs
  /// when grains are slow, so that a build lasts long anyway (the cells stay as configured).
  void build(const GrainModel& model, const GrainState& state, double skin);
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

  double skin_ = 0.3;       // the configured (largest) skin [m]
  double buildSkin_ = 0.3;  // the skin of the last build [m]
  double cell_ = 1.0;
  std::int64_t builds_ = 0;
  std::vector<std::uint32_t> first_, second_;  // pair (i, j), i < j, sorted; length P
  std::vector<double> history_;                // tangential displacement ξ [m]; length P
  std::vector<std::uint8_t> touching_;         // 1 if the pair overlapped at the last step; P
  std::vector<std::uint32_t> oldFirst_, oldSecond_;
  std::vector<double> oldHistory_;
  std::vector<std::uint8_t> oldTouching_;
  std::vector<double> xBuild_, yBuild_;      // positions at the last build [m]; length n
  std::vector<std::int64_t> cellX_, cellY_;  // cell of each grain; length n
  std::vector<std::uint32_t> bucketStart_;   // CSR over hash buckets; length buckets + 1
  std::vector<std::uint32_t> bucketGrains_;  // grains sorted by bucket, ascending index; n
  std::vector<std::uint32_t> candidates_;    // scratch for one row
  unsigned shift_ = 60;                      // 64 - log2(bucket count)
};

}  // namespace rubble::sim
