#include "render/plot/plot.h"
#include "sim/io/atomic_file.h"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <mutex>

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
  const double pad = 0.05 * (r.hi - r.lo);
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

void drawPanel(const Panel& p, std::size_t index, int pageWidth, int pageHeight, PlotLayout* layout) {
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
    const double share = (arrowPx + markerR) / axesPx;
    const bool fixedTop = !std::isnan(fixedLimit(p.yMax, p.yLog));
    for (const Series& s : p.series)
      if (s.lowerBounds && !fixedTop && share < 0.5)
        for (double v : s.y) {
          const double y = p.yLog ? std::log10(v) : v;
          if (std::isfinite(y) && y + share * (y1 - y0) > y1) y1 = (y - share * y0) / (1.0 - share);
        }
    if (p.yLog && !fixedTop) y1 = std::ceil(y1 - 1e-9);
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

  // The legend's entries first: its box (measured with an invisible legend) is a place the point
  // labels keep clear of.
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
  std::vector<PageBox> taken;  // what the point labels keep clear of
  auto obstacle = [&](const PageBox& b) {
    taken.push_back(b);
    if (layout) layout->obstacles.emplace_back(index, b);
  };
  const bool legendInside = p.legend && !texts.empty() && !p.legendBelow;
  auto drawLegend = [&](bool visible) {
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
    int position = PL_POSITION_INSIDE | PL_POSITION_TOP |
                   (p.legendTopLeft ? PL_POSITION_LEFT : PL_POSITION_RIGHT);
    double xOffset = 0.02, yOffset = 0.02, textScale = 0.8 * p.textScale;
    if (p.legendBelow) {  // the strip under the axes, from below the x label to the page's foot
      plvpor(p.left, p.right, 0.0, p.bottom);
      plwind(0.0, 1.0, 0.0, 1.0);
      position = PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_LEFT;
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
    // its box on the page (inside the axes, from the top corner by the offsets)
    const double bx0 = p.legendTopLeft ? xOffset : 1.0 - xOffset - w;
    const double by1 = 1.0 - yOffset;
    return PageBox{(p.left + bx0 * (p.right - p.left)) * pageWidth,
                   (1.0 - (p.bottom + by1 * (p.top - p.bottom))) * pageHeight,
                   (p.left + (bx0 + w) * (p.right - p.left)) * pageWidth,
                   (1.0 - (p.bottom + (by1 - h) * (p.top - p.bottom))) * pageHeight};
  };
  if (legendInside) obstacle(drawLegend(false));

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
        for (int i = 0; i < n; ++i) {
          const std::size_t k = static_cast<std::size_t>(i);
          obstacle({map.px(x[k]) - markerR, map.py(hi[k]), map.px(x[k]) + markerR, map.py(lo[k])});
        }
      }
    }
    plcol0(colour);
    plwidth(s.width);
    pllsty(s.dashed ? 2 : 1);
    if (s.line && n > 1) {
      plline(n, x.data(), y.data());
      for (int i = 0; i + 1 < n; ++i) {  // the line as boxes every few pixels along it
        const std::size_t k = static_cast<std::size_t>(i);
        const double ax = map.px(x[k]), ay = map.py(y[k]), bx = map.px(x[k + 1]), by = map.py(y[k + 1]);
        const int steps = 1 + static_cast<int>(std::hypot(bx - ax, by - ay) / 4.0);
        for (int j = 0; j <= steps; ++j)
          obstacle(around(ax + (bx - ax) * j / steps, ay + (by - ay) * j / steps, 2.0, 2.0));
      }
    }
    pllsty(1);
    if (s.marker != Marker::None) {
      plschr(0.0, 0.6 * p.textScale);
      plstring(n, x.data(), y.data(), markerGlyph(s.marker));
      plschr(0.0, 1.0 * p.textScale);
      for (int i = 0; i < n; ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        obstacle(around(map.px(x[k]), map.py(y[k]), markerR, markerR));
        if (layout) layout->points.push_back({index, si, k, map.px(x[k]), map.py(y[k])});
      }
    }
    if (s.lowerBounds) {  // an arrow up from each point: the value lies above it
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
        obstacle({cx - 0.6 * head, tip, cx + 0.6 * head, cy});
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
    obstacle({map.axes().x0, map.py(yy) - 1.5, map.axes().x1, map.py(yy) + 1.5});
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
  if (p.legend && !texts.empty()) drawLegend(true);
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
  if (fig.note.empty()) {
    for (std::size_t k = 0; k < fig.panels.size(); ++k)
      drawPanel(fig.panels[k], k, fig.width, fig.height, layout);
  } else {  // a strip of ~56 px on top for the note; every panel's box scaled into the rest
    const double keep = 1.0 - std::min(0.2, 56.0 / fig.height);
    for (std::size_t k = 0; k < fig.panels.size(); ++k) {
      Panel p = fig.panels[k];
      p.bottom *= keep;
      p.top *= keep;
      drawPanel(p, k, fig.width, fig.height, layout);
    }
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
