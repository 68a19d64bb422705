#pragma once
// Text with FreeType, GL-free: a font is rasterised once per pixel size into an 8-bit glyph
// atlas (printable ASCII and the few symbols overlays use: Ψ ψ τ μ · × − ± °), and strings are
// laid out into pixel quads over that atlas. The renderer uploads atlases as textures.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/result.h"

namespace rubble::render {

/// DejaVu Sans, from fonts-dejavu-core (scripts/setup.sh).
inline constexpr const char* kDefaultFontFile = "DejaVuSans.ttf";
/// DejaVu Sans Bold, for panel letters.
inline constexpr const char* kDefaultBoldFontFile = "DejaVuSans-Bold.ttf";

/// One glyph's place in an atlas and its metrics.
struct Glyph {
  int x = 0, y = 0;      ///< top-left texel in the atlas
  int w = 0, h = 0;      ///< bitmap size [px]
  int bearingX = 0;      ///< pen to bitmap left edge [px]
  int bearingY = 0;      ///< baseline to bitmap top edge, up positive [px]
  float advance = 0.0f;  ///< pen advance [px]
};

/// A font rasterised at one pixel size.
struct GlyphAtlas {
  int pixelSize = 0;                 ///< em size [px]; e.g. 24
  bool bold = false;                 ///< from the bold face
  int width = 0, height = 0;         ///< atlas size [texels]
  std::vector<std::uint8_t> pixels;  ///< coverage 0..255, width * height, row 0 at the top
  std::map<char32_t, Glyph> glyphs;  ///< every code point the atlas holds
  float ascender = 0.0f;             ///< baseline to the top of tall glyphs [px]
  float descender = 0.0f;            ///< baseline to the bottom of descenders, negative [px]
  float capHeight = 0.0f;            ///< baseline to the top of 'H' [px]; ~0.73 em
  /// The glyph for c, or '?' when the atlas lacks it.
  const Glyph& find(char32_t c) const;
};

/// One glyph placed on the image: pixel rectangle and atlas rectangle.
struct GlyphQuad {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< pixels, y down
  int u = 0, v = 0;                      ///< top-left texel in the atlas (size = quad size)
};

/// Decodes UTF-8; malformed bytes become U+FFFD.
std::u32string decodeUtf8(const std::string& text);
/// Pen advance of the whole string [px].
float textWidth(const GlyphAtlas& atlas, const std::string& text);
/// Lays out `text` with its baseline at y and its pen starting at x (pixels, y down); glyph
/// origins are rounded to whole pixels so that texels land on pixels one to one.
std::vector<GlyphQuad> layoutText(const GlyphAtlas& atlas, const std::string& text, float x,
                                  float y);

/// The FreeType library and two faces (regular, bold); atlases built on first use, cached.
class FontLibrary {
 public:
  /// Opens the faces; errors name the font file and the package that ships it.
  static sim::Result<std::unique_ptr<FontLibrary>> open(const std::string& regularPath,
                                                        const std::string& boldPath);
  ~FontLibrary();
  FontLibrary(const FontLibrary&) = delete;
  FontLibrary& operator=(const FontLibrary&) = delete;

  /// The atlas at `pixelSize` (clamped to 6..256) from the regular or bold face.
  const GlyphAtlas& atlas(int pixelSize, bool bold);

 private:
  FontLibrary() = default;
  struct Faces;
  std::unique_ptr<Faces> faces_;
  std::map<std::pair<int, bool>, GlyphAtlas> atlases_;
};

}  // namespace rubble::render
