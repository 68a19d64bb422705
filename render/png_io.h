#pragma once
// PNG files through libpng. Stills are written as 8-bit RGB (the alpha channel of a rendered
// frame is always opaque). Compression, not drawing, dominates the cost of a still, so the
// zlib level is a parameter (docs/PERFORMANCE.md, Rendering, measures the trade-off).

#include <string>

#include "render/image.h"
#include "sim/result.h"

namespace rubble::render {

/// zlib level used unless asked otherwise: see docs/PERFORMANCE.md (Rendering) for why.
inline constexpr int kDefaultPngLevel = 3;

/// How a PNG is compressed.
struct PngOptions {
  int level = kDefaultPngLevel;  ///< zlib level 0 (store) .. 9 (smallest, slowest)
  bool filters = false;          ///< let libpng choose row filters: slower and, for flat-colour
                                 ///< pictures like ours, larger (docs/PERFORMANCE.md)
};

/// Encodes an image as an RGB PNG in memory.
sim::Result<std::string> encodePng(const Image& image, const PngOptions& options = {});
/// Writes an image to `path` atomically (write then rename).
sim::Status writePng(const std::string& path, const Image& image, const PngOptions& options = {});
/// An error if `path` exists and is not a regular file (a device, a FIFO, a directory), which
/// a write-then-rename would replace.
sim::Status checkReplaceable(const std::string& path);
/// Reads any PNG as 8-bit RGBA, row 0 at the top.
sim::Result<Image> readPng(const std::string& path);

}  // namespace rubble::render
