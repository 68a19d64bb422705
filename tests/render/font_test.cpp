// FreeType atlases and text layout, without a GL context.

#include "render/font.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rubble::render {
namespace {

const std::string kRegular = std::string(RUBBLE_FONT_DIR) + "/" + kDefaultFontFile;
const std::string kBold = std::string(RUBBLE_FONT_DIR) + "/" + kDefaultBoldFontFile;

TEST(Font, DecodesUtf8) {
  EXPECT_EQ(decodeUtf8("a Ψ"), (std::u32string{U'a', U' ', U'Ψ'}));
  EXPECT_EQ(decodeUtf8("·"), std::u32string{U'·'});
  EXPECT_EQ(decodeUtf8("\xce"), std::u32string{0xFFFD});  // truncated sequence
  EXPECT_EQ(decodeUtf8("\xff"
                       "a"),
            (std::u32string{0xFFFD, U'a'}));  // invalid lead byte
}

TEST(Font, AtlasHoldsTheOverlaySymbols) {
  auto fonts = FontLibrary::open(kRegular, kBold);
  ASSERT_TRUE(fonts) << fonts.error().message;
  const GlyphAtlas& a = (*fonts)->atlas(24, false);
  EXPECT_EQ(a.pixelSize, 24);
  for (char32_t c : {U'A', U'0', U'Ψ', U'·', U'τ'}) EXPECT_TRUE(a.glyphs.count(c)) << int(c);
  EXPECT_GT(a.capHeight, 0.6f * 24);
  EXPECT_LT(a.capHeight, 0.8f * 24);
  EXPECT_LT(a.descender, 0.0f);
  // Coverage is drawn: the atlas of 'H' has full-coverage texels.
  const Glyph& h = a.glyphs.at(U'H');
  int solid = 0;
  for (int y = 0; y < h.h; ++y)
    for (int x = 0; x < h.w; ++x) solid += a.pixels[(h.y + y) * a.width + h.x + x] == 255;
  EXPECT_GT(solid, 10);
  EXPECT_EQ(&(*fonts)->atlas(24, false), &a);  // cached
  EXPECT_NE(&(*fonts)->atlas(24, true), &a);
}

TEST(Font, LaysOutOnWholePixels) {
  auto fonts = FontLibrary::open(kRegular, kBold);
  ASSERT_TRUE(fonts);
  const GlyphAtlas& a = (*fonts)->atlas(20, false);
  const float w = textWidth(a, "ab");
  EXPECT_FLOAT_EQ(w, std::round(a.find(U'a').advance) + std::round(a.find(U'b').advance));
  const auto quads = layoutText(a, "ab", 10.3f, 50.6f);
  ASSERT_EQ(quads.size(), 2u);
  for (const GlyphQuad& q : quads) {
    EXPECT_EQ(q.x0, std::round(q.x0));
    EXPECT_EQ(q.y0, std::round(q.y0));
    EXPECT_LE(q.y1, 51.0f + 1.0f);  // 'a' and 'b' sit on the baseline
  }
  EXPECT_FLOAT_EQ(quads[1].x0 - quads[0].x0,
                  std::round(a.find(U'a').advance) + a.find(U'b').bearingX - a.find(U'a').bearingX);
  EXPECT_EQ(layoutText(a, " ", 0, 0).size(), 0u);  // a space has no bitmap
}

TEST(Font, AMissingFontNamesThePackage) {
  auto fonts = FontLibrary::open("/nonexistent/font.ttf", kBold);
  ASSERT_FALSE(fonts);
  EXPECT_NE(fonts.error().message.find("fonts-dejavu-core"), std::string::npos);
}

}  // namespace
}  // namespace rubble::render
