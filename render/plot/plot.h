#pragma once
// Scientific line/marker plots (Ψ curves, parameter sweeps) drawn in-process with PLplot
// (Debian's libplplot, cairo drivers): PNG, SVG or PDF by the file extension. A small
// declarative layer: a Figure holds panels, a panel holds series; savePlot() draws it.
// Choice and reasons: docs/PLOTS.md.

#include <optional>
#include <string>
#include <vector>

#include "sim/result.h"

namespace rubble::render::plot {

enum class Marker { None, Circle, Square, Triangle, Diamond, Cross };

/// One curve or set of points.
struct Series {
  std::string label;                ///< legend text ("" = not in the legend)
  std::vector<double> x, y;         ///< data (same length)
  std::vector<double> yLow, yHigh;  ///< optional: a shaded band or error bars (same length)
  bool band = false;                ///< draw yLow..yHigh as a translucent band (else error bars)
  bool line = true;                 ///< join the points
  bool dashed = false;              ///< dashed line
  Marker marker = Marker::None;     ///< marker at each point
  int colour = -1;                  ///< palette index 0..7 (-1 = by series order)
  double width = 2.0;               ///< line width [pt]
  std::vector<std::string> pointLabels;  ///< optional text beside each point (same length)
};

/// A horizontal reference line (e.g. the J* = ∞ value of Figs. 9-10).
struct ReferenceLine {
  double y = 0.0;
  std::string label;
  int colour = 0;
};

/// One set of axes and the series drawn in it.
struct Panel {
  std::string title, xLabel, yLabel;             ///< UTF-8 text; units in the labels
  bool xLog = false, yLog = false;               ///< logarithmic axes (data must be > 0)
  std::optional<double> xMin, xMax, yMin, yMax;  ///< limits (default: data range + margin)
  std::vector<Series> series;
  std::vector<ReferenceLine> references;
  bool legend = true;
  bool legendTopLeft = false;  ///< default top right
  bool legendBelow = false;    ///< under the axes (x label included), for many entries: the
                               ///< panel's `bottom` must leave legendBelowShare() of room
  double textScale = 1.0;      ///< relative text size (insets use ~0.7)
  /// Where the axes sit on the page, as fractions of width/height (0..1, y up).
  double left = 0.12, right = 0.95, bottom = 0.12, top = 0.9;
};

struct Figure {
  int width = 1200, height = 800;  ///< pixels (PNG) or points (SVG, PDF)
  std::vector<Panel> panels;       ///< drawn in order (an inset comes after its host)
  std::string note;  ///< optional line across the top of the page (e.g. a departure from the
                     ///< paper's model); the panels move down to make room for it
};

/// How much larger PLplot's text is on a width × height page than on 1200 × 800 (it grows as
/// √(width · height): measured on 1200 × 800, 1200 × 1088 and 2400 × 1600).
double textGrowth(int width, int height);
/// The share of a width × height page's height that a legend of `entries` rows below the axes
/// needs between the axes and the page's foot.
double legendBelowShare(int entries, int width, int height);
/// Lays out rows × cols panels on the page (row 0 on top), leaving room for labels.
void gridLayout(Figure& fig, int rows, int cols);
/// Draws the figure to `path` (.png, .svg or .pdf). Errors: unknown extension, driver missing,
/// empty data, non-positive data on a log axis.
sim::Status savePlot(const Figure& fig, const std::string& path);

}  // namespace rubble::render::plot
