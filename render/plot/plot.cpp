#include "render/plot/plot.h"
#include "sim/io/atomic_file.h"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <mutex>
#include <tuple>
#include <utility>

namespace rubble::render::plot {
namespace {

// Okabe–Ito palette (distinguishable with colour-vision deficiencies), then greys, then a
// purple and a brown so that ten runs overlaid (Fig. 3's grids) get ten colours.
constexpr int kColours = 10;
constexpr int kPalette[kColours][3] = {{0, 114, 178},  {213, 94, 0},   {0, 158, 115}, {204, 121, 167},
                                       {230, 159, 0},  {86, 180, 233}, {0, 0, 0},     {120, 120, 120},
                                       {117, 112, 179}, {140, 86, 40}};
constexpr int kFirstData = 2;  // cmap0 index of palette entry 0 (0 = background, 1 = ink)

// A legend below the axes starts this far under them (tick labels and the x label above it);
// each of its rows is about kLegendRowPx high. Pixels on a 1200 × 800 page: PLplot's text
// grows with the page, as √(width · height) (measured on 1200 × 800, 1200 × 1088, 2400 × 1600).
constexpr double kBelowAxesPx = 92.0;
constexpr double kLegendRowPx = 32.0;  // at kBelowTextScale
constexpr double kBelowTextScale = 0.7;
// A grid panel's tick labels and x label (with a subscript) reach this far under its axes, its
// title this far above them: pixels on a 1200 × 800 page at text scale 0.8 (measured on Fig. 4's
// 1200 × 1100 page: 76 and 38 px there, 65 and 32 px here), with ~10 px to spare.
constexpr double kGridBelowPx = 76.0;
constexpr double kGridAbovePx = 40.0;

std::mutex gPlplotMutex;  // PLplot keeps global state

const char* deviceFor(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".png") return "pngcairo";
  if (ext == ".svg") return "svgcairo";
  if (ext == ".pdf") return "pdfcairo";
  return nullptr;
}

bool deviceAvailable(const char* name) {
  const char** menu = nullptr;
  const char** devs = nullptr;
  int n = 64;
  menu = new const char*[static_cast<std::size_t>(n)];
  devs = new const char*[static_cast<std::size_t>(n)];
  plgDevs(&menu, &devs, &n);
  bool found = false;
  for (int i = 0; i < n; ++i) found = found || std::strcmp(devs[i], name) == 0;
  delete[] menu;
  delete[] devs;
  return found;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

// A fixed axis limit in plot coordinates (log10 on a log axis), NaN for none: a limit a log axis
// cannot take (≤ 0) or that is not a number is no limit, since PLplot would loop for ever drawing
// the ticks of an axis from log10(0) = −∞.
double fixedLimit(const std::optional<double>& v, bool log) {
  if (!v || !std::isfinite(*v) || (log && !(*v > 0))) return NAN;
  return log ? std::log10(*v) : *v;
}

// Axis limits in plot coordinates (log10 for log axes), with a 5 % margin when not fixed. (The
// optionals are read once, by reference: GCC 12 warned of copies it thought uninitialised.)
void limits(Range r, bool log, const std::optional<double>& fixedLo,
            const std::optional<double>& fixedHi, double& lo, double& hi) {
  const double fLo = fixedLimit(fixedLo, log), fHi = fixedLimit(fixedHi, log);
  if (log) {
    r.lo = std::log10(r.lo);
    r.hi = std::log10(r.hi);
  }
  if (r.empty()) {
    r.lo = 0;
    r.hi = 1;
  }
  if (r.hi - r.lo < 1e-12 * (std::abs(r.hi) + 1.0)) {
    r.lo -= 0.5;
    r.hi += 0.5;
  }
  // 5 % of the span shown: from a fixed limit when there is one (a y axis from 0 under data
  // near 1 put the largest point on the frame with 5 % of the data's own span)
  const double pad = 0.05 * ((std::isnan(fHi) ? r.hi : std::max(fHi, r.hi)) -
                             (std::isnan(fLo) ? r.lo : std::min(fLo, r.lo)));
  lo = std::isnan(fLo) ? r.lo - pad : fLo;
  hi = std::isnan(fHi) ? r.hi + pad : fHi;
  if (log) {  // PLplot labels decades only: show at least one whole decade
    if (std::isnan(fLo)) lo = std::floor(lo);
    if (std::isnan(fHi)) hi = std::max(std::ceil(hi), lo + 1.0);
  }
}

std::vector<double> transformed(const std::vector<double>& v, bool log) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = log ? std::log10(v[i]) : v[i];
  return out;
}

// Markers as UTF-8 glyphs, drawn by the cairo driver in the plot's font, so the legend shows
// exactly the glyph of the data.
const char* markerGlyph(Marker m) {
  switch (m) {
    case Marker::Circle:
      return "●";
    case Marker::Square:
      return "■";
    case Marker::Triangle:
      return "▲";
    case Marker::Diamond:
      return "◆";
    case Marker::Cross:
      return "✕";
    case Marker::None:
      return "";
  }
  return "";
}

sim::Status checkPanel(const Panel& p, std::size_t index) {
  for (const Series& s : p.series) {
    if (s.x.size() != s.y.size())
      return sim::Error{"plot panel " + std::to_string(index) + ", series '" + s.label +
                        "': x and y differ in length"};
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if ((p.xLog && !(s.x[i] > 0)) || (p.yLog && !(s.y[i] > 0)))
        return sim::Error{"plot panel '" + p.title + "', series '" + s.label +
                          "': non-positive value on a logarithmic axis"};
    }
  }
  return sim::okStatus();
}

// A panel's world coordinates (log10 on a log axis) on the page: pixels, y down.
struct PageMap {
  double x0, x1, y0, y1;            // world limits
  double left, right, bottom, top;  // the axes, fractions of the page (y up)
  int width, height;                // page
  double px(double x) const { return (left + (x - x0) / (x1 - x0) * (right - left)) * width; }
  double py(double y) const {
    return (1.0 - (bottom + (y - y0) / (y1 - y0) * (top - bottom))) * height;
  }
  double wx(double px) const { return x0 + (px / width - left) / (right - left) * (x1 - x0); }
  double wy(double py) const {
    return y0 + ((1.0 - py / height) - bottom) / (top - bottom) * (y1 - y0);
  }
  PageBox axes() const {
    return {left * width, (1.0 - top) * height, right * width, (1.0 - bottom) * height};
  }
};

constexpr int kInvisible = 12;  // cmap0 index of a fully transparent colour (measuring)

// Character height at `scale` [page px].
double charHeightPx(double scale, double pxPerMm) {
  PLFLT def, ht;
  plschr(0.0, scale);
  plgchr(&def, &ht);
  return ht * pxPerMm;
}

// The width of `text` at character scale `scale` [page px], as the driver measures it (cairo asks
// pango): a one-entry legend of the text twice over is wider than one of the text by the text's
// width (its borders the same); both drawn in the transparent colour. (PLplot's string-length
// call is not in its public API, and an empty text does not reset the cairo driver's measure.)
double textWidthPx(const std::string& text, double scale, const PageMap& m) {
  auto width = [&](const char* t) {
    const PLINT opt = PL_LEGEND_NONE, colour = kInvisible;
    const char* texts[1] = {t};
    PLFLT w = 0, h = 0;
    pllegend(&w, &h, 0, PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_LEFT, 0.0, 0.0, 0.0,
             0, 1, 1, 1, 1, 1, &opt, 0.0, scale, 1.0, 0.0, &colour, texts, nullptr, nullptr,
             nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr);
    return w;
  };
  const double once = width(text.c_str()), twice = width((text + text).c_str());
  return (twice - once) * (m.right - m.left) * m.width;
}

PageBox around(double cx, double cy, double halfW, double halfH) {
  return {cx - halfW, cy - halfH, cx + halfW, cy + halfH};
}

double overlapArea(const PageBox& a, const PageBox& b) {
  const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const double h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  return w > 0 && h > 0 ? w * h : 0.0;
}

// Where a point label of w × h px goes: the first candidate place, in a fixed order, inside the
// axes and clear of every obstacle and label placed before; beside the point (right, left), above
// or below it, diagonally, then the same farther out (drawn with a leader line). With no clear
// place, the candidate that covers least.
struct Placement {
  PageBox box;
  bool leader = false, clear = true;
};
Placement placeLabel(double px, double py, double r, double w, double h, const PageBox& inside,
                     const std::vector<PageBox>& taken) {
  const double gap = 0.3 * h;
  std::vector<Placement> candidates;
  for (int ring = 0; ring < 3; ++ring) {
    const double d = r + gap + ring * 1.5 * h;  // from the point's centre to the label's near edge
    const double dd = r * 0.7 + gap + ring * 1.5 * h * 0.7;  // diagonal: each direction
    const bool far = ring > 0;
    candidates.push_back({{px + d, py - h / 2, px + d + w, py + h / 2}, far});      // right
    candidates.push_back({{px - d - w, py - h / 2, px - d, py + h / 2}, far});      // left
    candidates.push_back({{px - w / 2, py - d - h, px + w / 2, py - d}, far});      // above
    candidates.push_back({{px - w / 2, py + d, px + w / 2, py + d + h}, far});      // below
    candidates.push_back({{px + dd, py - dd - h, px + dd + w, py - dd}, far});      // above right
    candidates.push_back({{px - dd - w, py - dd - h, px - dd, py - dd}, far});      // above left
    candidates.push_back({{px + dd, py + dd, px + dd + w, py + dd + h}, far});      // below right
    candidates.push_back({{px - dd - w, py + dd, px - dd, py + dd + h}, far});      // below left
  }
  const Placement* best = nullptr;
  double bestCover = INFINITY;
  for (const Placement& c : candidates) {
    if (c.box.x0 < inside.x0 || c.box.x1 > inside.x1 || c.box.y0 < inside.y0 || c.box.y1 > inside.y1)
      continue;
    double cover = 0;
    for (const PageBox& t : taken) cover += overlapArea(c.box, t);
    if (cover == 0) return c;
    if (cover < bestCover) {
      bestCover = cover;
      best = &c;
    }
  }
  Placement p = best ? *best : candidates.front();
  p.clear = false;
  return p;
}

// `covering`: the page boxes of panels drawn after this one over its axes (an inset), which its
// legend keeps clear of. With `planOnly`, draws nothing and returns the width [px] its legend
// needs right of the axes: positive when it finds no free place inside them, negative when it
// does, 0 with no legend inside; with `outside`, draws the legend there (savePlot narrowed the
// axes for it).
double drawPanel(const Panel& p, std::size_t index, int pageWidth, int pageHeight,
                 const std::vector<PageBox>& covering, bool planOnly, bool outside,
                 PlotLayout* layout) {
  Range rx, ry;
  for (const Series& s : p.series) {
    for (double v : s.x) rx.add(v);
    for (double v : s.y) ry.add(v);
    if (s.lowerBounds) continue;
    for (double v : s.yLow) ry.add(v);
    for (double v : s.yHigh) ry.add(v);
  }
  for (const ReferenceLine& r : p.references) ry.add(r.y);
  double x0, x1, y0, y1;
  limits(rx, p.xLog, p.xMin, p.xMax, x0, x1);
  limits(ry, p.yLog, p.yMin, p.yMax, y0, y1);
  plschr(0.0, 1.0 * p.textScale);
  plvpor(p.left, p.right, p.bottom, p.top);
  PLFLT mmX0, mmX1, mmY0, mmY1;
  plgspa(&mmX0, &mmX1, &mmY0, &mmY1);
  const double pxPerMm = pageWidth / (mmX1 - mmX0);
  const double markerPx = charHeightPx(0.6 * p.textScale, pxPerMm);
  plschr(0.0, 1.0 * p.textScale);
  const double markerR = 0.7 * markerPx;  // a marker's half-size [px] (its glyph's ink, measured)
  const double arrowPx = 2.0 * markerPx;  // a lower bound's arrow, from the point up
  // a lower bound's arrow inside the axes: the y range's top raised when it is the data's
  {
    const double axesPx = (p.top - p.bottom) * pageHeight;
    const double share = (arrowPx + markerR + 0.5 * markerPx) / axesPx;  // the tip off the frame
    const bool fixedTop = !std::isnan(fixedLimit(p.yMax, p.yLog));
    for (const Series& s : p.series)
      if (s.lowerBounds && !fixedTop && share < 0.5)
        for (double v : s.y) {
          const double y = p.yLog ? std::log10(v) : v;
          if (std::isfinite(y) && y + share * (y1 - y0) > y1) y1 = (y - share * y0) / (1.0 - share);
        }
    if (p.yLog && !fixedTop) y1 = std::ceil(y1 - 1e-9);
  }
  // The legend's entries (its size is measured below with an invisible legend).
  std::vector<int> optArray, lineColours, lineStyles, symbolColours, symbolNumbers;
  std::vector<double> lineWidths, symbolScales;
  std::vector<std::string> texts, symbols;
  std::vector<int> seriesColour;
  {
    int auto_ = 0;
    for (const Series& s : p.series) {
      const int colour = kFirstData + (s.colour >= 0 ? s.colour : auto_++) % kColours;
      seriesColour.push_back(colour);
      if (s.label.empty()) continue;
      int opt = 0;
      if (s.line) opt |= PL_LEGEND_LINE;
      if (s.marker != Marker::None) opt |= PL_LEGEND_SYMBOL;
      optArray.push_back(opt ? opt : PL_LEGEND_LINE);
      lineColours.push_back(colour);
      lineStyles.push_back(s.dashed ? 2 : 1);
      lineWidths.push_back(s.width);
      symbolColours.push_back(colour);
      symbolScales.push_back(0.6);
      symbolNumbers.push_back(1);
      texts.push_back(s.label);
      symbols.push_back(std::string(markerGlyph(s.marker)) + (s.lowerBounds ? "↑" : ""));
    }
    for (const ReferenceLine& r : p.references) {
      if (r.label.empty()) continue;
      const int colour = kFirstData + r.colour % kColours;
      optArray.push_back(PL_LEGEND_LINE);
      lineColours.push_back(colour);
      lineStyles.push_back(3);
      lineWidths.push_back(1.5);
      symbolColours.push_back(colour);
      symbolScales.push_back(0.6);
      symbolNumbers.push_back(1);
      texts.push_back(r.label);
      symbols.push_back("");
    }
  }
  const bool legendInside = p.legend && !texts.empty() && !p.legendBelow;
  // Draws the legend (visible) or only measures it (drawn in the transparent colour); inside the
  // axes its top left corner at (bx0, byTop), fractions of the axes (y up). Returns its size, in
  // fractions of the axes.
  auto drawLegend = [&](bool visible, double bx0, double byTop) {
    std::vector<const char*> textPtrs, symbolPtrs;
    for (const auto& t : texts) textPtrs.push_back(t.c_str());
    for (const auto& s : symbols) symbolPtrs.push_back(s.c_str());
    const PLINT n = static_cast<PLINT>(texts.size());
    std::vector<int> ink(texts.size(), 1), hidden(texts.size(), kInvisible);
    PLFLT w = 0, h = 0;
    // The sample column: a line needs its length; symbols alone need only their own width (the
    // line's would stand as a blank between the symbol and its text).
    bool anyLine = false;
    for (int o : optArray) anyLine = anyLine || (o & PL_LEGEND_LINE);
    const double sampleWidth = anyLine ? 0.08 : 0.02;
    plscol0a(13, 255, 255, 255, 0.85);
    const int position = PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_LEFT;
    double xOffset = bx0, yOffset = 1.0 - byTop, textScale = 0.8 * p.textScale;
    if (p.legendBelow) {  // the strip under the axes, from below the x label to the page's foot
      plvpor(p.left, p.right, 0.0, p.bottom);
      plwind(0.0, 1.0, 0.0, 1.0);
      xOffset = 0.0;
      textScale = kBelowTextScale * p.textScale;
      yOffset = kBelowAxesPx * textGrowth(pageWidth, pageHeight) / (p.bottom * pageHeight);
    }
    plschr(0.0, 1.0 * p.textScale);
    const PLINT opt = visible ? PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX : 0;
    pllegend(&w, &h, opt, position, xOffset, yOffset, sampleWidth, 13, 1, 1, 0, 0, n,
             optArray.data(), 0.8, textScale, 1.6, 0.0, visible ? ink.data() : hidden.data(),
             textPtrs.data(), nullptr, nullptr, nullptr, nullptr,
             visible ? lineColours.data() : hidden.data(), lineStyles.data(), lineWidths.data(),
             visible ? symbolColours.data() : hidden.data(), symbolScales.data(),
             symbolNumbers.data(), symbolPtrs.data());
    return std::pair<double, double>{w, h};
  };

  // Everything the data put inside the axes on `m`, as page boxes: markers, error bars, lower
  // bounds' arrows, lines (a box every few pixels), reference lines; and the markers' centres.
  // What the legend and the point labels keep clear of.
  auto dataBoxes = [&](const PageMap& m, std::vector<PageBox>& out, std::vector<bool>& line,
                       std::vector<PlotLayout::Point>* points) {
    const std::size_t before = out.size();
    std::vector<std::size_t> lineFrom;  // where each run of line boxes starts and ends
    for (std::size_t si = 0; si < p.series.size(); ++si) {
      const Series& s = p.series[si];
      const std::vector<double> x = transformed(s.x, p.xLog), y = transformed(s.y, p.yLog);
      const std::size_t n = x.size();
      const bool bars = !s.lowerBounds && !s.band && !s.yLow.empty() && s.yLow.size() == n &&
                        s.yHigh.size() == n;
      if (bars) {
        const std::vector<double> lo = transformed(s.yLow, p.yLog), hi = transformed(s.yHigh, p.yLog);
        for (std::size_t k = 0; k < n; ++k)
          out.push_back({m.px(x[k]) - markerR, m.py(hi[k]), m.px(x[k]) + markerR, m.py(lo[k])});
      }
      if (s.line && n > 1) lineFrom.push_back(out.size());
      if (s.line && n > 1)
        for (std::size_t k = 0; k + 1 < n; ++k) {
          const double ax = m.px(x[k]), ay = m.py(y[k]), bx = m.px(x[k + 1]), by = m.py(y[k + 1]);
          const int steps = 1 + static_cast<int>(std::hypot(bx - ax, by - ay) / 4.0);
          for (int j = 0; j <= steps; ++j)
            out.push_back(around(ax + (bx - ax) * j / steps, ay + (by - ay) * j / steps, 2.0, 2.0));
        }
      if (s.line && n > 1) lineFrom.push_back(out.size());
      if (s.marker != Marker::None)
        for (std::size_t k = 0; k < n; ++k) {
          out.push_back(around(m.px(x[k]), m.py(y[k]), markerR, markerR));
          if (points) points->push_back({index, si, k, m.px(x[k]), m.py(y[k])});
        }
      if (s.lowerBounds)
        for (std::size_t k = 0; k < n; ++k) {
          const double cx = m.px(x[k]), cy = m.py(y[k]), tip = cy - markerR - arrowPx;
          const double head = 0.45 * markerPx;
          out.push_back({cx - 0.6 * head, tip, cx + 0.6 * head, cy});
        }
    }
    lineFrom.push_back(out.size());
    for (const ReferenceLine& r : p.references) {
      const double yy = p.yLog ? std::log10(r.y) : r.y;
      out.push_back({m.axes().x0, m.py(yy) - 1.5, m.axes().x1, m.py(yy) + 1.5});
    }
    lineFrom.push_back(out.size());
    line.resize(out.size(), false);
    for (std::size_t i = before; i < out.size(); ++i) line[i] = false;
    for (std::size_t k = 0; k + 1 < lineFrom.size(); k += 2)
      for (std::size_t i = lineFrom[k]; i < lineFrom[k + 1]; ++i) line[i] = true;
  };

  // Where the legend goes inside the axes: the first place, in a fixed order, whose box covers
  // nothing dataBoxes lists nor a panel drawn over this one: the preferred top corner (right, or
  // left with legendTopLeft), the other, the bottom corners on the same sides, the top centre,
  // the bottom centre. With none free, the y range's top (when not fixed) is raised, step by step
  // (a tenth of the span, up to 60 %; on a log axis one decade), until one is. Failing that, the
  // range as it was and the place that covers least.
  PageBox legendBox;
  bool legendClear = true;
  double legendX0 = 0.02, legendTop = 0.98;
  {
    double lw = 0, lh = 0;
    plwind(0.0, 1.0, 0.0, 1.0);  // a window set (pllegend restores the one it finds)
    if (legendInside) std::tie(lw, lh) = drawLegend(false, 0.02, 0.98);
    const double o = 0.02;
    const double xl = o, xr = 1.0 - o - lw, xc = 0.5 - 0.5 * lw, yt = 1.0 - o, yb = o + lh;
    const double first = p.legendTopLeft ? xl : xr, second = p.legendTopLeft ? xr : xl;
    const std::pair<double, double> places[] = {{first, yt}, {second, yt}, {first, yb},
                                                {second, yb}, {xc, yt},     {xc, yb}};
    const bool fixedTop = !std::isnan(fixedLimit(p.yMax, p.yLog));
    const int maxGrow = !legendInside || fixedTop ? 0 : p.yLog ? 1 : 6;
    const double y1Data = y1, step = p.yLog ? 1.0 : 0.1 * (y1 - y0);
    double bestCover = INFINITY, bestX = xr, bestTop = yt;
    for (int grow = 0; legendInside && grow <= maxGrow; ++grow) {
      const double top = y1Data + grow * step;
      const PageMap m{x0, x1, y0, top, p.left, p.right, p.bottom, p.top, pageWidth, pageHeight};
      std::vector<PageBox> boxes = covering;
      std::vector<bool> line(boxes.size(), false);
      dataBoxes(m, boxes, line, nullptr);
      bool found = false;
      for (const auto& [bx0, byTop] : places) {
        const PageBox b{(p.left + bx0 * (p.right - p.left)) * pageWidth,
                        (1.0 - (p.bottom + byTop * (p.top - p.bottom))) * pageHeight,
                        (p.left + (bx0 + lw) * (p.right - p.left)) * pageWidth,
                        (1.0 - (p.bottom + (byTop - lh) * (p.top - p.bottom))) * pageHeight};
        const PageBox clearOf{b.x0 - 2, b.y0 - 2, b.x1 + 2, b.y1 + 2};  // a gap of 2 px
        // covered area, a line's counted a hundredth of a point's (a legend with no free place
        // had better cut a line, which the eye follows on either side, than hide a point)
        double cover = 0;
        for (std::size_t i = 0; i < boxes.size(); ++i)
          cover += overlapArea(clearOf, boxes[i]) * (line[i] ? 0.01 : 1.0);
        if (cover == 0) {
          y1 = top;
          legendBox = b;
          legendX0 = bx0;
          legendTop = byTop;
          found = true;
          break;
        }
        if (grow == 0 && cover < bestCover) {
          bestCover = cover;
          bestX = bx0;
          bestTop = byTop;
          legendBox = b;
        }
      }
      if (found) break;
      if (grow == maxGrow) {  // nothing free: the range as it was, the place covering least
        legendClear = false;
        legendX0 = bestX;
        legendTop = bestTop;
      }
    }
    // or, when savePlot has made room, right of the axes from their top (a gap of 12 px)
    const double axesWidthPx = (p.right - p.left) * pageWidth;
    const double gapPx = 12.0 * textGrowth(pageWidth, pageHeight);
    if (planOnly) return !legendInside ? 0.0 : (legendClear ? -1.0 : 1.0) * (lw * axesWidthPx + gapPx);
    if (outside && legendInside) {
      legendClear = true;
      legendX0 = 1.0 + gapPx / axesWidthPx;
      legendTop = 1.0;
      const double right = p.right * pageWidth + gapPx, top = (1.0 - p.top) * pageHeight;
      legendBox = {right, top, right + lw * axesWidthPx, top + lh * (p.top - p.bottom) * pageHeight};
    }
  }
  const PageMap map{x0, x1, y0, y1, p.left, p.right, p.bottom, p.top, pageWidth, pageHeight};
  plwind(0.0, 1.0, 0.0, 1.0);  // clear the panel's area (an inset covers its host's grid)
  {
    const double bx[4] = {0, 1, 1, 0}, by[4] = {0, 0, 1, 1};
    plcol0(0);
    plfill(4, bx, by);
  }
  plwind(x0, x1, y0, y1);
  plcol0(1);
  plwidth(1.0);
  // 'f': fixed-point labels (no detached "x10^k" factor that a reader can miss).
  const std::string xopt = std::string("bcnst") + (p.xLog ? "l" : "f");
  const std::string yopt = std::string("bcnstv") + (p.yLog ? "l" : "f");
  plscol0a(15, 225, 225, 225, 1.0);  // grid lines are drawn in the box colour: box first in grey
  plcol0(15);
  plbox(p.xLog ? "gl" : "g", 0, 0, p.yLog ? "gl" : "g", 0, 0);
  plcol0(1);
  plbox(xopt.c_str(), 0, 0, yopt.c_str(), 0, 0);
  // Labels placed by hand: pllab's fixed y-label offset collides with wide tick labels.
  plmtex("b", 3.0, 0.5, 0.5, p.xLabel.c_str());
  plmtex("l", 6.5, 0.5, 0.5, p.yLabel.c_str());
  plmtex("t", 1.5, 0.5, 0.5, p.title.c_str());

  // What the point labels keep clear of: the data, the legend, panels drawn over this one.
  std::vector<PageBox> taken = covering;
  std::vector<bool> takenLine(taken.size(), false);
  dataBoxes(map, taken, takenLine, layout ? &layout->points : nullptr);
  if (layout)
    for (std::size_t i = 0; i < taken.size(); ++i) {
      layout->obstacles.emplace_back(index, taken[i]);
      layout->obstacleIsLine.push_back(takenLine[i]);
    }
  if (legendInside) {
    taken.push_back(legendBox);
    if (layout) layout->legends.push_back({index, legendBox, legendClear});
  }
  auto obstacle = [&](const PageBox& b) {  // a label's leader line
    taken.push_back(b);
    if (layout) {
      layout->obstacles.emplace_back(index, b);
      layout->obstacleIsLine.push_back(true);
    }
  };

  for (std::size_t si = 0; si < p.series.size(); ++si) {
    const Series& s = p.series[si];
    const int colour = seriesColour[si];
    const std::vector<double> x = transformed(s.x, p.xLog), y = transformed(s.y, p.yLog);
    const int n = static_cast<int>(x.size());
    const bool bars = !s.lowerBounds && !s.yLow.empty() && s.yLow.size() == s.x.size() &&
                      s.yHigh.size() == s.x.size();
    if (bars) {
      const std::vector<double> lo = transformed(s.yLow, p.yLog), hi = transformed(s.yHigh, p.yLog);
      if (s.band) {
        std::vector<double> bx(x), by(hi);
        for (int i = n - 1; i >= 0; --i) {
          bx.push_back(x[static_cast<std::size_t>(i)]);
          by.push_back(lo[static_cast<std::size_t>(i)]);
        }
        const auto& c = kPalette[(colour - kFirstData) % kColours];
        plscol0a(14, c[0], c[1], c[2], 0.2);
        plcol0(14);
        plfill(static_cast<PLINT>(bx.size()), bx.data(), by.data());
      } else {
        plcol0(colour);
        plerry(n, x.data(), lo.data(), hi.data());
      }
    }
    plcol0(colour);
    plwidth(s.width);
    pllsty(s.dashed ? 2 : 1);
    if (s.line && n > 1) plline(n, x.data(), y.data());
    pllsty(1);
    if (s.marker != Marker::None) {
      plschr(0.0, 0.6 * p.textScale);
      plstring(n, x.data(), y.data(), markerGlyph(s.marker));
      plschr(0.0, 1.0 * p.textScale);
    }
    if (s.lowerBounds) {  // an arrow up from each point: the value lies above it (its box: dataBoxes)
      plwidth(1.5);
      for (int i = 0; i < n; ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        const double cx = map.px(x[k]), cy = map.py(y[k]), tip = cy - markerR - arrowPx;
        const double head = 0.45 * markerPx;
        const double sx[2] = {x[k], x[k]}, sy[2] = {y[k], map.wy(tip)};
        plline(2, sx, sy);
        const double hx[3] = {map.wx(cx - 0.6 * head), x[k], map.wx(cx + 0.6 * head)};
        const double hy[3] = {map.wy(tip + head), map.wy(tip), map.wy(tip + head)};
        plline(3, hx, hy);
      }
    }
  }
  for (const ReferenceLine& r : p.references) {
    const double yy = p.yLog ? std::log10(r.y) : r.y;
    const double xs[2] = {x0, x1}, ys[2] = {yy, yy};
    const int colour = kFirstData + r.colour % kColours;
    plcol0(colour);
    plwidth(1.5);
    pllsty(3);
    plline(2, xs, ys);
    pllsty(1);
  }
  // Point labels, after every point is known, each where it covers nothing placed before it.
  {
    const double labelScale = 0.55 * p.textScale;
    const double h = charHeightPx(labelScale, pxPerMm);
    plschr(0.0, 1.0 * p.textScale);
    PageBox inside = map.axes();
    const double margin = 0.5 * h;  // clear of the frame and its ticks
    inside = {inside.x0 + margin, inside.y0 + margin, inside.x1 - margin, inside.y1 - margin};
    for (std::size_t si = 0; si < p.series.size(); ++si) {
      const Series& s = p.series[si];
      if (s.pointLabels.size() != s.x.size()) continue;
      const std::vector<double> x = transformed(s.x, p.xLog), y = transformed(s.y, p.yLog);
      for (std::size_t k = 0; k < x.size(); ++k) {
        const std::string& text = s.pointLabels[k];
        if (text.empty()) continue;
        const double w = textWidthPx(text, labelScale, map);
        // the text's extent about its centre line, accents to descenders, and a superscript
        // (#u) or subscript (#d) 0.7 of a character beyond (measured on the drawn PNGs)
        const double above = (0.6 + (text.find("#u") != std::string::npos ? 0.7 : 0.0)) * h;
        const double below = (0.6 + (text.find("#d") != std::string::npos ? 0.7 : 0.0)) * h;
        const double cx = map.px(x[k]), cy = map.py(y[k]);
        const Placement at = placeLabel(cx, cy, markerR, w, above + below, inside, taken);
        plcol0(seriesColour[si]);
        plschr(0.0, labelScale);
        plptex(map.wx(at.box.x0), map.wy(at.box.y0 + above), 1.0, 0.0, 0.0, text.c_str());
        if (at.leader) {  // from the marker's edge to the label's nearest point
          const double lx = std::clamp(cx, at.box.x0, at.box.x1), ly = std::clamp(cy, at.box.y0, at.box.y1);
          const double len = std::hypot(lx - cx, ly - cy);
          if (len > markerR) {
            const double sx = cx + (lx - cx) * markerR / len, sy = cy + (ly - cy) * markerR / len;
            const double lxs[2] = {map.wx(sx), map.wx(lx)}, lys[2] = {map.wy(sy), map.wy(ly)};
            plwidth(0.8);
            plline(2, lxs, lys);
            const int steps = 1 + static_cast<int>(len / 4.0);
            for (int j = 0; j <= steps; ++j)
              obstacle(around(sx + (lx - sx) * j / steps, sy + (ly - sy) * j / steps, 1.5, 1.5));
          }
        }
        taken.push_back(at.box);
        if (layout) layout->labels.push_back({index, text, at.box, at.leader, at.clear});
      }
    }
    plschr(0.0, 1.0 * p.textScale);
  }
  if (p.legend && !texts.empty()) drawLegend(true, legendX0, legendTop);
  return 0.0;
}

}  // namespace

double textGrowth(int width, int height) {
  return std::sqrt(width * static_cast<double>(height) / (1200.0 * 800.0));
}

double legendBelowShare(int entries, int width, int height) {
  return (kBelowAxesPx + kLegendRowPx * entries + 16.0) * textGrowth(width, height) / height;
}

void gridLayout(Figure& fig, int rows, int cols) {
  const double scale = rows > 1 || cols > 1 ? 0.8 : 1.0;
  // Under each panel its tick labels and x label (a subscript included), above it its title:
  // at least their height on this page (text grows as textGrowth), else a row's x label runs
  // into the title of the row below and the last one off the page's foot.
  const double rh = 1.0 / rows, cw = 1.0 / cols;
  const double grow = textGrowth(fig.width, fig.height) * scale / 0.8;
  const double below = std::max(0.2 * rh, kGridBelowPx * grow / fig.height);
  const double above = std::max(0.12 * rh, kGridAbovePx * grow / fig.height);
  for (std::size_t k = 0; k < fig.panels.size(); ++k) {
    const int r = static_cast<int>(k) / cols, c = static_cast<int>(k) % cols;
    Panel& p = fig.panels[k];
    p.textScale = scale;
    p.left = c * cw + 0.15 * cw;
    p.right = (c + 1) * cw - 0.03 * cw;
    p.top = 1.0 - r * rh - above;
    p.bottom = 1.0 - (r + 1) * rh + below;
  }
}

sim::Status savePlot(const Figure& fig, const std::string& path, PlotLayout* layout) {
  const char* device = deviceFor(path);
  if (!device) return sim::Error{"plot '" + path + "': unknown extension (use .png, .svg or .pdf)"};
  if (fig.panels.empty()) return sim::Error{"plot '" + path + "': nothing to draw"};
  for (std::size_t i = 0; i < fig.panels.size(); ++i)
    if (sim::Status s = checkPanel(fig.panels[i], i); !s) return s;
  std::lock_guard<std::mutex> lock(gPlplotMutex);
  if (!deviceAvailable(device))
    return sim::Error{std::string("plot: the PLplot driver '") + device +
                      "' is missing (install plplot-driver-cairo)"};
  const std::string tmp = sim::temporaryPathFor(path);
  PLINT stream = 0;
  plmkstrm(&stream);
  plsdev(device);
  plsfnam(tmp.c_str());
  plspage(0.0, 0.0, fig.width, fig.height, 0, 0);
  plscmap0n(16);
  plscol0(0, 255, 255, 255);  // background
  plscol0(1, 20, 20, 20);     // ink
  for (int i = 0; i < kColours; ++i)
    plscol0(kFirstData + i, kPalette[i][0], kPalette[i][1], kPalette[i][2]);
  plscol0a(kInvisible, 0, 0, 0, 0.0);
  plsetopt("drvopt", "text_clipping=1");
  plinit();
  pladv(0);
  plfontld(1);
  // the panels as drawn: under the note's strip, when there is one (~56 px on top)
  const double keep = fig.note.empty() ? 1.0 : 1.0 - std::min(0.2, 56.0 / fig.height);
  std::vector<Panel> panels = fig.panels;
  for (Panel& p : panels) {
    p.bottom *= keep;
    p.top *= keep;
  }
  // the panels drawn after each one over its axes (an inset), their tick labels and titles
  // included (PLplot's text is ~25 px high on a 1200 × 800 page)
  auto axesOf = [&](const Panel& q) {
    return PageBox{q.left * fig.width, (1.0 - q.top) * fig.height, q.right * fig.width,
                   (1.0 - q.bottom) * fig.height};
  };
  std::vector<std::vector<PageBox>> covering(panels.size());
  std::vector<bool> covers(panels.size(), false);
  for (std::size_t k = 0; k < panels.size(); ++k)
    for (std::size_t j = k + 1; j < panels.size(); ++j) {
      const double t = 25.0 * panels[j].textScale * textGrowth(fig.width, fig.height);
      const PageBox a = axesOf(panels[j]);
      const PageBox around{a.x0 - 3.5 * t, a.y0 - 2.0 * t, a.x1 + 0.5 * t, a.y1 + 2.5 * t};
      if (around.overlaps(axesOf(panels[k]))) {
        covering[k].push_back(around);
        covers[j] = true;
      }
    }
  // A legend with no free place inside its axes goes right of them, and so do the legends of
  // every panel of its column (the same left and right edges, none with an inset or one), the
  // column narrowed by the widest of them (its x axes stay aligned); not when that would leave
  // the axes less than half their width.
  std::vector<double> need(panels.size(), 0.0);
  for (std::size_t k = 0; k < panels.size(); ++k)
    if (!covers[k] && covering[k].empty())
      need[k] = drawPanel(panels[k], k, fig.width, fig.height, covering[k], true, false, nullptr);
  std::vector<bool> outside(panels.size(), false);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    if (need[k] <= 0 || outside[k]) continue;
    std::vector<std::size_t> column;
    bool movable = true;
    double widest = 0;
    for (std::size_t j = 0; j < panels.size(); ++j)
      if (std::abs(panels[j].left - panels[k].left) < 1e-9 && std::abs(panels[j].right - panels[k].right) < 1e-9) {
        column.push_back(j);
        movable = movable && covering[j].empty() && !covers[j];
        widest = std::max(widest, std::abs(need[j]));
      }
    const double axesWidth = (panels[k].right - panels[k].left) * fig.width;
    if (!movable || widest > 0.5 * axesWidth) continue;
    const double right = panels[k].right - widest / fig.width;
    for (std::size_t j : column) {
      outside[j] = true;
      panels[j].right = right;
    }
  }
  for (std::size_t k = 0; k < panels.size(); ++k)
    drawPanel(panels[k], k, fig.width, fig.height, covering[k], false, outside[k], layout);
  if (!fig.note.empty()) {
    plvpor(0.0, 1.0, keep, 1.0);
    plwind(0.0, 1.0, 0.0, 1.0);
    plschr(0.0, 0.9);
    plcol0(1);
    plmtex("t", -1.4, 0.5, 0.5, fig.note.c_str());
  }
  plend1();
  std::error_code ec;
  if (std::filesystem::file_size(tmp, ec) == 0 || ec)
    return sim::Error{"plot: PLplot wrote nothing to '" + tmp + "'"};
  std::filesystem::rename(tmp, path, ec);
  if (ec) return sim::ioError("plot: cannot write '" + path + "': " + ec.message());
  return sim::okStatus();
}

}  // namespace rubble::render::plot
