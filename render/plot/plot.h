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
  /// Each y is a lower bound (a τ the data do not resolve): drawn as its marker with an arrow
  /// pointing up from it, no error bars (yLow, yHigh are ignored); the legend shows the arrow.
  bool lowerBounds = false;
  /// Optional text beside each point (same length, "" = none). savePlot places each where it
  /// covers no point, error bar, line, legend or label placed before it (beside, then above or
  /// below the point, then farther out with a leader line), in series and point order.
  std::vector<std::string> pointLabels;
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
  /// The legend's preferred corner: top right, or top left. savePlot moves it where it covers
  /// no data (the other top corner, the bottom ones, the top or bottom centre, in that order),
  /// raising the y range's top when it is not fixed and no place is free.
  bool legendTopLeft = false;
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
/// A rectangle on the drawn page: pixels (points for SVG, PDF), x right, y down from the top left.
struct PageBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const PageBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

/// What savePlot placed on the page itself, for tests: every point label's box, every legend's
/// box inside the axes, what they had to keep clear of (markers, error bars, arrows, lines,
/// reference lines, leader lines, panels drawn over a panel) and where the markers are.
struct PlotLayout {
  struct Label {
    std::size_t panel = 0;
    std::string text;
    PageBox box;          ///< the text's extent as PLplot's driver measures it
    bool leader = false;  ///< placed away from its point, with a line to it
    bool clear = true;    ///< covers nothing (false: no candidate place was free)
  };
  struct Point {
    std::size_t panel = 0, series = 0, index = 0;  ///< Figure::panels, Panel::series, the point
    double x = 0, y = 0;                           ///< where its marker is centred
  };
  struct Legend {
    std::size_t panel = 0;
    PageBox box;
    bool clear = true;  ///< covers no obstacle (false: no place was free)
  };
  std::vector<Label> labels;
  std::vector<Legend> legends;  ///< legends inside the axes (not those under them)
  std::vector<std::pair<std::size_t, PageBox>> obstacles;  ///< (panel, box)
  std::vector<bool> obstacleIsLine;  ///< per obstacle: part of a line (data, reference, leader)
  std::vector<Point> points;                               ///< every point with a marker
};

/// Draws the figure to `path` (.png, .svg or .pdf), and, given `layout`, says where it placed the
/// point labels. Errors: unknown extension, driver missing, empty data, non-positive data on a
/// log axis.
sim::Status savePlot(const Figure& fig, const std::string& path, PlotLayout* layout = nullptr);

}  // namespace rubble::render::plot
