#pragma once
// The shell's `record start FILE.mp4` … `record stop`: one movie frame of the world at every
// period end (and after every `step`) while recording. Built with the renderer
// (app/world_movie.cpp) or without it (app/render_unavailable.cpp: an error).

#include <cstdint>
#include <memory>
#include <string>

#include "sim/result.h"
#include "sim/world.h"

namespace rubble::app {

class WorldMovie {
 public:
  virtual ~WorldMovie() = default;
  /// Renders the world now as the next frame.
  virtual sim::Status add(const sim::World& world) = 0;
  /// Finishes the file (renamed into place); the movie is unusable afterwards.
  virtual sim::Status finish() = 0;
  /// Frames so far.
  virtual std::int64_t frames() const = 0;
};

/// Opens FILE.mp4 for frames of `width` × `height` px at `fps`.
sim::Result<std::unique_ptr<WorldMovie>> startWorldMovie(const std::string& path, int width,
                                                         int height, int fps);

}  // namespace rubble::app
