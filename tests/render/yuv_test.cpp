// render/yuv.h against BT.709-6 evaluated in double precision, pixel by pixel.

#include "render/yuv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace rubble::render {
namespace {

// BT.709-6 Table 3, items 3.2–3.4, straight from the definitions (R, G, B in [0, 1]).
struct Reference {
  double y, cb, cr;
};
Reference bt709(double r, double g, double b) {
  const double kr = 0.2126, kb = 0.0722;
  const double luma = kr * r + (1.0 - kr - kb) * g + kb * b;
  return {16.0 + 219.0 * luma, 128.0 + 224.0 * (b - luma) / (2.0 * (1.0 - kb)),
          128.0 + 224.0 * (r - luma) / (2.0 * (1.0 - kr))};
}

struct Planes {
  std::vector<std::uint8_t> y, u, v;
  int w = 0;
  explicit Planes(int width, int height)
      : y(static_cast<std::size_t>(width) * height),
        u(static_cast<std::size_t>(width / 2) * (height / 2)),
        v(u.size()),
        w(width) {}
  YuvPlanes view() { return {y.data(), u.data(), v.data(), w, w / 2, w / 2}; }
};

TEST(Yuv, KnownColoursGiveTheirCodes) {
  Image im;
  im.resize(2, 2);
  Planes p(2, 2);
  struct Case {
    Rgba8 c;
    int y, u, v;
  };
  // White, black and the BT.709 primaries at full scale: 235/16 luma, 128 ± 112 chroma.
  const Case cases[] = {{{255, 255, 255, 255}, 235, 128, 128}, {{0, 0, 0, 255}, 16, 128, 128},
                        {{255, 0, 0, 255}, 63, 102, 240},      {{0, 255, 0, 255}, 173, 42, 26},
                        {{0, 0, 255, 255}, 32, 240, 118}};
  for (const Case& c : cases) {
    im.fill(c.c);
    rgbaToYuv420(im, p.view());
    for (std::uint8_t y : p.y) EXPECT_EQ(y, c.y);
    EXPECT_EQ(p.u[0], c.u);
    EXPECT_EQ(p.v[0], c.v);
  }
}

TEST(Yuv, EveryPixelWithinOneCodeOfTheStandard) {
  const int w = 70, h = 12;  // 64 pixels a row in 16-pixel blocks, 6 one by one (chroma: 32, 3)
  Image im;
  im.resize(w, h);
  std::mt19937 bits(5);
  for (std::uint8_t& b : im.rgba) b = static_cast<std::uint8_t>(bits());
  Planes p(w, h);
  rgbaToYuv420(im, p.view());
  for (int row = 0; row < h; ++row)
    for (int x = 0; x < w; ++x) {
      const Rgba8 c = im.at(x, row);
      const Reference ref = bt709(c.r / 255.0, c.g / 255.0, c.b / 255.0);
      EXPECT_LE(std::abs(p.y[static_cast<std::size_t>(row * w + x)] - ref.y), 0.51)
          << x << "," << row;
    }
  for (int row = 0; row < h / 2; ++row)
    for (int x = 0; x < w / 2; ++x) {
      double r = 0, g = 0, b = 0;  // mean of the 2 x 2 block
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const Rgba8 c = im.at(2 * x + dx, 2 * row + dy);
          r += c.r / 1020.0;
          g += c.g / 1020.0;
          b += c.b / 1020.0;
        }
      const Reference ref = bt709(r, g, b);
      const std::size_t i = static_cast<std::size_t>(row * (w / 2) + x);
      EXPECT_LE(std::abs(p.u[i] - ref.cb), 0.51) << x << "," << row;
      EXPECT_LE(std::abs(p.v[i] - ref.cr), 0.51) << x << "," << row;
    }
}

// The AVX2 kernel against the SSE2 one, byte for byte: every even width from 2 to 132 (the
// 32-pixel AVX2 blocks, the 16-pixel SSE2 step and the one-by-one tail in every combination,
// chroma likewise with 16, 8 and 1), random pixels, planes with padded rows whose padding
// must stay untouched, and one random 1080p frame.
TEST(Yuv, Avx2GivesTheSse2Bytes) {
  if (!yuvKernelAvailable(YuvKernel::avx2)) GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937 bits(11);
  auto compare = [&](int w, int h) {
    Image im;
    im.resize(w, h);
    for (std::uint8_t& b : im.rgba) b = static_cast<std::uint8_t>(bits());
    const int pad = 7;  // odd padding: rows start unaligned
    const int ys = w + pad, cs = w / 2 + pad;
    std::vector<std::uint8_t> out[2][3];
    for (int k = 0; k < 2; ++k) {
      out[k][0].assign(static_cast<std::size_t>(ys) * h, 0xA5);
      out[k][1].assign(static_cast<std::size_t>(cs) * (h / 2), 0xA5);
      out[k][2].assign(static_cast<std::size_t>(cs) * (h / 2), 0xA5);
      rgbaToYuv420(im, {out[k][0].data(), out[k][1].data(), out[k][2].data(), ys, cs, cs},
                   k == 0 ? YuvKernel::sse2 : YuvKernel::avx2);
    }
    for (int plane = 0; plane < 3; ++plane) {
      EXPECT_TRUE(out[0][plane] == out[1][plane]) << w << "x" << h << " plane " << plane;
      const int stride = plane == 0 ? ys : cs, used = plane == 0 ? w : w / 2;
      for (std::size_t i = 0; i < out[1][plane].size(); ++i)
        if (static_cast<int>(i % static_cast<std::size_t>(stride)) >= used) {
          ASSERT_EQ(out[1][plane][i], 0xA5) << w << "x" << h << " plane " << plane << " byte " << i;
        }
    }
  };
  for (int w = 2; w <= 132; w += 2) compare(w, 6);
  compare(1920, 1080);
}

TEST(Yuv, AutomaticIsTheChosenKernel) {
  const YuvKernel chosen = yuvKernelChosen();
  EXPECT_NE(chosen, YuvKernel::automatic);
  EXPECT_TRUE(yuvKernelAvailable(chosen));
  EXPECT_EQ(chosen == YuvKernel::avx2, yuvKernelAvailable(YuvKernel::avx2));
  // automatic gives the chosen kernel's bytes
  Image im;
  im.resize(64, 4);
  std::mt19937 bits(3);
  for (std::uint8_t& b : im.rgba) b = static_cast<std::uint8_t>(bits());
  Planes a(64, 4), b(64, 4);
  rgbaToYuv420(im, a.view());
  rgbaToYuv420(im, b.view(), chosen);
  EXPECT_TRUE(a.y == b.y && a.u == b.u && a.v == b.v);
}

}  // namespace
}  // namespace rubble::render
