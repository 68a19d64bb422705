#pragma once
// Colours: sRGB components in [0, 1], as stored in images (no linearisation anywhere: the
// colormaps are defined in sRGB and blending happens on stored values, as GL does by default).

#include <cstdint>
#include <string>

#include "sim/result.h"

namespace rubble::render {

/// An sRGB colour with alpha; every component in [0, 1].
struct Color {
  float r = 0.0f, g = 0.0f, b = 0.0f;  ///< sRGB components [0, 1]
  float a = 1.0f;                      ///< opacity [0, 1]; 1 opaque
};

/// An 8-bit RGBA pixel as stored in an Image.
struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba8&) const = default;
};

/// Rounds a colour to 8 bits per component.
Rgba8 toRgba8(const Color& c);
/// Linear interpolation a + t (b - a) of every component, t in [0, 1].
Color mix(const Color& a, const Color& b, float t);
/// The colour with r, g, b multiplied by `factor` (0 black, 1 unchanged); alpha kept.
Color scaled(const Color& c, float factor);
/// Parses "#rrggbb", "#rrggbbaa", "white", "black" or "grey"; errors name the text.
sim::Result<Color> parseColor(const std::string& text);

}  // namespace rubble::render
