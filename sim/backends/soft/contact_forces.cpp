#include "sim/backends/soft/contact_forces.h"

#include <algorithm>
#include <cmath>

namespace rubble::sim::soft {

namespace {
constexpr std::size_t kBlock = 128;  // engaged pairs per block: its arrays stay in L1 (~20 KB)
}  // namespace

/// One block of engaged pairs: the law's inputs gathered from the grain records, and its outputs.
/// Flags are 64-bit so that every array has the lane width of a double.
struct LawBlock {
  // Inputs, per pair (i, j).
  alignas(64) double dx[kBlock];         // x_j - x_i [m]
  alignas(64) double dy[kBlock];         // y_j - y_i [m]
  alignas(64) double rsum[kBlock];       // R_i + R_j [m]
  alignas(64) double dvx[kBlock];        // vx_i - vx_j, half step [m/s]
  alignas(64) double dvy[kBlock];        // vy_i - vy_j, half step [m/s]
  alignas(64) double dvpx[kBlock];       // vpx_i - vpx_j, predicted [m/s]
  alignas(64) double dvpy[kBlock];       // vpy_i - vpy_j, predicted [m/s]
  alignas(64) double wr[kBlock];         // ω_i R_i + ω_j R_j [m/s]
  alignas(64) double invRmax[kBlock];    // max(1/R_i, 1/R_j) [1/m]
  alignas(64) double hist[kBlock];       // ξ at the last step [m]
  alignas(64) std::int64_t old[kBlock];  // touched at the last step
  // Outputs.
  alignas(64) double fx[kBlock];           // force on i [N] (j gets the opposite)
  alignas(64) double fy[kBlock];           // force on i [N]
  alignas(64) double ft[kBlock];           // tangential force F_t [N] (torques R F_t)
  alignas(64) double xi[kBlock];           // new ξ [m]
  alignas(64) double ratio[kBlock];        // δ / min(R_i, R_j)
  alignas(64) std::int64_t now[kBlock];    // touches now
  alignas(64) std::int64_t slide[kBlock];  // at the Coulomb limit
};

ContactScratch::ContactScratch() : block_(std::make_unique<LawBlock>()) {}
ContactScratch::~ContactScratch() = default;
ContactScratch::ContactScratch(ContactScratch&&) noexcept = default;

void ContactScratch::reserve(std::size_t pairs) {
  if (engaged_.size() < pairs) engaged_.resize(pairs);
}

namespace {

// (1) Whether pair (i, j) is engaged: it touches now, or touched at the last step (its contact
// ends now). A pair that touched neither then nor now has ξ = 0 and no force: skipping it changes
// nothing. A NaN distance counts as touching, as a plain loop would take it.
inline int engaged(const GrainArrays& g, std::uint32_t i, std::uint32_t j, std::uint8_t touched) {
  const double dx = g.x[j] - g.x[i], dy = g.y[j] - g.y[i];
  const double rsum = g.radius[i] + g.radius[j];
  return (!(dx * dx + dy * dy >= rsum * rsum)) | touched;
}

// The law for one pair of the block, kFresh: a contact that began within this step (its onset
// time and dashpot weight, contact_law.h). The plain loop's expressions, so the same bits.
template <class Normal, bool kRotation, bool kFresh>
[[gnu::always_inline]] inline void law(const ContactParams& p, LawBlock& b, std::size_t l,
                                       double dt, double invDt) {
  const double dx = b.dx[l], dy = b.dy[l], rsum = b.rsum[l];
  const double d2 = dx * dx + dy * dy;
  const double d = std::sqrt(d2);
  const double inv = 1.0 / d;
  const double nx = dx * inv, ny = dy * inv;
  const double delta = rsum - d;
  const double vn = b.dvpx[l] * nx + b.dvpy[l] * ny;
  double slipTime = dt, dashWeight = 1.0;
  if constexpr (kFresh) {
    slipTime = onsetTime(delta, vn, dt);
    dashWeight = slipTime * invDt + 0.5;
  }
  const double fn = Normal::force(p, delta, dashWeight * vn);
  double vt = b.dvy[l] * nx - b.dvx[l] * ny;
  if constexpr (kRotation) vt += b.wr[l];
  const Tangential t = cundall(p, b.hist[l] + vt * slipTime, fn);
  b.fx[l] = -fn * nx - t.force * ny;
  b.fy[l] = -fn * ny + t.force * nx;
  b.ft[l] = t.force;
  b.xi[l] = t.xi;
  b.slide[l] = t.sliding;
  b.now[l] = !(d2 >= rsum * rsum);
  b.ratio[l] = delta * b.invRmax[l];
}

// (2) and (3): gather the block's inputs, then the law over it. kIncoming: the block lists
// incoming pairs by their place in part.incoming (state from the part's snapshot), else by
// their place in the list.
template <class Normal, bool kRotation, bool kIncoming>
[[gnu::always_inline]] inline void gatherAndLaw(const ContactParams& params,
                                                const PairArrays& pairs, const PairPart& part,
                                                const GrainArrays& g, const std::uint32_t* slots,
                                                std::size_t m, LawBlock& b, double dt) {
  for (std::size_t l = 0; l < m; ++l) {
    const std::uint32_t s = slots[l];
    const std::uint32_t k = kIncoming ? part.incoming[s] : s;
    const std::uint32_t i = pairs.first[k], j = pairs.second[k];
    b.dx[l] = g.x[j] - g.x[i];
    b.dy[l] = g.y[j] - g.y[i];
    b.rsum[l] = g.radius[i] + g.radius[j];
    b.dvx[l] = g.vx[i] - g.vx[j];
    b.dvy[l] = g.vy[i] - g.vy[j];
    b.dvpx[l] = g.vpx[i] - g.vpx[j];
    b.dvpy[l] = g.vpy[i] - g.vpy[j];
    if constexpr (kRotation) b.wr[l] = g.omega[i] * g.radius[i] + g.omega[j] * g.radius[j];
    b.invRmax[l] = std::max(g.invRadius[i], g.invRadius[j]);
    b.hist[l] = kIncoming ? part.incomingHistory[s] : pairs.history[k];
    b.old[l] = kIncoming ? part.incomingTouching[s] : pairs.touching[k];
  }
  const ContactParams p = params;  // a local copy: the block's stores cannot alias it
  const bool stepping = dt > 0.0;
  const double invDt = stepping ? 1.0 / dt : 0.0;
  // Every pair as an established contact, without a branch (this loop vectorises)...
  for (std::size_t l = 0; l < m; ++l) law<Normal, kRotation, false>(p, b, l, dt, invDt);
  // ...then the few fresh ones again with their onset (at attach no contact is fresh). The empty
  // asm keeps this loop scalar: vectorised, it would evaluate the onset for every pair.
  if (stepping)
    for (std::size_t l = 0; l < m; ++l)
      if (b.old[l] == 0) {
        asm volatile("");
        law<Normal, kRotation, true>(p, b, l, dt, invDt);
      }
}

template <class Normal, bool kRotation, bool kIncoming>
void gatherAndLawSse2(const ContactParams& p, const PairArrays& pairs, const PairPart& part,
                      const GrainArrays& g, const std::uint32_t* slots, std::size_t m, LawBlock& b,
                      double dt) {
  gatherAndLaw<Normal, kRotation, kIncoming>(p, pairs, part, g, slots, m, b, dt);
}
template <class Normal, bool kRotation, bool kIncoming>
[[gnu::target("avx2")]] void gatherAndLawAvx2(const ContactParams& p, const PairArrays& pairs,
                                              const PairPart& part, const GrainArrays& g,
                                              const std::uint32_t* slots, std::size_t m,
                                              LawBlock& b, double dt) {
  gatherAndLaw<Normal, kRotation, kIncoming>(p, pairs, part, g, slots, m, b, dt);
}
template <class Normal, bool kRotation, bool kIncoming>
[[gnu::target("avx512f")]] void gatherAndLawAvx512(const ContactParams& p, const PairArrays& pairs,
                                                   const PairPart& part, const GrainArrays& g,
                                                   const std::uint32_t* slots, std::size_t m,
                                                   LawBlock& b, double dt) {
  gatherAndLaw<Normal, kRotation, kIncoming>(p, pairs, part, g, slots, m, b, dt);
}

// The rest of the dashpot's pull of a pair that has just parted (attractive law): the force
// fn n that grain i loses and grain j gains.
struct Pull {
  double x, y;
};
inline Pull partingPull(const ContactParams& p, const GrainArrays& g, std::uint32_t i,
                        std::uint32_t j, double dt, double invDt) {
  const double dx = g.x[j] - g.x[i], dy = g.y[j] - g.y[i];
  const double d = std::sqrt(dx * dx + dy * dy), nx = dx / d, ny = dy / d;
  const double vn = (g.vpx[i] - g.vpx[j]) * nx + (g.vpy[i] - g.vpy[j]) * ny;
  const double after = onsetTime(d - (g.radius[i] + g.radius[j]), -vn, dt);
  const double fn = p.gamma * vn * (0.5 - after * invDt);
  return {fn * nx, fn * ny};
}

template <class Normal, bool kRotation, bool kSliding, Isa kIsa>
class PartLoop {
 public:
  PartLoop(const ContactParams& p, const PairArrays& pairs, const PairPart& part,
           const GrainArrays& g, double dt, ContactTotals& totals, ContactScratch& scratch)
      : p_(p),
        pairs_(pairs),
        part_(part),
        g_(g),
        dt_(dt),
        invDt_(dt > 0.0 ? 1.0 / dt : 0.0),
        totals_(totals),
        scratch_(scratch),
        maxRatio_(totals.maxOverlapRatio) {}

  void run() {
    std::uint32_t* list = scratch_.engaged();
    // Incoming pairs first: their second grains get these shares before any from own rows.
    std::size_t m = 0;
    for (std::size_t s = 0; s < part_.incomingCount; ++s) {
      const std::uint32_t k = part_.incoming[s];
      list[m] = static_cast<std::uint32_t>(s);
      m += engaged(g_, pairs_.first[k], pairs_.second[k], part_.incomingTouching[s]);
    }
    blocks<true>(list, m);
    m = 0;
    for (std::size_t k = part_.pairBegin; k < part_.pairEnd; ++k) {
      list[m] = static_cast<std::uint32_t>(k);
      m += engaged(g_, pairs_.first[k], pairs_.second[k], pairs_.touching[k]);
    }
    blocks<false>(list, m);
    flushRow();
    totals_.contacts = touching_;
    totals_.contactSteps = touching_;
    totals_.sliding = sliding_;
    totals_.slidingSteps = sliding_;
    totals_.maxOverlapRatio = maxRatio_;
  }

 private:
  template <bool kIncoming>
  void blocks(const std::uint32_t* list, std::size_t engaged) {
    LawBlock& b = scratch_.block();
    for (std::size_t base = 0; base < engaged; base += kBlock) {
      const std::size_t m = std::min(kBlock, engaged - base);
      const std::uint32_t* slots = list + base;
      if constexpr (kIsa == Isa::kAvx512)
        gatherAndLawAvx512<Normal, kRotation, kIncoming>(p_, pairs_, part_, g_, slots, m, b, dt_);
      else if constexpr (kIsa == Isa::kAvx2)
        gatherAndLawAvx2<Normal, kRotation, kIncoming>(p_, pairs_, part_, g_, slots, m, b, dt_);
      else
        gatherAndLawSse2<Normal, kRotation, kIncoming>(p_, pairs_, part_, g_, slots, m, b, dt_);
      for (std::size_t l = 0; l < m; ++l) {
        if constexpr (kIncoming)
          incomingShare(part_.incoming[slots[l]], b, l);
        else
          ownPair(slots[l], b, l);
      }
    }
  }

  // (4) An incoming pair: only its second grain (ours) gets its force; the pair's state and
  // statistics belong to the part that holds its first grain.
  void incomingShare(std::uint32_t k, const LawBlock& b, std::size_t l) {
    const std::uint32_t i = pairs_.first[k], j = pairs_.second[k];
    if (!b.now[l]) {
      if constexpr (Normal::kAttractive) {
        if (dt_ > 0.0) {
          const Pull pull = partingPull(p_, g_, i, j, dt_, invDt_);
          g_.fx[j] += pull.x;
          g_.fy[j] += pull.y;
        }
      }
      return;
    }
    g_.fx[j] -= b.fx[l];
    g_.fy[j] -= b.fy[l];
    if constexpr (kRotation) g_.torque[j] += g_.radius[j] * b.ft[l];
  }

  // (4) A pair of our rows. Rows come in order of i, and within row i only its pairs touch grain
  // i's sums: they are added in registers and stored when the row ends (the same additions, in
  // the same order). The second grain gets its share in memory unless a later part holds it.
  void ownPair(std::uint32_t k, const LawBlock& b, std::size_t l) {
    const std::uint32_t i = pairs_.first[k], j = pairs_.second[k];
    if (i != row_) {
      flushRow();
      row_ = i;
      rowX_ = g_.fx[i];
      rowY_ = g_.fy[i];
      rowT_ = g_.torque[i];
    }
    const bool ours = j < part_.grainEnd;
    if (!b.now[l]) {  // touched at the last step, not now: the contact is over
      if constexpr (Normal::kAttractive) {
        if (dt_ > 0.0) {  // just parted: the rest of the dashpot's pull
          const Pull pull = partingPull(p_, g_, i, j, dt_, invDt_);
          rowX_ -= pull.x;
          rowY_ -= pull.y;
          if (ours) {
            g_.fx[j] += pull.x;
            g_.fy[j] += pull.y;
          }
        }
      }
      pairs_.history[k] = 0.0;  // the history dies with the contact
      pairs_.touching[k] = 0;
      return;
    }
    pairs_.touching[k] = 1;
    pairs_.history[k] = b.xi[l];
    rowX_ += b.fx[l];
    rowY_ += b.fy[l];
    if (ours) {
      g_.fx[j] -= b.fx[l];
      g_.fy[j] -= b.fy[l];
    }
    if constexpr (kRotation) {
      rowT_ += g_.radius[i] * b.ft[l];
      if (ours) g_.torque[j] += g_.radius[j] * b.ft[l];
    }
    ++touching_;
    if constexpr (kSliding) sliding_ += b.slide[l];
    if (b.ratio[l] > maxRatio_) {  // rarely taken: the running maximum only grows
      maxRatio_ = b.ratio[l];
      totals_.worstI = i;
      totals_.worstJ = j;
    }
  }

  void flushRow() {
    if (row_ == kNoRow) return;
    g_.fx[row_] = rowX_;
    g_.fy[row_] = rowY_;
    g_.torque[row_] = rowT_;
    row_ = kNoRow;
  }

  static constexpr std::uint32_t kNoRow = 0xffffffffu;
  const ContactParams& p_;
  const PairArrays& pairs_;
  const PairPart& part_;
  const GrainArrays& g_;
  double dt_, invDt_;
  ContactTotals& totals_;
  ContactScratch& scratch_;
  std::uint32_t row_ = kNoRow;  // the row whose sums are in rowX_, rowY_, rowT_
  double rowX_ = 0.0, rowY_ = 0.0, rowT_ = 0.0;
  std::int64_t touching_ = 0, sliding_ = 0;
  double maxRatio_;
};

template <class Normal, bool kRotation, bool kSliding, Isa kIsa>
void contactForces(const ContactParams& params, const PairArrays& pairs, const PairPart& part,
                   const GrainArrays& grains, double dt, ContactTotals& totals,
                   ContactScratch& scratch) {
  PartLoop<Normal, kRotation, kSliding, kIsa>(params, pairs, part, grains, dt, totals, scratch)
      .run();
}

template <class Normal, Isa kIsa>
ContactKernel pick(bool rotation, bool sliding) {
  if (rotation)
    return sliding ? &contactForces<Normal, true, true, kIsa>
                   : &contactForces<Normal, true, false, kIsa>;
  return sliding ? &contactForces<Normal, false, true, kIsa>
                 : &contactForces<Normal, false, false, kIsa>;
}

template <class Normal>
ContactKernel pick(bool rotation, bool sliding, Isa isa) {
  switch (isa) {
    case Isa::kAvx512:
      return pick<Normal, Isa::kAvx512>(rotation, sliding);
    case Isa::kAvx2:
      return pick<Normal, Isa::kAvx2>(rotation, sliding);
    case Isa::kSse2:
      break;
  }
  return pick<Normal, Isa::kSse2>(rotation, sliding);
}

}  // namespace

ContactKernel contactKernel(bool attractive, bool rotation, bool sliding, Isa isa) {
  return attractive ? pick<Attractive>(rotation, sliding, isa)
                    : pick<NeverAttractive>(rotation, sliding, isa);
}

}  // namespace rubble::sim::soft
