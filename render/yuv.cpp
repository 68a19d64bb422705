#include "render/yuv.h"

#include <emmintrin.h>  // SSE2: part of x86-64, no dispatch needed
#include <immintrin.h>  // AVX2: only inside functions built for it, called when the CPU has it

#include <cassert>

namespace rubble::render {
namespace {

// BT.709-6 Table 3 item 3.2/3.3: luma weights.
constexpr double kKr = 0.2126, kKb = 0.0722, kKg = 1.0 - kKr - kKb;
// Item 3.4, 8-bit: Y' spans 219 codes above 16, Cb and Cr 224 codes about 128.
constexpr double kYScale = 219.0 / 255.0, kCScale = 224.0 / 255.0;

constexpr int fixed(double x, int bits) {
  const double s = x * static_cast<double>(1 << bits);
  return static_cast<int>(s >= 0.0 ? s + 0.5 : s - 0.5);
}

// Weights in 16-bit fixed point; chroma weights act on the sum of a 2 × 2 block, so their
// result is shifted by two more bits (18) to divide that sum by 4.
constexpr int kYr = fixed(kKr * kYScale, 16), kYg = fixed(kKg * kYScale, 16),
              kYb = fixed(kKb * kYScale, 16);
constexpr int kCbR = fixed(-kKr / (2.0 * (1.0 - kKb)) * kCScale, 16),
              kCbG = fixed(-kKg / (2.0 * (1.0 - kKb)) * kCScale, 16),
              kCbB = fixed(0.5 * kCScale, 16);
constexpr int kCrR = fixed(0.5 * kCScale, 16),
              kCrG = fixed(-kKg / (2.0 * (1.0 - kKr)) * kCScale, 16),
              kCrB = fixed(-kKb / (2.0 * (1.0 - kKr)) * kCScale, 16);
constexpr int kYOffset = (16 << 16) + (1 << 15);    // 16 and rounding
constexpr int kCOffset = (128 << 18) + (1 << 17);  // 128 and rounding

// The same weights in 15 bits for SSE2's signed 16-bit multiply-add (products summed in 32).
constexpr int kYr15 = fixed(kKr * kYScale, 15), kYg15 = fixed(kKg * kYScale, 15),
              kYb15 = fixed(kKb * kYScale, 15);
constexpr int kCbR15 = fixed(-kKr / (2.0 * (1.0 - kKb)) * kCScale, 15),
              kCbG15 = fixed(-kKg / (2.0 * (1.0 - kKb)) * kCScale, 15),
              kCbB15 = fixed(0.5 * kCScale, 15);
constexpr int kCrR15 = fixed(0.5 * kCScale, 15),
              kCrG15 = fixed(-kKg / (2.0 * (1.0 - kKr)) * kCScale, 15),
              kCrB15 = fixed(-kKb / (2.0 * (1.0 - kKr)) * kCScale, 15);

// Sums the pairs of 32-bit lanes of a and b: (a0 + a1, a2 + a3, b0 + b1, b2 + b3).
inline __m128i pairSums(__m128i a, __m128i b) {
  const __m128 fa = _mm_castsi128_ps(a), fb = _mm_castsi128_ps(b);
  const __m128i even = _mm_castps_si128(_mm_shuffle_ps(fa, fb, _MM_SHUFFLE(2, 0, 2, 0)));
  const __m128i odd = _mm_castps_si128(_mm_shuffle_ps(fa, fb, _MM_SHUFFLE(3, 1, 3, 1)));
  return _mm_add_epi32(even, odd);
}

// Luma of 4 pixels (16 bytes of RGBA) as 4 lanes, before the final shift.
inline __m128i luma4(const std::uint8_t* p, __m128i weights) {
  const __m128i px = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  const __m128i zero = _mm_setzero_si128();
  return pairSums(_mm_madd_epi16(_mm_unpacklo_epi8(px, zero), weights),
                  _mm_madd_epi16(_mm_unpackhi_epi8(px, zero), weights));
}

// 16 pixels at a time with SSE2, the rest one by one.
void lumaRow(const std::uint8_t* __restrict rgba, std::uint8_t* __restrict y, int width) {
  const __m128i weights = _mm_setr_epi16(kYr15, kYg15, kYb15, 0, kYr15, kYg15, kYb15, 0);
  const __m128i offset = _mm_set1_epi32((16 << 15) + (1 << 14));
  int x = 0;
  for (; x + 16 <= width; x += 16) {
    __m128i l[4];
    for (int k = 0; k < 4; ++k)
      l[k] = _mm_srai_epi32(_mm_add_epi32(luma4(rgba + 4 * (x + 4 * k), weights), offset), 15);
    const __m128i words = _mm_packus_epi16(_mm_packs_epi32(l[0], l[1]),
                                           _mm_packs_epi32(l[2], l[3]));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(y + x), words);
  }
  for (; x < width; ++x) {
    const int r = rgba[4 * x], g = rgba[4 * x + 1], b = rgba[4 * x + 2];
    y[x] = static_cast<std::uint8_t>((kYOffset + kYr * r + kYg * g + kYb * b) >> 16);
  }
}

// The R, G, B, A sums of two 2 x 2 blocks (4 pixels of each of two rows, 16 bytes each) as
// 16-bit lanes (R0 G0 B0 A0 R1 G1 B1 A1), each at most 1020.
inline __m128i blockSums2(const std::uint8_t* top, const std::uint8_t* bottom) {
  const __m128i zero = _mm_setzero_si128();
  const __m128i t = _mm_loadu_si128(reinterpret_cast<const __m128i*>(top));
  const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bottom));
  const __m128i lo = _mm_add_epi16(_mm_unpacklo_epi8(t, zero), _mm_unpacklo_epi8(b, zero));
  const __m128i hi = _mm_add_epi16(_mm_unpackhi_epi8(t, zero), _mm_unpackhi_epi8(b, zero));
  // Pixel 0 + pixel 1 in the low half of each: then the two blocks side by side.
  return _mm_unpacklo_epi64(_mm_add_epi16(lo, _mm_srli_si128(lo, 8)),
                            _mm_add_epi16(hi, _mm_srli_si128(hi, 8)));
}

// One chroma row from two picture rows: 8 chroma samples at a time with SSE2.
void chromaRow(const std::uint8_t* __restrict top, const std::uint8_t* __restrict bottom,
               std::uint8_t* __restrict u, std::uint8_t* __restrict v, int half) {
  const __m128i wu = _mm_setr_epi16(kCbR15, kCbG15, kCbB15, 0, kCbR15, kCbG15, kCbB15, 0);
  const __m128i wv = _mm_setr_epi16(kCrR15, kCrG15, kCrB15, 0, kCrR15, kCrG15, kCrB15, 0);
  const __m128i offset = _mm_set1_epi32((128 << 17) + (1 << 16));
  int x = 0;
  for (; x + 8 <= half; x += 8) {
    __m128i su[2], sv[2];
    for (int k = 0; k < 2; ++k) {  // 4 samples from 8 pixels of each row
      const std::uint8_t* t = top + 8 * (x + 4 * k);
      const std::uint8_t* b = bottom + 8 * (x + 4 * k);
      const __m128i s01 = blockSums2(t, b), s23 = blockSums2(t + 16, b + 16);
      su[k] = _mm_srai_epi32(
          _mm_add_epi32(pairSums(_mm_madd_epi16(s01, wu), _mm_madd_epi16(s23, wu)), offset), 17);
      sv[k] = _mm_srai_epi32(
          _mm_add_epi32(pairSums(_mm_madd_epi16(s01, wv), _mm_madd_epi16(s23, wv)), offset), 17);
    }
    const __m128i zero = _mm_setzero_si128();
    _mm_storel_epi64(reinterpret_cast<__m128i*>(u + x),
                     _mm_packus_epi16(_mm_packs_epi32(su[0], su[1]), zero));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(v + x),
                     _mm_packus_epi16(_mm_packs_epi32(sv[0], sv[1]), zero));
  }
  for (; x < half; ++x) {
    const int r = top[8 * x] + top[8 * x + 4] + bottom[8 * x] + bottom[8 * x + 4];
    const int g = top[8 * x + 1] + top[8 * x + 5] + bottom[8 * x + 1] + bottom[8 * x + 5];
    const int b = top[8 * x + 2] + top[8 * x + 6] + bottom[8 * x + 2] + bottom[8 * x + 6];
    u[x] = static_cast<std::uint8_t>((kCOffset + kCbR * r + kCbG * g + kCbB * b) >> 18);
    v[x] = static_cast<std::uint8_t>((kCOffset + kCrR * r + kCrG * g + kCrB * b) >> 18);
  }
}


// AVX2: the same integer arithmetic as the SSE2 rows above, 32 pixels (luma) or 16 chroma
// samples at a time, so every byte equals the SSE2 path's (tests/render/yuv_test.cpp compares
// them). What is left of a row goes through the SSE2 steps and the scalar tail exactly as in the
// SSE2 rows. Built for AVX2 with a target attribute: nothing else in the file needs it, and it
// is only called after the CPU said it has AVX2.
#define RUBBLE_AVX2 __attribute__((target("avx2")))

// Pair sums as pairSums, within each 128-bit lane.
RUBBLE_AVX2 inline __m256i pairSums8(__m256i a, __m256i b) {
  const __m256 fa = _mm256_castsi256_ps(a), fb = _mm256_castsi256_ps(b);
  const __m256i even = _mm256_castps_si256(_mm256_shuffle_ps(fa, fb, _MM_SHUFFLE(2, 0, 2, 0)));
  const __m256i odd = _mm256_castps_si256(_mm256_shuffle_ps(fa, fb, _MM_SHUFFLE(3, 1, 3, 1)));
  return _mm256_add_epi32(even, odd);
}

// Luma of 8 pixels (32 bytes) as 8 lanes in pixel order, before the final shift: the unpacks
// work within 128-bit lanes, so lane 0 holds pixels 0-3 and lane 1 pixels 4-7.
RUBBLE_AVX2 inline __m256i luma8(const std::uint8_t* p, __m256i weights) {
  const __m256i px = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
  const __m256i zero = _mm256_setzero_si256();
  return pairSums8(_mm256_madd_epi16(_mm256_unpacklo_epi8(px, zero), weights),
                   _mm256_madd_epi16(_mm256_unpackhi_epi8(px, zero), weights));
}

RUBBLE_AVX2 void lumaRowAvx2(const std::uint8_t* __restrict rgba, std::uint8_t* __restrict y,
                             int width) {
  const __m256i weights =
      _mm256_setr_epi16(kYr15, kYg15, kYb15, 0, kYr15, kYg15, kYb15, 0, kYr15, kYg15, kYb15, 0,
                        kYr15, kYg15, kYb15, 0);
  const __m256i offset = _mm256_set1_epi32((16 << 15) + (1 << 14));
  // The packs interleave the lanes: 4-pixel groups come out as 0 2 4 6 | 1 3 5 7.
  const __m256i order = _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7);
  int x = 0;
  for (; x + 32 <= width; x += 32) {
    __m256i l[4];
    for (int k = 0; k < 4; ++k)
      l[k] = _mm256_srai_epi32(_mm256_add_epi32(luma8(rgba + 4 * (x + 8 * k), weights), offset),
                               15);
    const __m256i bytes = _mm256_packus_epi16(_mm256_packs_epi32(l[0], l[1]),
                                              _mm256_packs_epi32(l[2], l[3]));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(y + x),
                        _mm256_permutevar8x32_epi32(bytes, order));
  }
  if (x < width) lumaRow(rgba + 4 * x, y + x, width - x);  // 16 at a time, then one by one
}

// The R, G, B, A sums of four 2 x 2 blocks (8 pixels of each of two rows) as 16-bit lanes in
// block order: lane 0 blocks 0-1, lane 1 blocks 2-3.
RUBBLE_AVX2 inline __m256i blockSums4(const std::uint8_t* top, const std::uint8_t* bottom) {
  const __m256i zero = _mm256_setzero_si256();
  const __m256i t = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(top));
  const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(bottom));
  const __m256i lo =
      _mm256_add_epi16(_mm256_unpacklo_epi8(t, zero), _mm256_unpacklo_epi8(b, zero));
  const __m256i hi =
      _mm256_add_epi16(_mm256_unpackhi_epi8(t, zero), _mm256_unpackhi_epi8(b, zero));
  return _mm256_unpacklo_epi64(_mm256_add_epi16(lo, _mm256_srli_si256(lo, 8)),
                               _mm256_add_epi16(hi, _mm256_srli_si256(hi, 8)));
}

RUBBLE_AVX2 void chromaRowAvx2(const std::uint8_t* __restrict top,
                               const std::uint8_t* __restrict bottom, std::uint8_t* __restrict u,
                               std::uint8_t* __restrict v, int half) {
  const __m256i wu = _mm256_setr_epi16(kCbR15, kCbG15, kCbB15, 0, kCbR15, kCbG15, kCbB15, 0,
                                       kCbR15, kCbG15, kCbB15, 0, kCbR15, kCbG15, kCbB15, 0);
  const __m256i wv = _mm256_setr_epi16(kCrR15, kCrG15, kCrB15, 0, kCrR15, kCrG15, kCrB15, 0,
                                       kCrR15, kCrG15, kCrB15, 0, kCrR15, kCrG15, kCrB15, 0);
  const __m256i offset = _mm256_set1_epi32((128 << 17) + (1 << 16));
  // Pair sums of blocks 0-3 and 4-7 come out as 0 1 4 5 | 2 3 6 7: 64-bit units 0 2 1 3.
  // After both packs, 4-sample groups of U and V are u0 u2 v0 v2 | u1 u3 v1 v3.
  const __m256i order = _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7);
  int x = 0;
  for (; x + 16 <= half; x += 16) {
    __m256i su[2], sv[2];
    for (int k = 0; k < 2; ++k) {  // 8 samples from 16 pixels of each row
      const std::uint8_t* t = top + 8 * (x + 8 * k);
      const std::uint8_t* b = bottom + 8 * (x + 8 * k);
      const __m256i s0 = blockSums4(t, b), s1 = blockSums4(t + 32, b + 32);
      su[k] = _mm256_permute4x64_epi64(
          _mm256_srai_epi32(_mm256_add_epi32(pairSums8(_mm256_madd_epi16(s0, wu),
                                                       _mm256_madd_epi16(s1, wu)),
                                             offset),
                            17),
          _MM_SHUFFLE(3, 1, 2, 0));
      sv[k] = _mm256_permute4x64_epi64(
          _mm256_srai_epi32(_mm256_add_epi32(pairSums8(_mm256_madd_epi16(s0, wv),
                                                       _mm256_madd_epi16(s1, wv)),
                                             offset),
                            17),
          _MM_SHUFFLE(3, 1, 2, 0));
    }
    const __m256i bytes = _mm256_permutevar8x32_epi32(
        _mm256_packus_epi16(_mm256_packs_epi32(su[0], su[1]), _mm256_packs_epi32(sv[0], sv[1])),
        order);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(u + x), _mm256_castsi256_si128(bytes));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(v + x), _mm256_extracti128_si256(bytes, 1));
  }
  if (x < half) chromaRow(top + 8 * x, bottom + 8 * x, u + x, v + x, half - x);
}

bool cpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

}  // namespace

bool yuvKernelAvailable(YuvKernel kernel) {
  return kernel != YuvKernel::avx2 || cpuHasAvx2();
}

YuvKernel yuvKernelChosen() { return cpuHasAvx2() ? YuvKernel::avx2 : YuvKernel::sse2; }

void rgbaToYuv420(const Image& image, const YuvPlanes& out, YuvKernel kernel) {
  assert(image.width % 2 == 0 && image.height % 2 == 0);
  if (kernel == YuvKernel::automatic) kernel = yuvKernelChosen();
  assert(yuvKernelAvailable(kernel));
  const bool avx2 = kernel == YuvKernel::avx2;
  const int w = image.width, stride = image.stride();
  const std::uint8_t* p = image.rgba.data();
  for (int row = 0; row < image.height; row += 2) {
    const std::uint8_t* top = p + static_cast<std::ptrdiff_t>(row) * stride;
    const std::uint8_t* bottom = top + stride;
    std::uint8_t* y0 = out.y + static_cast<std::ptrdiff_t>(row) * out.yStride;
    std::uint8_t* y1 = out.y + static_cast<std::ptrdiff_t>(row + 1) * out.yStride;
    std::uint8_t* u = out.u + static_cast<std::ptrdiff_t>(row / 2) * out.uStride;
    std::uint8_t* v = out.v + static_cast<std::ptrdiff_t>(row / 2) * out.vStride;
    if (avx2) {
      lumaRowAvx2(top, y0, w);
      lumaRowAvx2(bottom, y1, w);
      chromaRowAvx2(top, bottom, u, v, w / 2);
    } else {
      lumaRow(top, y0, w);
      lumaRow(bottom, y1, w);
      chromaRow(top, bottom, u, v, w / 2);
    }
  }
}

}  // namespace rubble::render
