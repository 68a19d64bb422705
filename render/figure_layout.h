#pragma once
// Where panels and the colour bar go in a figure (GL-free): a grid of square panels (Fig. 2,
// side-by-side backend comparisons) with an optional colour-bar strip on the right.

#include <vector>

namespace rubble::render {

/// A rectangle in image pixels, y down.
struct Rect {
  float x = 0, y = 0;  ///< top-left corner [px]
  float w = 0, h = 0;  ///< size [px]
};

/// Panels and bar of one figure.
struct FigureLayout {
  int width = 0, height = 0;  ///< image size [px]
  int columns = 1, rows = 1;  ///< grid shape
  std::vector<Rect> panels;   ///< square panels, row by row
  Rect colorBar;              ///< the bar's strip; w == 0 when there is none
};

/// Columns for n panels when none are asked: up to 3 in a row, 4 as 2 x 2, then ceil(sqrt(n)).
int defaultColumns(int panels);
/// Width of the colour-bar strip beside panels of `panelSize` px.
int colorBarStripWidth(int panelSize);
/// Panels of `panelSize` px (grid gutters included), the strip to their right.
FigureLayout layoutForPanelSize(int panels, int columns, int panelSize, bool colorBar);
/// The same grid fitted, centred, into an image of width x height px (movie frames).
FigureLayout layoutForImageSize(int panels, int columns, int width, int height, bool colorBar);

}  // namespace rubble::render
