#include "render/grain_values.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace rubble::render {
namespace {

struct ModeName {
  ColorBy mode;
  const char* name;
};
constexpr ModeName kModes[] = {{ColorBy::Size, "size"},
                               {ColorBy::Speed, "speed"},
                               {ColorBy::Spin, "spin"},
                               {ColorBy::Displacement, "displacement"},
                               {ColorBy::Population, "population"}};

std::string seconds(double dt) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g s", dt);
  return buf;
}

}  // namespace

std::optional<ColorBy> parseColorBy(const std::string& name) {
  for (const ModeName& m : kModes)
    if (name == m.name) return m.mode;
  return std::nullopt;
}

const char* colorByName(ColorBy mode) {
  for (const ModeName& m : kModes)
    if (m.mode == mode) return m.name;
  return "size";
}

std::vector<double> displacementBetween(const sim::Snapshot& a, const sim::Snapshot& b) {
  std::vector<double> d(b.size(), 0.0);
  for (std::size_t i = 0; i < b.size() && i < a.size(); ++i)
    d[i] = std::hypot(b.x[i] - a.x[i], b.y[i] - a.y[i]);
  return d;
}

std::vector<double> speedBetween(const sim::Snapshot& a, const sim::Snapshot& b) {
  std::vector<double> v = displacementBetween(a, b);
  const double dt = b.time - a.time;
  for (double& x : v) x = dt != 0.0 ? x / std::abs(dt) : 0.0;
  return v;
}

std::vector<double> spinBetween(const sim::Snapshot& a, const sim::Snapshot& b) {
  std::vector<double> w(b.size(), 0.0);
  const double dt = b.time - a.time;
  if (dt == 0.0) return w;
  constexpr double kTurn = 2.0 * std::numbers::pi;
  for (std::size_t i = 0; i < b.size() && i < a.size(); ++i) {
    double d = std::remainder(b.angle[i] - a.angle[i], kTurn);  // in [−π, π]
    if (d == -std::numbers::pi) d = std::numbers::pi;
    w[i] = d / dt;
  }
  return w;
}

double roundUp(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * decade >= v * (1.0 - 1e-12)) return m * decade;
  return 10.0 * decade;
}

sim::Result<GrainValues> grainValues(ColorBy mode, const std::vector<ValueInputs>& panels) {
  GrainValues out;
  if (mode == ColorBy::Size) return sim::Error{"colour by size uses the radius scale"};
  std::vector<double>
      magnitudes;  // of every finite value: the scale's top is their 99th percentile
  bool exact = true;
  double interval = 0.0;
  for (const ValueInputs& p : panels) {
    std::vector<double> v;
    switch (mode) {
      case ColorBy::Population:
        v.assign(p.model->large.begin(), p.model->large.end());
        break;
      case ColorBy::Speed:
      case ColorBy::Spin: {
        const std::vector<double>* given = mode == ColorBy::Speed ? p.speed : p.spin;
        if (given) {
          v = *given;
        } else if (p.before) {
          v = mode == ColorBy::Speed ? speedBetween(*p.before, *p.now)
                                     : spinBetween(*p.before, *p.now);
          exact = false;
          interval = std::max(interval, std::abs(p.now->time - p.before->time));
        } else {
          return sim::Error{std::string("colour by ") + colorByName(mode) +
                            " needs two recorded frames or a live world; this run has one frame"};
        }
        break;
      }
      case ColorBy::Displacement:
        if (!p.reference) return sim::Error{"colour by displacement needs a reference frame"};
        v = displacementBetween(*p.reference, *p.now);
        break;
      case ColorBy::Size:
        break;
    }
    for (double x : v)
      if (std::isfinite(x)) magnitudes.push_back(std::abs(x));
    out.perPanel.push_back(std::move(v));
  }
  // A few grains flung off by a quake would otherwise set the scale and leave the rest of the pile
  // in one colour: the top is the 99th percentile of the magnitudes, rounded up; faster grains
  // take the end colour.
  double top = 1.0;
  if (!magnitudes.empty()) {
    const std::size_t k = (magnitudes.size() * 99) / 100;
    std::nth_element(magnitudes.begin(), magnitudes.begin() + static_cast<std::ptrdiff_t>(k),
                     magnitudes.end());
    top = roundUp(magnitudes[std::min(k, magnitudes.size() - 1)]);
  }
  switch (mode) {
    case ColorBy::Population:
      out.scale = {0.0, 1.0};
      out.title = "population";
      out.swatches = {{1.0, "large"}, {0.0, "small"}};
      break;
    case ColorBy::Speed:
      out.scale = {0.0, top};
      out.title = exact ? "speed\n[m/s]" : "speed\n[m/s]\nover\n" + seconds(interval);
      break;
    case ColorBy::Spin:
      out.scale = {-top, top};
      out.title = exact ? "spin\n[rad/s]" : "spin\n[rad/s]\nover\n" + seconds(interval);
      break;
    case ColorBy::Displacement:
      out.scale = {0.0, top};
      out.title = "moved\n[m] from\n" + (panels.empty() ? std::string() : panels[0].referenceName);
      break;
    case ColorBy::Size:
      break;
  }
  return out;
}

}  // namespace rubble::render
