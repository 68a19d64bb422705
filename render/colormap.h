#pragma once
// Colormaps: tables of sRGB stops read from assets/colormaps/NAME.txt (format in
// docs/RENDERING.md), sampled by linear interpolation between stops. The default, "redblue",
// is Moreland's perceptual diverging map, red for small grains and blue for large (paper Fig. 2).

#include <string>
#include <vector>

#include "render/color.h"
#include "sim/result.h"

namespace rubble::render {

/// Default colormap name.
inline constexpr const char* kDefaultColormap = "redblue";

/// How a map's range is laid over grain radii (render/scene_builder.h, radiusScale).
enum class ColormapKind {
  Sequential,  ///< one ramp: the radius range maps onto [0, 1]
  Diverging,   ///< two hues: the middle (t = 0.5) sits in the gap between the populations
};

class Colormap {
 public:
  /// One stop: position t in [0, 1] and its colour.
  struct Stop {
    double t = 0.0;
    Color color;
  };

  /// Parses a table ("kind diverging|sequential" and lines "t r g b"); errors name source:line.
  static sim::Result<Colormap> parse(const std::string& text, const std::string& source);
  /// Loads NAME from assetDir/colormaps/NAME.txt, or a file if `nameOrPath` contains a '/'.
  static sim::Result<Colormap> load(const std::string& nameOrPath, const std::string& assetDir);
  /// Names of the tables in assetDir/colormaps, sorted.
  static std::vector<std::string> available(const std::string& assetDir);

  /// Colour at t (clamped to [0, 1]), linear between the two surrounding stops.
  Color sample(double t) const;
  /// Name (file stem) of the map.
  const std::string& name() const { return name_; }
  ColormapKind kind() const { return kind_; }
  const std::vector<Stop>& stops() const { return stops_; }

 private:
  std::string name_;
  ColormapKind kind_ = ColormapKind::Sequential;
  std::vector<Stop> stops_;
};

/// Maps a grain radius (or another per-grain value) onto a colormap position:
/// t = (R - lo) / (hi - lo), clamped. A diverging map's range may reach past the data (so that
/// its middle sits in the gap between the populations); `shownLo`/`shownHi` then say which part
/// the colour bar shows, so the bar spans the radii that exist and no more.
struct ColorScale {
  double lo = 0.4;          ///< radius at t = 0 [m]; the paper's smallest grain 0.4
  double hi = 1.2;          ///< radius at t = 1 [m]; the paper's largest grain 1.2
  double shownLo = -1e300;  ///< lowest value on the colour bar (clamped to lo); the data's minimum
  double shownHi = 1e300;   ///< highest value on the colour bar (clamped to hi); the data's maximum
  /// Position in [0, 1] of radius r.
  double unit(double r) const;
  /// The colour bar's range: [max(lo, shownLo), min(hi, shownHi)].
  double barLo() const;
  double barHi() const;
};

}  // namespace rubble::render
