#include "app/picture_options.h"

#include <cstdlib>
#include <filesystem>

namespace rubble::app {

std::string assetDir() {
  const char* env = std::getenv("RUBBLE_ASSETS");
  return env && *env ? env : RUBBLE_ASSET_DIR;
}

std::vector<OptionSpec> pictureOptionSpecs() {
  return {
      {"colormap", true, false, "colormap name in assets/colormaps or a file (default redblue)"},
      {"marks", false, false, "draw an orientation mark on every grain"},
      {"chains", false, false, "draw contact-force chains (run recorded with --frames-contacts)"},
      {"no-overlays", false, false, "no quake, time, Ψ, scene and backend texts"},
      {"no-colorbar", false, false, "no colour bar"},
      {"no-outline", false, false, "no dark rim around grains"},
      {"background", true, false, "background colour: white, black, grey or #rrggbb"},
      {"radius-range", true, false, "radius range of the colour scale, LO,HI (default: fitted)"},
      {"cols", true, false, "panels per row (default: 1-3 in a row, 4 as 2x2)"},
      {"font", true, false, "TrueType font for texts (default DejaVu Sans)"},
  };
}

sim::Result<PictureSetup> pictureSetupFromArgs(const Args& args) {
  PictureSetup p;
  auto map = render::Colormap::load(args.get("colormap", render::kDefaultColormap), assetDir());
  if (!map) return sim::Error{"--colormap: " + map.error().message};
  p.colormap = *map;
  p.style.panel.marks = args.has("marks");
  p.style.panel.chains = args.has("chains");
  p.style.panel.overlays = !args.has("no-overlays");
  p.style.colorBar = !args.has("no-colorbar");
  if (args.has("no-outline")) p.style.disks = render::DiskStyle{};
  if (args.has("background")) {
    auto c = render::parseColor(args.get("background"));
    if (!c) return sim::Error{"--background: " + c.error().message};
    p.style.background = *c;
    // Light text on dark backgrounds (Rec. 709 luma below one half).
    if (0.2126f * c->r + 0.7152f * c->g + 0.0722f * c->b < 0.5f)
      p.style.panel.text = {0.92f, 0.92f, 0.92f, 1.0f};
  }
  if (args.has("radius-range")) {
    const std::string text = args.get("radius-range");
    char* end = nullptr;
    const double lo = std::strtod(text.c_str(), &end);
    const bool comma = *end == ',';
    const double hi = comma ? std::strtod(end + 1, &end) : 0.0;
    if (!comma || *end != '\0' || !(hi > lo) || !(lo >= 0.0))
      return sim::Error{"--radius-range " + text + ": expected LO,HI with 0 <= LO < HI"};
    p.style.scale = render::ColorScale{lo, hi};
  }
  auto cols = args.getInt("cols", 0, 1, 64);
  if (!cols) return cols.error();
  p.style.columns = static_cast<int>(*cols);
  if (args.has("font")) p.fonts.fontPath = args.get("font");
  return p;
}

}  // namespace rubble::app
