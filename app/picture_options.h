#pragma once
// What `rubble snap` and `rubble movie` share: the options that set the look of a picture
// (colormap, marks, chains, overlays, colours) and opening a run's trajectory.

#include <string>
#include <vector>

#include "app/cli_args.h"
#include "app/run_trajectory.h"
#include "render/colormap.h"
#include "render/figure.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "sim/result.h"
#include "sim/io/trajectory.h"

namespace rubble::app {

/// The look of the pictures, from the command line.
struct PictureSetup {
  render::FigureStyle style;      ///< layout and look
  render::Colormap colormap;      ///< from --colormap
  render::RendererOptions fonts;  ///< from --font
  render::PngOptions png;         ///< from --png-level
};

/// The options behind PictureSetup, for a command's option table.
std::vector<OptionSpec> pictureOptionSpecs();
/// Reads them; errors name the option and the value.
sim::Result<PictureSetup> pictureSetupFromArgs(const Args& args);
/// Directory holding assets/ (colormaps): $RUBBLE_ASSETS, else the source tree's.
std::string assetDir();

}  // namespace rubble::app
