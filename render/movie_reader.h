#pragma once
// Reads an MP4 (or any file libavformat opens) back into RGBA frames: the movie benchmarks and
// tests compare what a movie shows with what was rendered, and one encoding with another.

#include <cstdint>
#include <functional>
#include <string>

#include "render/image.h"
#include "sim/result.h"

namespace rubble::render {

/// What the video stream says of itself.
struct MovieInfo {
  int width = 0, height = 0;
  double fps = 0.0;          ///< average frame rate
  std::int64_t frames = 0;   ///< frames decoded
  std::int64_t bytes = 0;    ///< file size
};

/// Called with each decoded frame in display order (index from 0), converted to RGBA with the
/// BT.709 limited-range coefficients the writer tags; return false to stop early.
using MovieFrameSink = std::function<bool(std::int64_t index, const Image& frame)>;

/// Decodes every frame of the first video stream. Errors: unreadable file, no video stream,
/// no decoder.
sim::Result<MovieInfo> readMovie(const std::string& path, const MovieFrameSink& sink);

}  // namespace rubble::render
