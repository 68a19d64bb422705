#include "render/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sim/io/path_status.h"

namespace rubble::render {
namespace {

// Symbols the overlays and labels use beyond printable ASCII.
constexpr char32_t kExtraGlyphs[] = {U'Ψ', U'ψ', U'τ', U'μ', U'α', U'Δ', U'·', U'×',  U'−',
                                     U'±', U'°', U'≈', U'∞', U'²', U'…', U'→', 0xFFFD};

}  // namespace

struct FontLibrary::Faces {
  FT_Library library = nullptr;
  FT_Face regular = nullptr;
  FT_Face bold = nullptr;
  ~Faces() {
    if (bold) FT_Done_Face(bold);
    if (regular) FT_Done_Face(regular);
    if (library) FT_Done_FreeType(library);
  }
};

const Glyph& GlyphAtlas::find(char32_t c) const {
  auto it = glyphs.find(c);
  if (it == glyphs.end()) it = glyphs.find(U'?');
  return it->second;
}

std::u32string decodeUtf8(const std::string& text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    const int extra = b < 0x80         ? 0
                      : (b >> 5) == 6  ? 1
                      : (b >> 4) == 14 ? 2
                      : (b >> 3) == 30 ? 3
                                       : -1;
    if (extra < 0 || text.size() - i <= static_cast<std::size_t>(extra)) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t c = extra == 0 ? b : b & (0x3F >> extra);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto cont = static_cast<unsigned char>(text[i + k]);
      ok = ok && (cont >> 6) == 2;
      c = (c << 6) | (cont & 0x3F);
    }
    out.push_back(ok ? c : 0xFFFD);
    i += ok ? static_cast<std::size_t>(extra) + 1 : 1;
  }
  return out;
}

float textWidth(const GlyphAtlas& atlas, const std::string& text) {
  float w = 0.0f;
  for (char32_t c : decodeUtf8(text)) w += std::round(atlas.find(c).advance);
  return w;
}

std::vector<GlyphQuad> layoutText(const GlyphAtlas& atlas, const std::string& text, float x,
                                  float y) {
  std::vector<GlyphQuad> quads;
  float pen = std::round(x);
  const float base = std::round(y);
  for (char32_t c : decodeUtf8(text)) {
    const Glyph& g = atlas.find(c);
    if (g.w > 0 && g.h > 0) {
      GlyphQuad q;
      q.x0 = pen + static_cast<float>(g.bearingX);
      q.y0 = base - static_cast<float>(g.bearingY);
      q.x1 = q.x0 + static_cast<float>(g.w);
      q.y1 = q.y0 + static_cast<float>(g.h);
      q.u = g.x;
      q.v = g.y;
      quads.push_back(q);
    }
    pen += std::round(g.advance);
  }
  return quads;
}

FontLibrary::~FontLibrary() = default;

sim::Result<std::unique_ptr<FontLibrary>> FontLibrary::open(const std::string& regularPath,
                                                            const std::string& boldPath) {
  std::unique_ptr<FontLibrary> lib(new FontLibrary);
  lib->faces_ = std::make_unique<Faces>();
  Faces& f = *lib->faces_;
  if (FT_Init_FreeType(&f.library) != 0) return sim::Error{"FreeType failed to initialise"};
  for (auto [path, face] : {std::pair{regularPath, &f.regular}, std::pair{boldPath, &f.bold}}) {
    auto kind = sim::pathKind(path);
    if (!kind) return sim::Error{"font: " + kind.error().message};
    if (*kind == sim::PathKind::Missing)
      return sim::Error{"font '" + path +
                        "' not found (Debian: apt-get install "
                        "fonts-dejavu-core, see scripts/setup.sh; or pass --font)"};
    if (FT_New_Face(f.library, path.c_str(), 0, face) != 0)
      return sim::Error{"font '" + path + "' could not be read by FreeType"};
  }
  return lib;
}

const GlyphAtlas& FontLibrary::atlas(int pixelSize, bool bold) {
  pixelSize = std::clamp(pixelSize, 6, 256);
  const auto key = std::pair{pixelSize, bold};
  if (auto it = atlases_.find(key); it != atlases_.end()) return it->second;
  FT_Face face = bold ? faces_->bold : faces_->regular;
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixelSize));
  GlyphAtlas a;
  a.pixelSize = pixelSize;
  a.bold = bold;
  a.ascender = static_cast<float>(face->size->metrics.ascender) / 64.0f;
  a.descender = static_cast<float>(face->size->metrics.descender) / 64.0f;
  std::vector<char32_t> codes;
  for (char32_t c = 32; c < 127; ++c) codes.push_back(c);
  codes.insert(codes.end(), std::begin(kExtraGlyphs), std::end(kExtraGlyphs));

  // Shelf packing: glyphs left to right in rows as tall as the row's tallest glyph, 1 px apart.
  a.width = std::max(256, pixelSize * 16);
  struct Bitmap {
    char32_t code;
    Glyph glyph;
    std::vector<std::uint8_t> bits;
  };
  std::vector<Bitmap> bitmaps;
  int penX = 1, penY = 1, rowHeight = 0;
  for (char32_t code : codes) {
    if (FT_Get_Char_Index(face, code) == 0 || FT_Load_Char(face, code, FT_LOAD_RENDER) != 0)
      continue;  // not in this font
    const FT_GlyphSlot slot = face->glyph;
    Bitmap b{code, {}, {}};
    b.glyph.w = static_cast<int>(slot->bitmap.width);
    b.glyph.h = static_cast<int>(slot->bitmap.rows);
    b.glyph.bearingX = slot->bitmap_left;
    b.glyph.bearingY = slot->bitmap_top;
    b.glyph.advance = static_cast<float>(slot->advance.x) / 64.0f;
    for (int r = 0; r < b.glyph.h; ++r) {
      const unsigned char* row = slot->bitmap.buffer + r * slot->bitmap.pitch;
      b.bits.insert(b.bits.end(), row, row + b.glyph.w);
    }
    if (penX + b.glyph.w + 1 > a.width) {
      penX = 1;
      penY += rowHeight + 1;
      rowHeight = 0;
    }
    b.glyph.x = penX;
    b.glyph.y = penY;
    penX += b.glyph.w + 1;
    rowHeight = std::max(rowHeight, b.glyph.h);
    bitmaps.push_back(std::move(b));
  }
  a.height = penY + rowHeight + 1;
  a.pixels.assign(static_cast<std::size_t>(a.width) * a.height, 0);
  for (const Bitmap& b : bitmaps) {
    for (int r = 0; r < b.glyph.h; ++r)
      std::copy_n(b.bits.begin() + r * b.glyph.w, b.glyph.w,
                  a.pixels.begin() + (b.glyph.y + r) * a.width + b.glyph.x);
    a.glyphs[b.code] = b.glyph;
  }
  if (auto h = a.glyphs.find(U'H'); h != a.glyphs.end())
    a.capHeight = static_cast<float>(h->second.bearingY);
  return atlases_.emplace(key, std::move(a)).first->second;
}

}  // namespace rubble::render
