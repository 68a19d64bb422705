#include "render/colormap.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "sim/io/atomic_file.h"
#include "sim/io/path_status.h"

namespace rubble::render {

sim::Result<Colormap> Colormap::parse(const std::string& text, const std::string& source) {
  Colormap map;
  map.name_ = std::filesystem::path(source).stem().string();
  std::istringstream in(text);
  std::string line;
  bool haveKind = false;
  for (int number = 1; std::getline(in, line); ++number) {
    auto bad = [&](const std::string& why) {
      return sim::Error{"colormap " + source + ":" + std::to_string(number) + ": " + why};
    };
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;
    if (first == "kind") {
      std::string kind;
      words >> kind;
      if (kind == "diverging")
        map.kind_ = ColormapKind::Diverging;
      else if (kind == "sequential")
        map.kind_ = ColormapKind::Sequential;
      else
        return bad("kind '" + kind + "': expected diverging or sequential");
      haveKind = true;
      continue;
    }
    Stop stop;
    std::istringstream all(line);
    std::string extra;
    if (!(all >> stop.t >> stop.color.r >> stop.color.g >> stop.color.b) || (all >> extra))
      return bad("expected 'kind ...' or four numbers 't r g b', got '" + line + "'");
    for (float c : {stop.color.r, stop.color.g, stop.color.b})
      if (!(c >= 0.0f && c <= 1.0f))
        return bad("colour component " + std::to_string(c) + " out of range [0, 1]");
    if (!(stop.t >= 0.0 && stop.t <= 1.0) || (!map.stops_.empty() && stop.t <= map.stops_.back().t))
      return bad("position t = " + std::to_string(stop.t) +
                 " must lie in [0, 1] and increase from line to line");
    map.stops_.push_back(stop);
  }
  if (!haveKind) return sim::Error{"colormap " + source + ": no 'kind diverging|sequential' line"};
  if (map.stops_.size() < 2 || map.stops_.front().t != 0.0 || map.stops_.back().t != 1.0)
    return sim::Error{"colormap " + source +
                      ": needs at least two stops, the first at t = 0 "
                      "and the last at t = 1"};
  return map;
}

std::vector<std::string> Colormap::available(const std::string& assetDir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(assetDir + "/colormaps", ec))
    if (e.path().extension() == ".txt") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

sim::Result<Colormap> Colormap::load(const std::string& nameOrPath, const std::string& assetDir) {
  const bool isPath = nameOrPath.find('/') != std::string::npos;
  const std::string path = isPath ? nameOrPath : assetDir + "/colormaps/" + nameOrPath + ".txt";
  auto kind = sim::pathKind(path);
  if (!kind) return sim::Error{"colormap '" + nameOrPath + "': " + kind.error().message};
  if (*kind == sim::PathKind::Missing) {
    std::string known;
    for (const auto& n : available(assetDir)) known += (known.empty() ? "" : ", ") + n;
    return sim::Error{
        "colormap '" + nameOrPath + "' not found (looked for " + path + "); " +
        (known.empty() ? "no colormaps in " + assetDir + "/colormaps" : "available: " + known)};
  }
  auto text = sim::readFile(path);
  if (!text) return text.error();
  return parse(*text, path);
}

Color Colormap::sample(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  auto hi = std::upper_bound(stops_.begin(), stops_.end(), t,
                             [](double v, const Stop& s) { return v < s.t; });
  if (hi == stops_.end()) return stops_.back().color;
  const Stop& b = *hi;
  const Stop& a = *(hi - 1);
  return mix(a.color, b.color, static_cast<float>((t - a.t) / (b.t - a.t)));
}

double ColorScale::unit(double r) const {
  if (!(hi > lo)) return 0.5;
  return std::clamp((r - lo) / (hi - lo), 0.0, 1.0);
}

double ColorScale::barLo() const { return shownLo < hi ? std::max(lo, shownLo) : lo; }

double ColorScale::barHi() const { return shownHi > barLo() ? std::min(hi, shownHi) : hi; }

}  // namespace rubble::render
