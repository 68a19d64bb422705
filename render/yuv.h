#pragma once
// RGBA → YUV 4:2:0 (BT.709, limited range) for the movie encoder: one pass over the picture,
// integer arithmetic, chroma as the mean of each 2 × 2 block. It replaces libswscale's
// general scaler in the movie path (docs/PERFORMANCE.md, "Movies", measures both).

#include <cstdint>

#include "render/image.h"

namespace rubble::render {

/// Destination planes: Y is width × height, U and V are (width / 2) × (height / 2).
struct YuvPlanes {
  std::uint8_t* y = nullptr;
  std::uint8_t* u = nullptr;
  std::uint8_t* v = nullptr;
  int yStride = 0, uStride = 0, vStride = 0;  ///< bytes per row of each plane
};

/// The instructions the conversion runs on. Every kernel gives the same bytes (the same integer
/// arithmetic, wider registers; tests/render/yuv_test.cpp compares them); automatic takes AVX2
/// when the CPU has it (asked once at run time), SSE2 (part of x86-64) otherwise.
enum class YuvKernel { automatic, sse2, avx2 };
/// Whether this CPU runs `kernel` (automatic and sse2 always).
bool yuvKernelAvailable(YuvKernel kernel);
/// The kernel automatic stands for on this CPU.
YuvKernel yuvKernelChosen();

/// Converts `image` (even width and height; alpha ignored) into `out` with `kernel`, which must
/// be available.
/// Y' = 16 + 219 (Kr R + (1 − Kr − Kb) G + Kb B), Cb = 128 + 224 (B − Y)/(2 (1 − Kb)),
/// Cr = 128 + 224 (R − Y)/(2 (1 − Kr)) with Kr = 0.2126, Kb = 0.0722 (ITU-R BT.709-6, Table 3,
/// items 3.2–3.3, and the 8-bit quantisation of item 3.4), R, G, B in [0, 1] of the stored
/// (gamma-encoded) values; each chroma sample from the mean R, G, B of its 2 × 2 block.
void rgbaToYuv420(const Image& image, const YuvPlanes& out,
                  YuvKernel kernel = YuvKernel::automatic);

}  // namespace rubble::render
