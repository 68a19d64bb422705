#include "sim/backends/soft/contact_forces.h"

#include <immintrin.h>

#include <algorithm>
#include <array>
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
  alignas(64) std::uint32_t i[kBlock];   // the pair's grains, for adding the forces
  alignas(64) std::uint32_t j[kBlock];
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

std::size_t ContactScratch::memoryBytes() const {
  return engaged_.capacity() * sizeof(std::uint32_t) + sizeof(LawBlock);
}

void ContactScratch::reserve(std::size_t pairs) {
  // The vector passes below store a whole vector of indices where fewer may count: 16 spare.
  if (engaged_.size() < pairs + 16) engaged_.resize(pairs + 16);
}

namespace {

// (1) The pairs among `slots` (list indices, or places in an incoming list: `pair` maps them to
// list indices) that touch now or touched at the last step, compacted into `out` in order. A pair
// that touched neither then nor now has ξ = 0 and no force: skipping it changes nothing. A NaN
// distance counts as touching, as a plain loop would take it. No branch (about half the listed
// pairs touch, in no pattern a branch predictor could learn) and restrict-qualified arrays, so
// the loop is a few loads and compares per pair.
[[gnu::always_inline]] inline std::size_t engagedPairs(
    std::size_t begin, std::size_t end, const std::uint32_t* __restrict pair,
    const std::uint32_t* __restrict first, const std::uint32_t* __restrict second,
    const double* __restrict rsum, const std::uint8_t* __restrict touched,
    const double* __restrict x, const double* __restrict y, std::uint32_t* __restrict out) {
  std::size_t m = 0;
  for (std::size_t s = begin; s < end; ++s) {
    const std::uint32_t k = pair ? pair[s] : static_cast<std::uint32_t>(s);
    const std::uint32_t i = first[k], j = second[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i], r = rsum[k];
    out[m] = static_cast<std::uint32_t>(s);
    m += (!(dx * dx + dy * dy >= r * r)) | touched[s];
  }
  return m;
}

// (1) for a part's own rows (slots = list indices), vectorised: the same test, the same IEEE
// operations on the same operands (x_j - x_i, dx² + dy² against rsum², NaN counting as
// touching), so the same pairs in the same order. AVX2: gathers and a table of the 16 ways to
// keep some of 4 indices (AVX-512 fuses this test with the gather: fillOwnAvx512 below).
// GCC 12's own intrinsic headers start some intrinsics from an "undefined" vector and then warn
// that it may be used uninitialised (-Wmaybe-uninitialized): silenced for the functions that
// use them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// The byte shuffles that move the kept ones of 4 indices (bit l of the mask: keep index l) to
// the front, in order.
constexpr std::array<std::array<std::uint8_t, 16>, 16> keepTable() {
  std::array<std::array<std::uint8_t, 16>, 16> t{};
  for (int mask = 0; mask < 16; ++mask) {
    int k = 0;
    for (int l = 0; l < 4; ++l)
      if (mask & (1 << l)) {
        for (int b = 0; b < 4; ++b) t[mask][4 * k + b] = static_cast<std::uint8_t>(4 * l + b);
        ++k;
      }
    for (; k < 4; ++k)
      for (int b = 0; b < 4; ++b) t[mask][4 * k + b] = 0x80;  // zero: not counted anyway
  }
  return t;
}
alignas(64) constexpr auto kKeep = keepTable();

[[gnu::target("avx2")]] std::size_t engagedOwnAvx2(
    std::size_t begin, std::size_t end, const std::uint32_t* __restrict first,
    const std::uint32_t* __restrict second, const double* __restrict rsum,
    const std::uint8_t* __restrict touched, const double* __restrict x,
    const double* __restrict y, std::uint32_t* __restrict out) {
  std::size_t m = 0, s = begin;
  const __m128i lanes = _mm_setr_epi32(0, 1, 2, 3);
  for (; s + 4 <= end; s += 4) {
    const __m128i vi = _mm_loadu_si128(reinterpret_cast<const __m128i*>(first + s));
    const __m128i vj = _mm_loadu_si128(reinterpret_cast<const __m128i*>(second + s));
    const __m256d dx = _mm256_sub_pd(_mm256_i32gather_pd(x, vj, 8), _mm256_i32gather_pd(x, vi, 8));
    const __m256d dy = _mm256_sub_pd(_mm256_i32gather_pd(y, vj, 8), _mm256_i32gather_pd(y, vi, 8));
    const __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
    const __m256d r = _mm256_loadu_pd(rsum + s);
    const int apart = _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(r, r), _CMP_GE_OQ));
    std::uint32_t was4;
    __builtin_memcpy(&was4, touched + s, 4);
    const __m128i wasv = _mm_cvtepu8_epi32(_mm_cvtsi32_si128(static_cast<int>(was4)));
    const int was = _mm_movemask_ps(_mm_castsi128_ps(
        _mm_xor_si128(_mm_cmpeq_epi32(wasv, _mm_setzero_si128()), _mm_set1_epi32(-1))));
    const int keep = (~apart | was) & 0xf;
    const __m128i slots = _mm_add_epi32(_mm_set1_epi32(static_cast<int>(s)), lanes);
    const __m128i packed = _mm_shuffle_epi8(
        slots, _mm_load_si128(reinterpret_cast<const __m128i*>(kKeep[keep].data())));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + m), packed);
    m += static_cast<std::size_t>(__builtin_popcount(keep));
  }
  return m + engagedPairs(s, end, nullptr, first, second, rsum, touched, x, y, out + m);  // tail
}
#pragma GCC diagnostic pop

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

// (3) over a filled block: every pair as an established contact, without a branch (this loop
// vectorises), then the few fresh ones again with their onset (at attach no contact is fresh).
// The empty asm keeps the second loop scalar: vectorised, it would evaluate the onset for every
// pair. Inlined into each instruction-set variant, so each compiles it for its own ISA.
template <class Normal, bool kRotation>
[[gnu::always_inline]] inline void lawOverBlock(const ContactParams& params, std::size_t m,
                                                LawBlock& b, double dt) {
  const ContactParams p = params;  // a local copy: the block's stores cannot alias it
  const bool stepping = dt > 0.0;
  const double invDt = stepping ? 1.0 / dt : 0.0;
  for (std::size_t l = 0; l < m; ++l) law<Normal, kRotation, false>(p, b, l, dt, invDt);
  if (stepping)
    for (std::size_t l = 0; l < m; ++l)
      if (b.old[l] == 0) {
        asm volatile("");
        law<Normal, kRotation, true>(p, b, l, dt, invDt);
      }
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
    b.i[l] = i;
    b.j[l] = j;
    b.dx[l] = g.x[j] - g.x[i];
    b.dy[l] = g.y[j] - g.y[i];
    b.rsum[l] = pairs.radiusSum[k];
    b.dvx[l] = g.vx[i] - g.vx[j];
    b.dvy[l] = g.vy[i] - g.vy[j];
    b.dvpx[l] = g.vpx[i] - g.vpx[j];
    b.dvpy[l] = g.vpy[i] - g.vpy[j];
    if constexpr (kRotation) b.wr[l] = g.omegaR[i] + g.omegaR[j];
    b.invRmax[l] = pairs.invRadiusMax[k];
    b.hist[l] = kIncoming ? part.incomingHistory[s] : pairs.history[k];
    b.old[l] = kIncoming ? part.incomingTouching[s] : pairs.touching[k];
  }
  lawOverBlock<Normal, kRotation>(params, m, b, dt);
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

// (1)-(2) fused for a part's own rows, AVX-512: the engaged test of engagedOwnAvx512 on 8 listed
// pairs at a time, and the engaged ones' pair data compressed straight into the block (slot, i,
// j, x_j - x_i, y_j - y_i, R_i + R_j, max 1/R, ξ, the touching flag), so that nothing is looked up
// again through the slot; then the velocities of the block's pairs by vector gathers. The same
// IEEE operations on the same operands as engagedPairs and gatherAndLaw, so the same bits.
// Fills b from listed pair *s on until the block is nearly full or the rows end; returns the
// block's pairs; *s moves past the pairs looked at.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// The kept ones of 8 indices, to the front, stored as 8 (the lanes past them are junk).
[[gnu::target("avx512f"), gnu::always_inline]] inline void compress32(__mmask8 keep, __m256i v,
                                                                     std::uint32_t* out) {
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out),
                      _mm512_castsi512_si256(_mm512_maskz_compress_epi32(
                          static_cast<__mmask16>(keep), _mm512_castsi256_si512(v))));
}
// v[idx] for 8 indices in ascending order (lanes outside `live` are 0). The first grains of a
// part's rows come in order and a few pairs per row, so 8 of them usually span fewer than 16
// grains: then two masked loads of v[lo .. lo + 15] and a permute fetch them, fewer loads than
// a gather (a gather was the largest share of the pair loop's samples). The same values either
// way, so the same bits.
struct SortedIndices {
  __mmask8 live;
  bool near;  // hi - lo < 16
  __m256i idx;
  __m512i rel;  // idx - lo, as 64-bit lanes (used when near)
  std::uint32_t lo;
  __mmask8 low, high;  // the lanes of v[lo ..] and v[lo + 8 ..] to load
};
[[gnu::target("avx512f"), gnu::always_inline]] inline SortedIndices sortedIndices(
    __mmask8 live, __m256i idx, std::uint32_t lo, std::uint32_t hi) {
  SortedIndices s{live, hi - lo < 16, idx, _mm512_setzero_si512(), lo, 0, 0};
  if (s.near) {
    const unsigned span = hi - lo + 1;  // 1 .. 16 grains
    s.rel = _mm512_cvtepu32_epi64(_mm256_sub_epi32(idx, _mm256_set1_epi32(static_cast<int>(lo))));
    s.low = static_cast<__mmask8>(span >= 8 ? 0xff : (1u << span) - 1);
    s.high = static_cast<__mmask8>(span > 8 ? (1u << (span - 8)) - 1 : 0);
  }
  return s;
}
[[gnu::target("avx512f"), gnu::always_inline]] inline __m512d fetch(const SortedIndices& s,
                                                                   const double* v) {
  if (s.near) {
    const __m512d a = _mm512_maskz_loadu_pd(s.low, v + s.lo);
    const __m512d b = _mm512_maskz_loadu_pd(s.high, v + s.lo + 8);
    return _mm512_maskz_permutex2var_pd(s.live, a, s.rel, b);
  }
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), s.live, s.idx, v, 8);
}

// v_i - v_j for the live lanes (0 in the others); the i in ascending order.
[[gnu::target("avx512f"), gnu::always_inline]] inline __m512d gatherDiff(const SortedIndices& si,
                                                                        __m256i vj,
                                                                        const double* v) {
  return _mm512_sub_pd(fetch(si, v),
                       _mm512_mask_i32gather_pd(_mm512_setzero_pd(), si.live, vj, v, 8));
}

template <bool kRotation>
[[gnu::target("avx512f")]] std::size_t fillOwnAvx512(std::size_t& cursor, std::size_t end,
                                                     const PairArrays& pairs, const GrainArrays& g,
                                                     LawBlock& b, std::uint32_t* slots) {
  const std::uint32_t* __restrict first = pairs.first;
  const std::uint32_t* __restrict second = pairs.second;
  const double* __restrict rsum = pairs.radiusSum;
  const double* __restrict invRmax = pairs.invRadiusMax;
  const double* __restrict hist = pairs.history;
  const std::uint8_t* __restrict touched = pairs.touching;
  const double* __restrict x = g.x;
  const double* __restrict y = g.y;
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m512d zero = _mm512_setzero_pd();
  std::size_t m = 0, s = cursor;
  for (; s + 8 <= end && m <= kBlock - 8; s += 8) {
    const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(first + s));
    const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(second + s));
    const SortedIndices si = sortedIndices(0xff, vi, first[s], first[s + 7]);
    const __m512d dx =
        _mm512_sub_pd(_mm512_mask_i32gather_pd(zero, 0xff, vj, x, 8), fetch(si, x));
    const __m512d dy =
        _mm512_sub_pd(_mm512_mask_i32gather_pd(zero, 0xff, vj, y, 8), fetch(si, y));
    const __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
    const __m512d r = _mm512_loadu_pd(rsum + s);
    const __mmask8 apart = _mm512_cmp_pd_mask(d2, _mm512_mul_pd(r, r), _CMP_GE_OQ);
    const __m512i was = _mm512_cvtepu8_epi64(
        _mm_loadl_epi64(reinterpret_cast<const __m128i*>(touched + s)));
    const __mmask8 keep = static_cast<__mmask8>(~apart | _mm512_test_epi64_mask(was, was));
    const __m256i slot = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(s)), lanes);
    compress32(keep, slot, slots + m);
    compress32(keep, vi, b.i + m);
    compress32(keep, vj, b.j + m);
    _mm512_storeu_pd(b.dx + m, _mm512_maskz_compress_pd(keep, dx));
    _mm512_storeu_pd(b.dy + m, _mm512_maskz_compress_pd(keep, dy));
    _mm512_storeu_pd(b.rsum + m, _mm512_maskz_compress_pd(keep, r));
    _mm512_storeu_pd(b.invRmax + m, _mm512_maskz_compress_pd(keep, _mm512_loadu_pd(invRmax + s)));
    _mm512_storeu_pd(b.hist + m, _mm512_maskz_compress_pd(keep, _mm512_loadu_pd(hist + s)));
    _mm512_storeu_si512(b.old + m, _mm512_maskz_compress_epi64(keep, was));
    m += static_cast<std::size_t>(__builtin_popcount(keep));
  }
  if (s + 8 > end && m + (end - s) <= kBlock)  // the rows' last pairs, one at a time
    for (; s < end; ++s) {
      const std::uint32_t i = first[s], j = second[s];
      const double dx = x[j] - x[i], dy = y[j] - y[i], r = rsum[s];
      slots[m] = static_cast<std::uint32_t>(s);
      b.i[m] = i;
      b.j[m] = j;
      b.dx[m] = dx;
      b.dy[m] = dy;
      b.rsum[m] = r;
      b.invRmax[m] = invRmax[s];
      b.hist[m] = hist[s];
      b.old[m] = touched[s];
      m += (!(dx * dx + dy * dy >= r * r)) | touched[s];
    }
  cursor = s;
  // The velocities of the block's pairs, 8 at a time (the last lanes masked).
  for (std::size_t l = 0; l < m; l += 8) {
    // Lanes past m hold indices of an earlier block (or 0): masked off, never dereferenced.
    const std::size_t count = std::min<std::size_t>(8, m - l);
    const __mmask8 live = static_cast<__mmask8>(count == 8 ? 0xff : (1u << count) - 1);
    const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(b.i + l));
    const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(b.j + l));
    const SortedIndices si = sortedIndices(live, vi, b.i[l], b.i[l + count - 1]);
    _mm512_storeu_pd(b.dvx + l, gatherDiff(si, vj, g.vx));
    _mm512_storeu_pd(b.dvy + l, gatherDiff(si, vj, g.vy));
    _mm512_storeu_pd(b.dvpx + l, gatherDiff(si, vj, g.vpx));
    _mm512_storeu_pd(b.dvpy + l, gatherDiff(si, vj, g.vpy));
    if constexpr (kRotation)
      _mm512_storeu_pd(b.wr + l,
                       _mm512_add_pd(fetch(si, g.omegaR),
                                     _mm512_mask_i32gather_pd(zero, live, vj, g.omegaR, 8)));
  }
  return m;
}
#pragma GCC diagnostic pop

// (3) alone, over a block filled by fillOwnAvx512.
template <class Normal, bool kRotation>
[[gnu::target("avx512f")]] void lawAvx512(const ContactParams& params, std::size_t m, LawBlock& b,
                                          double dt) {
  lawOverBlock<Normal, kRotation>(params, m, b, dt);
}

// The rest of the dashpot's pull of a pair that has just parted (attractive law): the force
// fn n that grain i loses and grain j gains.
struct Pull {
  double x, y;
};
inline Pull partingPull(const ContactParams& p, const GrainArrays& g, std::uint32_t i,
                        std::uint32_t j, double rsum, double dt, double invDt) {
  const double dx = g.x[j] - g.x[i], dy = g.y[j] - g.y[i];
  const double d = std::sqrt(dx * dx + dy * dy), nx = dx / d, ny = dy / d;
  const double vn = (g.vpx[i] - g.vpx[j]) * nx + (g.vpy[i] - g.vpy[j]) * ny;
  const double after = onsetTime(d - rsum, -vn, dt);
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
    std::size_t m =
        engagedPairs(0, part_.incomingCount, part_.incoming, pairs_.first, pairs_.second,
                     pairs_.radiusSum, part_.incomingTouching, g_.x, g_.y, list);
    blocks<true>(list, m);
    if constexpr (kIsa == Isa::kAvx512) {
      LawBlock& b = scratch_.block();
      for (std::size_t s = part_.pairBegin; s < part_.pairEnd;) {
        const std::size_t filled = fillOwnAvx512<kRotation>(s, part_.pairEnd, pairs_, g_, b, list);
        lawAvx512<Normal, kRotation>(p_, filled, b, dt_);
        ownBlock(list, b, filled);
      }
      finish();
      return;
    } else if constexpr (kIsa == Isa::kAvx2)
      m = engagedOwnAvx2(part_.pairBegin, part_.pairEnd, pairs_.first, pairs_.second,
                         pairs_.radiusSum, pairs_.touching, g_.x, g_.y, list);
    else
      m = engagedPairs(part_.pairBegin, part_.pairEnd, nullptr, pairs_.first, pairs_.second,
                       pairs_.radiusSum, pairs_.touching, g_.x, g_.y, list);
    blocks<false>(list, m);
    finish();
  }

 private:
  void finish() {
    flushRow();
    totals_.contacts = touching_;
    totals_.contactSteps = touching_;
    totals_.sliding = sliding_;
    totals_.slidingSteps = sliding_;
    totals_.maxOverlapRatio = maxRatio_;
  }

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
      if constexpr (kIncoming)
        incomingBlock(b, m);
      else
        ownBlock(slots, b, m);
    }
  }

  // (4) Incoming pairs: only their second grains (ours) get their forces; the pairs' state and
  // statistics belong to the part that holds their first grains.
  void incomingBlock(const LawBlock& b, std::size_t m) {
    double* __restrict fx = g_.fx;
    double* __restrict fy = g_.fy;
    double* __restrict tq = g_.torque;
    const double* __restrict rad = g_.radius;
    for (std::size_t l = 0; l < m; ++l) {
      const std::uint32_t i = b.i[l], j = b.j[l];
      if (!b.now[l]) {
        if constexpr (Normal::kAttractive) {
          if (dt_ > 0.0) {
            const Pull pull = partingPull(p_, g_, i, j, b.rsum[l], dt_, invDt_);
            fx[j] += pull.x;
            fy[j] += pull.y;
          }
        }
        continue;
      }
      fx[j] -= b.fx[l];
      fy[j] -= b.fy[l];
      if constexpr (kRotation) tq[j] += rad[j] * b.ft[l];
    }
  }

  // (4) Pairs of our rows. Rows come in order of i, and within row i only its pairs touch grain
  // i's sums: they are added in registers and stored when the row ends (the same additions, in
  // the same order). The second grain gets its share in memory unless a later part holds it.
  void ownBlock(const std::uint32_t* slots, const LawBlock& b, std::size_t m) {
    double* __restrict fx = g_.fx;
    double* __restrict fy = g_.fy;
    double* __restrict tq = g_.torque;
    const double* __restrict rad = g_.radius;
    double* __restrict hist = pairs_.history;
    std::uint8_t* __restrict touch = pairs_.touching;
    const std::uint32_t grainEnd = part_.grainEnd;
    std::uint32_t row = row_;
    double rx = rowX_, ry = rowY_, rt = rowT_;
    std::int64_t touching = 0, sliding = 0;
    double maxRatio = maxRatio_;
    for (std::size_t l = 0; l < m; ++l) {
      const std::uint32_t k = slots[l], i = b.i[l], j = b.j[l];
      if (i != row) {
        if (row != kNoRow) {
          fx[row] = rx;
          fy[row] = ry;
          tq[row] = rt;
        }
        row = i;
        rx = fx[i];
        ry = fy[i];
        rt = tq[i];
      }
      const bool ours = j < grainEnd;
      if (!b.now[l]) {  // touched at the last step, not now: the contact is over
        if constexpr (Normal::kAttractive) {
          if (dt_ > 0.0) {  // just parted: the rest of the dashpot's pull
            const Pull pull = partingPull(p_, g_, i, j, b.rsum[l], dt_, invDt_);
            rx -= pull.x;
            ry -= pull.y;
            if (ours) {
              fx[j] += pull.x;
              fy[j] += pull.y;
            }
          }
        }
        hist[k] = 0.0;  // the history dies with the contact
        touch[k] = 0;
        continue;
      }
      touch[k] = 1;
      hist[k] = b.xi[l];
      rx += b.fx[l];
      ry += b.fy[l];
      if (ours) {
        fx[j] -= b.fx[l];
        fy[j] -= b.fy[l];
      }
      if constexpr (kRotation) {
        rt += rad[i] * b.ft[l];
        if (ours) tq[j] += rad[j] * b.ft[l];
      }
      ++touching;
      if constexpr (kSliding) sliding += b.slide[l];
      if (b.ratio[l] > maxRatio) {  // rarely taken: the running maximum only grows
        maxRatio = b.ratio[l];
        totals_.worstI = i;
        totals_.worstJ = j;
      }
    }
    row_ = row;
    rowX_ = rx;
    rowY_ = ry;
    rowT_ = rt;
    touching_ += touching;
    sliding_ += sliding;
    maxRatio_ = maxRatio;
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
