#pragma once
// From a FrameQuery to what the renderer draws: the panels' frames (matched across runs by
// their clock), the colour mode's values, one window on the world, and the layout the page
// needs to turn a mouse position into world coordinates. The frame, the saved picture and
// every movie frame are composed here, so "save" and "record" give exactly what is shown.

#include <string>
#include <vector>

#include "app/view/panel_source.h"
#include "app/view/view_query.h"
#include "render/figure_layout.h"
#include "render/pictures.h"
#include "sim/result.h"

namespace rubble::app::view {

/// One composed picture, ready for render::renderFigure.
struct ComposedFrame {
  std::vector<sim::PileModel> models;  ///< one per panel
  std::vector<sim::Snapshot> frames;   ///< one per panel
  std::vector<std::string> labels;     ///< one per panel ("" for a single panel)
  render::FigureStyle style;           ///< the look with size, view and values fixed
  render::FigureLayout layout;         ///< where the panels are in the image
  std::string note;                    ///< substitutions made (nearest frames), one per line
  /// The panels as the figure builder takes them (valid while this lives).
  std::vector<sim::PileFrame> panels() const;
};

/// The sources a query shows, in panel order; errors name a run index out of range.
std::vector<const PanelSource*> shownSources(const std::vector<const PanelSource*>& all,
                                             const FrameQuery& query);
/// The position, among the shown sources, of the run whose frames query.frame counts.
std::size_t leadPosition(const FrameQuery& query);
/// Frame query.frame of the lead source and the same instant of the others.
sim::Result<ComposedFrame> composeFrame(const std::vector<const PanelSource*>& sources,
                                        const FrameQuery& query, const render::PictureLook& look);
/// The window every frame of the sources fits in (4 % margin): the default view.
render::View fittedView(const std::vector<const PanelSource*>& sources);
/// The layout as JSON for the page: {"width":…, "height":…, "view":{cx,cy,hw},
/// "panels":[[x,y,w,h],…]}.
std::string layoutJson(const ComposedFrame& frame);

}  // namespace rubble::app::view
