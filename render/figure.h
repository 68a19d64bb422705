#pragma once
// Figures: N snapshots as a grid of N labelled panels sharing one view scale, one colormap and
// one colour bar. The paper's Fig. 2 grid (`rubble snap`), movie frames (`rubble movie`) and
// side-by-side backend comparisons (`rubble compare`) are all this one layout:
//
//   render::FigureStyle style;                       // defaults: paper look, 768 px panels
//   auto list = render::buildFigure({{&softModel, &soft}, {&box2dModel, &box2d}},
//                                   {"(a) soft", "(b) box2d"}, colormap, style);
//   renderer.render(*list);                          // render/renderer.h
//   render::writePng("compare.png", renderer.image());

#include <optional>
#include <string>
#include <vector>

#include "render/colormap.h"
#include "render/draw_list.h"
#include "render/scene_builder.h"
#include "sim/result.h"
#include "sim/snapshot.h"

namespace rubble::render {

class Renderer;

/// How a figure looks.
struct FigureStyle {
  PanelStyle panel;                ///< marks, chains, overlays, colours
  std::optional<DiskStyle> disks;  ///< outline and mark geometry; else defaultDiskStyle
  bool colorBar = true;            ///< the colour-bar strip on the right
  int columns = 0;                 ///< grid columns; 0 = defaultColumns(N)
  int panelSize = 768;             ///< panel side [px] when width/height are 0
  int width = 0, height = 0;       ///< fixed image size [px] (movies); 0 = from panelSize
  Color background{1, 1, 1, 1};    ///< image background
  std::optional<View> view;        ///< fixed window (movies: no jitter); else fitted to the panels
  std::optional<ColorScale>
      scale;  ///< fixed radius range; else radiusScale over the panels' models
  std::optional<GrainValues> values;  ///< colour by these per-grain values instead of the radius
};

/// Disk style of the paper look: a 1-px darker rim once grains are at least 3 px across.
DiskStyle defaultDiskStyle(double smallGrainRadiusPx);

/// The draw list of the figure: panels[k] labelled labels[k] ("" for none). Errors: no panels,
/// labels of the wrong count, values of the wrong count, an image too large (more than 16384 px
/// a side).
sim::Result<DrawList> buildFigure(const std::vector<sim::PileFrame>& panels,
                                  const std::vector<std::string>& labels, const Colormap& colormap,
                                  const FigureStyle& style);

/// Builds and renders the figure; the pixels are then in renderer.image().
sim::Status renderFigure(Renderer& renderer, const std::vector<sim::PileFrame>& panels,
                         const std::vector<std::string>& labels, const Colormap& colormap,
                         const FigureStyle& style);

}  // namespace rubble::render
