#include "render/figure.h"

#include <algorithm>
#include <limits>

#include "render/figure_layout.h"
#include "render/renderer.h"

namespace rubble::render {
namespace {

constexpr int kMaxSide = 16384;  // OSMesa's largest viewport side

}  // namespace

DiskStyle defaultDiskStyle(double smallGrainRadiusPx) {
  DiskStyle d;
  d.outlineWidth = smallGrainRadiusPx >= 1.5 ? 1.0f : 0.0f;
  return d;
}

sim::Result<DrawList> buildFigure(const std::vector<sim::PileFrame>& panels,
                                  const std::vector<std::string>& labels, const Colormap& colormap,
                                  const FigureStyle& style) {
  if (panels.empty()) return sim::Error{"a figure needs at least one snapshot"};
  for (const sim::PileFrame& p : panels)
    if (!p.model || !p.frame || p.frame->size() != p.model->size())
      return sim::Error{"a figure panel's frame does not match its pile model"};
  if (labels.size() != panels.size())
    return sim::Error{"a figure of " + std::to_string(panels.size()) + " panels got " +
                      std::to_string(labels.size()) + " labels"};
  if (style.values) {
    if (style.values->perPanel.size() != panels.size())
      return sim::Error{"grain values for " + std::to_string(style.values->perPanel.size()) +
                        " panels in a figure of " + std::to_string(panels.size())};
    for (std::size_t k = 0; k < panels.size(); ++k)
      if (style.values->perPanel[k].size() != panels[k].model->size())
        return sim::Error{"grain values of panel " + std::to_string(k) +
                          " do not match its grains"};
  }
  const int n = static_cast<int>(panels.size());
  const FigureLayout layout =
      style.width > 0 && style.height > 0
          ? layoutForImageSize(n, style.columns, style.width, style.height, style.colorBar)
          : layoutForPanelSize(n, style.columns, style.panelSize, style.colorBar);
  if (layout.width > kMaxSide || layout.height > kMaxSide)
    return sim::Error{"figure of " + std::to_string(layout.width) + "x" +
                      std::to_string(layout.height) + " px is larger than " +
                      std::to_string(kMaxSide) + " px a side; use a smaller panel size"};
  DrawList list;
  list.width = layout.width;
  list.height = layout.height;
  list.background = style.background;
  const View view = style.view ? *style.view : fitView(panels);
  std::vector<const sim::PileModel*> models;
  for (const sim::PileFrame& p : panels) models.push_back(p.model);
  const ColorScale scale = style.scale ? *style.scale : radiusScale(colormap.kind(), models);
  double rSmall = std::numeric_limits<double>::infinity();
  for (const sim::PileModel* m : models)
    for (double r : m->radius) rSmall = std::min(rSmall, r);
  const PanelMapping first{layout.panels[0], view};
  list.diskStyle = style.disks ? *style.disks : defaultDiskStyle(rSmall * first.scale());
  for (int k = 0; k < n; ++k) {
    const PanelMapping map{layout.panels[static_cast<std::size_t>(k)], view};
    const sim::PileFrame& panel = panels[static_cast<std::size_t>(k)];
    if (style.values)
      addGrains(list, panel, map, colormap, style.values->scale, style.panel,
                &style.values->perPanel[static_cast<std::size_t>(k)]);
    else
      addGrains(list, panel, map, colormap, scale, style.panel);
    addForceChains(list, panel, map, style.panel);
    const Rect& r = map.rect;
    list.clips.push_back({r.x, r.y, r.w, r.h, list.disks.size(), list.lines.size()});
    addOverlays(list, panel, map.rect, labels[static_cast<std::size_t>(k)], style.panel);
  }
  if (style.colorBar) {
    if (style.values)
      addColorBar(list, layout.colorBar, colormap, style.values->scale, style.panel,
                  style.values->title, style.values->swatches);
    else
      addColorBar(list, layout.colorBar, colormap, scale, style.panel);
  }
  return list;
}

sim::Status renderFigure(Renderer& renderer, const std::vector<sim::PileFrame>& panels,
                         const std::vector<std::string>& labels, const Colormap& colormap,
                         const FigureStyle& style) {
  auto list = buildFigure(panels, labels, colormap, style);
  if (!list) return list.error();
  return renderer.render(*list);
}

}  // namespace rubble::render
