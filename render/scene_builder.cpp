#include "render/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rubble::render {
namespace {

int overlaySize(const Rect& panel) {
  return std::max(10, static_cast<int>(std::lround(0.032 * panel.h)));
}

std::string formatNumber(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

float PanelMapping::px(double x) const {
  return static_cast<float>(rect.x + 0.5 * rect.w + (x - view.cx) * scale());
}

float PanelMapping::py(double y) const {
  return static_cast<float>(rect.y + 0.5 * rect.h - (y - view.cy) * scale());
}

View fitView(const std::vector<sim::PileFrame>& panels, double margin) {
  double extent = 0.0;
  for (const sim::PileFrame& p : panels) {
    const sim::Snapshot& s = *p.frame;
    for (std::size_t i = 0; i < s.size(); ++i)
      extent = std::max(extent, std::max(std::abs(s.x[i]), std::abs(s.y[i])) + p.model->radius[i]);
  }
  View v;
  v.halfWidth = extent > 0.0 ? extent * (1.0 + margin) : 1.0;
  return v;
}

ColorScale radiusScale(ColormapKind kind, const std::vector<const sim::PileModel*>& models) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = kInf, hi = -kInf, maxSmall = -kInf, minLarge = kInf;
  for (const sim::PileModel* m : models)
    for (std::size_t i = 0; i < m->size(); ++i) {
      const double r = m->radius[i];
      lo = std::min(lo, r);
      hi = std::max(hi, r);
      if (m->large[i])
        minLarge = std::min(minLarge, r);
      else
        maxSmall = std::max(maxSmall, r);
    }
  if (!(hi >= lo)) return {};
  if (hi == lo) return {lo * 0.5, hi * 1.5, lo * 0.5, hi * 1.5};
  if (kind == ColormapKind::Sequential || !std::isfinite(maxSmall) || !std::isfinite(minLarge))
    return {lo, hi};
  const double mid = 0.5 * (maxSmall + minLarge);
  const double half = std::max(mid - lo, hi - mid);
  return {mid - half, mid + half, lo, hi};
}

void addGrains(DrawList& list, const sim::PileFrame& p, const PanelMapping& map,
               const Colormap& colormap, const ColorScale& scale, const PanelStyle& style,
               const std::vector<double>* values) {
  const sim::Snapshot& s = *p.frame;
  const std::vector<double>& radius = p.model->radius;
  const bool fade = style.chains && s.hasContacts;
  const float k = static_cast<float>(map.scale());
  list.disks.reserve(list.disks.size() + s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    DiskItem d;
    d.x = map.px(s.x[i]);
    d.y = map.py(s.y[i]);
    d.r = static_cast<float>(radius[i]) * k;
    d.fill = colormap.sample(scale.unit(values ? (*values)[i] : radius[i]));
    if (fade) d.fill = mix(d.fill, list.background, style.chainFade);
    d.mark = style.marks;
    d.markAngle = -static_cast<float>(s.angle[i]);  // world counter-clockwise, image y down
    list.disks.push_back(d);
  }
}

void addForceChains(DrawList& list, const sim::PileFrame& p, const PanelMapping& map,
                    const PanelStyle& style) {
  const sim::Snapshot& s = *p.frame;
  if (!style.chains || !s.hasContacts || s.contacts.empty()) return;
  double sum = 0.0;
  std::size_t pushing = 0;
  for (const auto& c : s.contacts)
    if (c.fn > 0.0) {
      sum += c.fn;
      ++pushing;
    }
  if (pushing == 0) return;
  const double mean = sum / static_cast<double>(pushing);
  double rSmall = std::numeric_limits<double>::infinity();
  for (double r : p.model->radius) rSmall = std::min(rSmall, r);
  const double unitPx = rSmall * map.scale();
  for (const auto& c : s.contacts) {
    if (c.fn <= 0.0) continue;
    const double w = style.chainWidth * unitPx * c.fn / mean;
    LineItem line;
    line.x0 = map.px(s.x[c.i]);
    line.y0 = map.py(s.y[c.i]);
    line.x1 = map.px(s.x[c.j]);
    line.y1 = map.py(s.y[c.j]);
    line.halfWidth = static_cast<float>(std::clamp(w, 0.3, 0.8 * unitPx));
    line.color = style.chainColor;
    list.lines.push_back(line);
  }
}

std::string quakeLabel(const sim::Snapshot& s) { return "quake " + std::to_string(s.quake); }

std::string timeLabel(const sim::Snapshot& s) {
  return formatNumber(s.periodEnd ? "t = %.1f s" : "t = %.2f s", s.time);
}

std::string psiLabel(const sim::Snapshot& s) { return formatNumber("Ψ = %.3f", s.bigPsi); }

std::string sourceLabel(const sim::PileModel& m) { return m.scene + " · " + m.backend; }

std::string panelLetter(int index) {
  std::string letters;
  for (int k = index; k >= 0; k = k / 26 - 1) letters.insert(letters.begin(), char('a' + k % 26));
  return "(" + letters + ")";
}

void addOverlays(DrawList& list, const sim::PileFrame& p, const Rect& panel,
                 const std::string& label, const PanelStyle& style) {
  const sim::Snapshot& s = *p.frame;
  const int size = overlaySize(panel);
  const float pad = 0.4f * static_cast<float>(size);
  const float left = panel.x + pad, right = panel.x + panel.w - pad;
  const float top = panel.y + pad, bottom = panel.y + panel.h - pad;
  if (!label.empty())
    list.texts.push_back({label, left, top, static_cast<int>(std::lround(1.4 * size)), true,
                          style.text, TextAnchor::TopLeft});
  if (!style.overlays) return;
  const float line = 1.25f * static_cast<float>(size);
  list.texts.push_back({quakeLabel(s), right, top, size, false, style.text, TextAnchor::TopRight});
  list.texts.push_back(
      {timeLabel(s), right, top + line, size, false, style.text, TextAnchor::TopRight});
  if (p.shaking())
    list.texts.push_back({"shaking", right, top + 2 * line, size, true,
                          Color{0.7f, 0.1f, 0.1f, 1.0f}, TextAnchor::TopRight});
  list.texts.push_back(
      {sourceLabel(*p.model), left, bottom, size, false, style.text, TextAnchor::BottomLeft});
  list.texts.push_back(
      {psiLabel(s), right, bottom, size, false, style.text, TextAnchor::BottomRight});
}

std::vector<double> colorBarTicks(double lo, double hi) {
  std::vector<double> ticks;
  if (!(hi > lo)) return ticks;
  const double decade = std::pow(10.0, std::floor(std::log10(hi - lo)));
  for (double m : {0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 2.5, 5.0, 10.0}) {
    const double step = m * decade;
    // Ends within 2 % of a step still get their tick: radii stored as float32 put the paper's
    // range at [0.2003, 1.1998], and its ticks belong at 0.2 and 1.2.
    const double first = std::ceil(lo / step - 0.02) * step;
    const int count = static_cast<int>(std::floor((hi - first) / step + 0.02)) + 1;
    if (count > 7) continue;
    for (int k = 0; k < count; ++k) ticks.push_back(first + k * step);
    return ticks;
  }
  return ticks;
}

namespace {

// The title above a colour bar whose top is `top`, one text per line, the last line nearest the
// bar: the strip is narrow, and "speed [m/s]" over "mean over 0.25 s" fits where one line would
// be cut off.
void addBarTitle(DrawList& list, const std::string& title, float x, float top, int size,
                 Color color) {
  std::vector<std::string> lines;
  for (std::size_t start = 0;;) {
    const std::size_t end = title.find('\n', start);
    lines.push_back(title.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  const float lineHeight = 1.2f * static_cast<float>(size);
  for (std::size_t k = 0; k < lines.size(); ++k)
    list.texts.push_back({lines[k], x,
                          top - 0.8f * static_cast<float>(size) -
                              static_cast<float>(lines.size() - 1 - k) * lineHeight,
                          size, false, color, TextAnchor::BottomLeft});
}

// A rectangle's one-pixel frame just outside [x0, x1] × [y0, y1].
void addFrame(DrawList& list, float x0, float y0, float x1, float y1, Color color) {
  list.addRect(x0 - 1, y0 - 1, x1 + 1, y0, color);
  list.addRect(x0 - 1, y1, x1 + 1, y1 + 1, color);
  list.addRect(x0 - 1, y0, x0, y1, color);
  list.addRect(x1, y0, x1 + 1, y1, color);
}

}  // namespace

void addColorBar(DrawList& list, const Rect& strip, const Colormap& colormap,
                 const ColorScale& scale, const PanelStyle& style, const std::string& title,
                 const std::vector<ColorBarSwatch>& swatches) {
  if (strip.w <= 0 || strip.h <= 0) return;
  const int size = std::max(10, static_cast<int>(std::lround(0.2 * strip.w)));
  const float barX0 = std::round(strip.x + 0.12f * strip.w);
  const float barX1 = barX0 + std::max(8.0f, std::round(0.2f * strip.w));
  const float top = std::round(strip.y + 0.15f * strip.h);
  const float bottom = std::round(strip.y + 0.85f * strip.h);
  const Color frame = style.text;
  if (!swatches.empty()) {
    // Squares of the bar's width, a third of one apart, from the top down (shrunk if the strip
    // cannot hold them all).
    const float gap = std::round((barX1 - barX0) / 3.0f);
    const auto n = static_cast<float>(swatches.size());
    const float side =
        std::max(1.0f, std::min(barX1 - barX0, std::floor((bottom - top - (n - 1) * gap) / n)));
    float y = top;
    for (const ColorBarSwatch& sw : swatches) {
      list.addRect(barX0, y, barX0 + side, y + side, colormap.sample(scale.unit(sw.value)));
      addFrame(list, barX0, y, barX0 + side, y + side, frame);
      list.texts.push_back({sw.label, barX0 + side + 0.4f * (barX1 - barX0), y + 0.5f * side,
                            size, false, frame, TextAnchor::MiddleLeft});
      y += side + gap;
    }
    addBarTitle(list, title, barX0, top, size, frame);
    return;
  }
  // The bar shows [barLo, barHi] of the scale, t0 .. t1 of the map, upwards from the bottom: one
  // gradient per interval between stops (the colormap's own linear interpolation, clipped at t0
  // and t1), drawn in a few dozen quads rather than one rectangle per pixel row.
  const float xMid = 0.5f * (barX0 + barX1), half = 0.5f * (barX1 - barX0);
  const double vLo = scale.barLo(), vHi = scale.barHi();
  const double t0 = scale.unit(vLo), t1 = scale.unit(vHi);
  const auto yOf = [&](double t) {
    return t1 > t0 ? bottom - static_cast<float>((t - t0) / (t1 - t0)) * (bottom - top) : bottom;
  };
  std::vector<double> ts{t0};
  for (const auto& stop : colormap.stops())
    if (stop.t > t0 && stop.t < t1) ts.push_back(stop.t);
  ts.push_back(t1);
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    LineItem g;
    g.x0 = g.x1 = xMid;
    g.y0 = yOf(ts[k]);
    g.y1 = yOf(ts[k + 1]);
    g.halfWidth = half;
    g.color = colormap.sample(ts[k]);
    g.gradient = true;
    g.endColor = colormap.sample(ts[k + 1]);
    list.lines.push_back(g);
  }
  addFrame(list, barX0, top, barX1, bottom, frame);
  const std::vector<double> ticks = colorBarTicks(vLo, vHi);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  // As many decimals as the step needs: 0.2 → "%.1f", 0.025 → "%.3f".
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
  const std::string format = "%." + std::to_string(decimals) + "f";
  for (double v : ticks) {
    const float y = std::round(yOf(scale.unit(v)));
    list.addRect(barX1, y - 0.5f, barX1 + 0.25f * (barX1 - barX0), y + 0.5f, frame);
    list.texts.push_back({formatNumber(format.c_str(), v), barX1 + 0.4f * (barX1 - barX0), y, size,
                          false, frame, TextAnchor::MiddleLeft});
  }
  addBarTitle(list, title, barX0, top, size, frame);
}

}  // namespace rubble::render
