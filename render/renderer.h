#pragma once
// The OSMesa renderer: draws a DrawList into an image with three programs (analytic
// anti-aliased disks with rim and orientation mark; anti-aliased segments for chains, bars and
// rectangles; glyph quads over FreeType atlases). One draw call per item kind, never per item.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/draw_list.h"
#include "render/font.h"
#include "render/gl_context.h"
#include "render/image.h"
#include "sim/result.h"

namespace rubble::render {

/// Where the renderer finds its fonts.
struct RendererOptions {
  std::string fontPath = std::string(RUBBLE_FONT_DIR) + "/" + kDefaultFontFile;
  std::string boldFontPath = std::string(RUBBLE_FONT_DIR) + "/" + kDefaultBoldFontFile;
};

class Renderer {
 public:
  /// Creates the context, compiles the programs and opens the fonts.
  static sim::Result<std::unique_ptr<Renderer>> create(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws `list` and waits for it: afterwards image() holds the pixels, row 0 at the top.
  sim::Status render(const DrawList& list);
  /// The last rendered image (valid until the next render()).
  const Image& image() const { return image_; }
  /// GL version and renderer strings, e.g. "4.5 (Core Profile) Mesa 22.3.6", "llvmpipe …".
  std::string glVersion() const { return context_->version(); }
  std::string glRenderer() const { return context_->renderer(); }
  /// The fonts used for text items.
  FontLibrary& fonts() { return *fonts_; }

 private:
  Renderer() = default;
  sim::Status initGl();
  void drawDisks(const DrawList& list);
  void drawLines(const void* instances, std::size_t count, bool textured);
  void drawTexts(const DrawList& list);
  unsigned atlasTexture(const GlyphAtlas& atlas);
  void uploadQuads(unsigned buffer, const void* items, std::size_t count, std::size_t size);
  void drawQuads(std::size_t first, std::size_t count);

  std::unique_ptr<GlContext> context_;
  std::unique_ptr<FontLibrary> fonts_;
  Image image_;
  unsigned vao_ = 0, diskBuffer_ = 0, lineBuffer_ = 0, indexBuffer_ = 0;
  std::size_t indexQuads_ = 0;          // quads the index buffer holds
  std::vector<unsigned char> staging_;  // vertices of the quads being drawn
  unsigned diskProgram_[2] = {0, 0};  // without and with orientation marks
  unsigned lineProgram_ = 0;
  std::map<const GlyphAtlas*, unsigned> textures_;
};

}  // namespace rubble::render
