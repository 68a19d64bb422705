#pragma once
// The options that set the look of a picture (--colormap, --marks, --chains, …), shared by snap,
// movie and compare, and the pictures the commands without their own renderer code need. Built
// with the renderer (app/look_options.cpp) or without it (app/render_unavailable.cpp, where
// every picture is a clear error).

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "sim/result.h"
#include "sim/world.h"

namespace rubble::app {

/// The look as given on the command line.
struct LookArgs {
  std::string colormap = "redblue";
  bool marks = false, chains = false, noOverlays = false, noColorbar = false, noOutline = false;
  std::string background, radiusRange, font;
  int columns = 0;
};
/// Declares the look options on a command.
void addLookOptions(CLI::App& app, LookArgs& args);

/// Side by side, the runs at `quakes` (a PNG) and over their whole length (an MP4): `compare`'s
/// pictures.
sim::Status writeSideBySide(const std::vector<std::string>& runs,
                            const std::vector<std::int64_t>& quakes, const std::string& png,
                            const std::string& mp4);
/// One panel of the world now, as a PNG; returns "WxH".
sim::Result<std::string> snapWorldPng(const sim::World& world, const std::string& path, bool marks,
                                      bool chains);

}  // namespace rubble::app
