#include "render/color.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace rubble::render {

Rgba8 toRgba8(const Color& c) {
  auto byte = [](float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return {byte(c.r), byte(c.g), byte(c.b), byte(c.a)};
}

Color mix(const Color& a, const Color& b, float t) {
  return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b),
          a.a + t * (b.a - a.a)};
}

Color scaled(const Color& c, float factor) {
  return {c.r * factor, c.g * factor, c.b * factor, c.a};
}

sim::Result<Color> parseColor(const std::string& text) {
  if (text == "white") return Color{1, 1, 1, 1};
  if (text == "black") return Color{0, 0, 0, 1};
  if (text == "grey" || text == "gray") return Color{0.5f, 0.5f, 0.5f, 1};
  const bool hex = (text.size() == 7 || text.size() == 9) && text[0] == '#' &&
                   text.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
  if (!hex)
    return sim::Error{"colour '" + text + "': expected #rrggbb, #rrggbbaa, white, black or grey"};
  auto component = [&](std::size_t at) {
    return static_cast<float>(std::strtol(text.substr(at, 2).c_str(), nullptr, 16)) / 255.0f;
  };
  return Color{component(1), component(3), component(5), text.size() == 9 ? component(7) : 1.0f};
}

}  // namespace rubble::render
