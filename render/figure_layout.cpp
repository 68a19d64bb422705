#include "render/figure_layout.h"

#include <algorithm>
#include <cmath>

namespace rubble::render {
namespace {

int gutterFor(int panelSize) {
  return std::max(2, static_cast<int>(std::lround(0.015 * panelSize)));
}

FigureLayout place(int panels, int columns, int panelSize, bool colorBar, int width, int height) {
  FigureLayout l;
  l.columns = std::max(1, columns > 0 ? std::min(columns, panels) : defaultColumns(panels));
  l.rows = (panels + l.columns - 1) / l.columns;
  const int gutter = gutterFor(panelSize);
  const int strip = colorBar ? colorBarStripWidth(panelSize) : 0;
  const int gridW = l.columns * panelSize + (l.columns - 1) * gutter;
  const int gridH = l.rows * panelSize + (l.rows - 1) * gutter;
  l.width = width > 0 ? width : gridW + strip;
  l.height = height > 0 ? height : gridH;
  const float x0 = 0.5f * static_cast<float>(l.width - gridW - strip);
  const float y0 = 0.5f * static_cast<float>(l.height - gridH);
  for (int k = 0; k < panels; ++k) {
    const int row = k / l.columns, col = k % l.columns;
    l.panels.push_back({std::round(x0 + static_cast<float>(col * (panelSize + gutter))),
                        std::round(y0 + static_cast<float>(row * (panelSize + gutter))),
                        static_cast<float>(panelSize), static_cast<float>(panelSize)});
  }
  if (colorBar)
    l.colorBar = {std::round(x0 + static_cast<float>(gridW)), std::round(y0),
                  static_cast<float>(strip), static_cast<float>(gridH)};
  return l;
}

}  // namespace

int defaultColumns(int panels) {
  if (panels <= 3) return std::max(1, panels);
  if (panels == 4) return 2;
  return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(panels))));
}

int colorBarStripWidth(int panelSize) {
  return std::max(72, static_cast<int>(std::lround(0.15 * panelSize)));
}

FigureLayout layoutForPanelSize(int panels, int columns, int panelSize, bool colorBar) {
  return place(std::max(1, panels), columns, std::max(16, panelSize), colorBar, 0, 0);
}

FigureLayout layoutForImageSize(int panels, int columns, int width, int height, bool colorBar) {
  panels = std::max(1, panels);
  const int cols = std::max(1, columns > 0 ? std::min(columns, panels) : defaultColumns(panels));
  const int rows = (panels + cols - 1) / cols;
  // Largest panel size whose grid, gutters and strip fit in width x height.
  int size = std::max(16, std::min(width / cols, height / rows));
  while (size > 16) {
    const int gutter = gutterFor(size);
    const int strip = colorBar ? colorBarStripWidth(size) : 0;
    if (cols * size + (cols - 1) * gutter + strip <= width &&
        rows * size + (rows - 1) * gutter <= height)
      break;
    --size;
  }
  return place(panels, cols, size, colorBar, width, height);
}

}  // namespace rubble::render
