#include "render/yuv.h"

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

// One luma row: independent per pixel, so the compiler vectorises it.
void lumaRow(const std::uint8_t* __restrict rgba, std::uint8_t* __restrict y, int width) {
  for (int x = 0; x < width; ++x) {
    const int r = rgba[4 * x], g = rgba[4 * x + 1], b = rgba[4 * x + 2];
    y[x] = static_cast<std::uint8_t>((kYOffset + kYr * r + kYg * g + kYb * b) >> 16);
  }
}

// One chroma row from two picture rows.
void chromaRow(const std::uint8_t* __restrict top, const std::uint8_t* __restrict bottom,
               std::uint8_t* __restrict u, std::uint8_t* __restrict v, int half) {
  for (int x = 0; x < half; ++x) {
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
