#include "app/look_options.h"

#include <cstdlib>

#include "app/look_setup.h"
#include "app/options.h"
#include "render/pictures.h"

namespace rubble::app {

void addLookOptions(CLI::App& app, LookArgs& a) {
  app.add_option("--colormap", a.colormap,
                 "colormap name in assets/colormaps or a file (default redblue)");
  app.add_flag("--marks", a.marks, "draw an orientation mark on every grain");
  app.add_flag("--chains", a.chains,
               "draw contact-force chains (run recorded with --frames-contacts)");
  app.add_flag("--no-overlays", a.noOverlays, "no quake, time, Ψ, scene and backend texts");
  app.add_flag("--no-colorbar", a.noColorbar, "no colour bar");
  app.add_flag("--no-outline", a.noOutline, "no dark rim around grains");
  app.add_option("--background", a.background, "background colour: white, black, grey or #rrggbb");
  app.add_option("--radius-range", a.radiusRange,
                 "radius range of the colour scale, LO,HI (default: fitted)");
  app.add_option("--cols", a.columns, "panels per row (default: 1-3 in a row, 4 as 2x2)")
      ->check(wholeIn(1, 64));
  app.add_option("--font", a.font, "TrueType font for texts (default DejaVu Sans)");
}

sim::Result<render::PictureLook> lookFrom(const LookArgs& a) {
  render::PictureLook p;
  auto map = render::Colormap::load(a.colormap, render::assetDir());
  if (!map) return sim::Error{"--colormap: " + map.error().message};
  p.colormap = *map;
  p.style.panel.marks = a.marks;
  p.style.panel.chains = a.chains;
  p.style.panel.overlays = !a.noOverlays;
  p.style.colorBar = !a.noColorbar;
  if (a.noOutline) p.style.disks = render::DiskStyle{};
  if (!a.background.empty()) {
    auto c = render::parseColor(a.background);
    if (!c) return sim::Error{"--background: " + c.error().message};
    p.style.background = *c;
    // Light text on dark backgrounds (Rec. 709 luma below one half).
    if (0.2126f * c->r + 0.7152f * c->g + 0.0722f * c->b < 0.5f)
      p.style.panel.text = {0.92f, 0.92f, 0.92f, 1.0f};
  }
  if (!a.radiusRange.empty()) {
    char* end = nullptr;
    const double lo = std::strtod(a.radiusRange.c_str(), &end);
    const bool comma = *end == ',';
    const double hi = comma ? std::strtod(end + 1, &end) : 0.0;
    if (!comma || *end != '\0' || !(hi > lo) || !(lo >= 0.0))
      return sim::Error{"--radius-range " + a.radiusRange + ": expected LO,HI with 0 <= LO < HI"};
    p.style.scale = render::ColorScale{lo, hi};
  }
  p.style.columns = a.columns;
  if (!a.font.empty()) p.fonts.fontPath = a.font;
  return p;
}

sim::Status writeSideBySide(const std::vector<std::string>& runs,
                            const std::vector<std::int64_t>& quakes, const std::string& png,
                            const std::string& mp4) {
  auto look = render::defaultLook();
  if (!look) return look.error();
  auto grid = render::planRunGrid({runs, quakes, {}, {}, false});
  if (!grid) return grid.error();
  auto renderer = render::Renderer::create(look->fonts);
  if (!renderer) return renderer.error();
  if (sim::Status s = render::renderGrid(**renderer, *grid, *look); !s) return s;
  if (sim::Status s = render::writePng(png, (*renderer)->image(), look->png); !s) return s;
  render::MovieRequest request;
  request.runs = runs;
  auto movie = render::planRunMovie(request, *look);
  if (!movie) return movie.error();
  render::MovieOutput output;
  output.mp4 = mp4;
  return render::writeMovie(*movie, output);
}

sim::Result<std::string> snapWorldPng(const sim::World& world, const std::string& path, bool marks,
                                      bool chains) {
  auto look = render::defaultLook();
  if (!look) return look.error();
  look->style.panel.marks = marks;
  look->style.panel.chains = chains;
  auto renderer = render::Renderer::create(look->fonts);
  if (!renderer) return renderer.error();
  if (sim::Status s = render::renderWorld(**renderer, world, *look); !s) return s.error();
  if (sim::Status s = render::writePng(path, (*renderer)->image(), look->png); !s) return s.error();
  return std::to_string((*renderer)->image().width) + "x" +
         std::to_string((*renderer)->image().height);
}

}  // namespace rubble::app
