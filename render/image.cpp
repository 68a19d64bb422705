#include "render/image.h"

#include <cassert>
#include <cstring>

namespace rubble::render {

void Image::resize(int w, int h) {
  width = w;
  height = h;
  rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
}

Rgba8 Image::at(int x, int y) const {
  assert(x >= 0 && y >= 0 && x < width && y < height);
  const std::uint8_t* p = rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  return {p[0], p[1], p[2], p[3]};
}

void Image::fill(Rgba8 c) {
  for (std::size_t i = 0; i < rgba.size(); i += 4) std::memcpy(&rgba[i], &c, 4);
}

}  // namespace rubble::render
