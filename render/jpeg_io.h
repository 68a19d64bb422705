#pragma once
// JPEG frames through libjpeg-turbo (Debian's libjpeg62-turbo), for the viewer's stream: a
// rendered 1000-grain frame encodes several times faster than the fastest PNG
// (docs/PERFORMANCE.md, Viewer). Full-resolution chroma (4:4:4), so that a small grain's colour
// is not smeared into its neighbours'. Pictures that are kept are PNGs (render/png_io.h).

#include <string>

#include "render/image.h"
#include "sim/result.h"

namespace rubble::render {

/// JPEG quality used for the viewer's frames: flat disks show no visible ringing at 90.
inline constexpr int kFrameJpegQuality = 90;

/// Encodes an image (RGBA, alpha ignored) as a baseline JPEG in memory; quality 1..100.
sim::Result<std::string> encodeJpeg(const Image& image, int quality = kFrameJpegQuality);

}  // namespace rubble::render
