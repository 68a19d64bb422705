#pragma once
// The one owner of an OSMesa context (Mesa llvmpipe: no display, no GPU). OSMesa renders
// straight into client memory; rubble binds an Image's pixels as that memory.
//
// OSMesa rows come back bottom-up (OSMESA_Y_UP): buffer row 0 is the bottom of the GL window.
// The renderer's projection sends image row 0 (the top) to window row 0, so the buffer holds the
// picture in image order and no row flip or copy is ever needed.

#include <memory>
#include <string>

#include "render/image.h"
#include "sim/result.h"

namespace rubble::render {

class GlContext {
 public:
  /// Creates a core-profile context: 4.5 (Mesa 22 on Debian 12), else 3.3; the error says what
  /// OSMesa refused and how to check the installation.
  static sim::Result<std::unique_ptr<GlContext>> create();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes the context current, rendering into `target` (resized to width x height first).
  sim::Status bind(Image& target, int width, int height);
  /// "4.5 (Core Profile) Mesa 22.3.6" and "llvmpipe (LLVM 15.0.6, 256 bits)", once bound.
  std::string version() const;
  std::string renderer() const;
  /// Largest image side OSMesa accepts [px]; 16384 on Mesa 22.
  int maxSide() const { return maxSide_; }

 private:
  GlContext() = default;
  struct Handle;
  std::unique_ptr<Handle> handle_;
  int maxSide_ = 16384;
};

}  // namespace rubble::render
