#pragma once
// Pixel checks on drawn plots (tests of render/plot): where on the page there is ink.

#include <cstddef>
#include <cstdint>

#include "render/image.h"

namespace rubble::render::plot {

/// Row y of the image has a pixel darker than light grey in all of R, G and B (text, lines,
/// markers; not the grid's light grey or the white page).
inline bool inkRow(const Image& im, int y) {
  for (int x = 0; x < im.width; ++x) {
    const std::uint8_t* p = &im.rgba[static_cast<std::size_t>(y * im.stride() + 4 * x)];
    if (p[0] < 160 && p[1] < 160 && p[2] < 160) return true;
  }
  return false;
}

}  // namespace rubble::render::plot
