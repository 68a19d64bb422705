#pragma once
// An 8-bit RGBA image in memory, row 0 at the top (image order, as PNG and video expect).

#include <cstdint>
#include <vector>

#include "render/color.h"

namespace rubble::render {

struct Image {
  int width = 0;                   ///< pixels; e.g. 1024
  int height = 0;                  ///< pixels; e.g. 1024
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes, row 0 at the top

  /// Resizes to w x h (contents undefined after a size change).
  void resize(int w, int h);
  /// The pixel at column x, row y (row 0 at the top).
  Rgba8 at(int x, int y) const;
  /// Sets every pixel to c.
  void fill(Rgba8 c);
  /// Bytes per row, width * 4.
  int stride() const { return width * 4; }
};

}  // namespace rubble::render
