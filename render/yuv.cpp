#include "render/yuv.h"

#include <emmintrin.h>  // SSE2: part of x86-64, no dispatch needed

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

}  // namespace

void rgbaToYuv420(const Image& image, const YuvPlanes& out) {
  assert(image.width % 2 == 0 && image.height % 2 == 0);
  const int w = image.width, stride = image.stride();
  const std::uint8_t* p = image.rgba.data();
  for (int row = 0; row < image.height; row += 2) {
    const std::uint8_t* top = p + static_cast<std::ptrdiff_t>(row) * stride;
    const std::uint8_t* bottom = top + stride;
    lumaRow(top, out.y + static_cast<std::ptrdiff_t>(row) * out.yStride, w);
    lumaRow(bottom, out.y + static_cast<std::ptrdiff_t>(row + 1) * out.yStride, w);
    chromaRow(top, bottom, out.u + static_cast<std::ptrdiff_t>(row / 2) * out.uStride,
              out.v + static_cast<std::ptrdiff_t>(row / 2) * out.vStride, w / 2);
  }
}

}  // namespace rubble::render
