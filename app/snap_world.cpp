#include "app/snap_world.h"

#include "app/picture_options.h"
#include "render/figure.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "sim/snapshot.h"

namespace rubble::app {

sim::Result<std::string> snapWorld(const sim::World& world, const std::string& path, bool marks,
                                   bool chains) {
  auto colormap = render::Colormap::load("redblue", assetDir());
  if (!colormap) return colormap.error();
  const sim::Snapshot snap = sim::takeSnapshot(world, chains);
  render::FigureStyle style;
  style.panel.marks = marks;
  style.panel.chains = chains;
  auto renderer = render::Renderer::create();
  if (!renderer) return renderer.error();
  if (sim::Status s = render::renderFigure(**renderer, {&snap}, {""}, *colormap, style); !s)
    return s.error();
  if (sim::Status s = render::writePng(path, (*renderer)->image()); !s) return s.error();
  return std::to_string((*renderer)->image().width) + "x" +
         std::to_string((*renderer)->image().height);
}

}  // namespace rubble::app
