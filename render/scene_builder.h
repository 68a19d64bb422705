#pragma once
// Scene building, GL-free: a snapshot of the pile becomes disks, force-chain segments and text
// in one panel of a draw list; the colour bar goes in its strip. Tested without a context.

#include <string>
#include <vector>

#include "render/colormap.h"
#include "render/draw_list.h"
#include "render/figure_layout.h"
#include "sim/snapshot.h"

namespace rubble::render {

/// The square window on the world a panel shows.
struct View {
  double cx = 0.0, cy = 0.0;  ///< centre [m]; the pile's centre O is (0, 0)
  double halfWidth = 25.0;    ///< half the side [m]; ~24 for the paper's pile after collapse
};

/// What a panel shows and how.
struct PanelStyle {
  bool marks = false;                     ///< orientation mark on every grain
  bool chains = false;                    ///< contact-force chains (when the snapshot has contacts)
  bool overlays = true;                   ///< quake, time, Ψ, scene and backend in the corners
  Color text{0.12f, 0.12f, 0.12f, 1.0f};  ///< overlay text colour
  Color chainColor{0.06f, 0.06f, 0.06f, 0.9f};  ///< force-chain colour
  float chainFade = 0.55f;   ///< with chains, grains are mixed this far towards the background
  float chainWidth = 0.22f;  ///< chain half-width at the mean normal force, in small-grain radii
};

/// World-to-pixel mapping of one panel (world y up, image y down).
struct PanelMapping {
  Rect rect;  ///< the panel [px]
  View view;  ///< the window on the world
  /// Pixels per metre.
  double scale() const { return rect.w / (2.0 * view.halfWidth); }
  /// Image x of world x [px].
  float px(double x) const;
  /// Image y of world y [px].
  float py(double y) const;
};

/// A view holding every grain of every panel, with `margin` (fraction of the half-width).
View fitView(const std::vector<sim::PileFrame>& panels, double margin = 0.04);
/// Radius range of the colour scale. Sequential: [min R, max R]. Diverging: centred on the gap
/// between the populations (max small R + min large R) / 2, so small grains take one hue and
/// large the other, half-width reaching the farthest radius; [0.2, 1.2] for the paper, of which
/// the colour bar shows the radii that exist, [0.4, 1.2] (shownLo, shownHi).
ColorScale radiusScale(ColormapKind kind, const std::vector<const sim::PileModel*>& models);

/// One category of a categorical colour bar: the colour of `value` on the scale, and its name.
struct ColorBarSwatch {
  double value = 0.0;  ///< e.g. 1 for the large population
  std::string label;   ///< e.g. "large"
};

/// Per-grain values that colour the grains instead of their radius (speed, rotation rate,
/// displacement, population: the viewer's colour modes, render/grain_values.h).
struct GrainValues {
  std::vector<std::vector<double>> perPanel;  ///< one value per grain, for each panel in order
  ColorScale scale;                           ///< value range laid over the colormap
  std::string title;                          ///< colour-bar title; '\n' between lines
  /// Categories (the population: large, small): the colour bar shows one swatch each instead
  /// of a continuous gradient with ticks. Empty for a continuous quantity.
  std::vector<ColorBarSwatch> swatches;
};

/// Grains of a frame as disks; fill = colormap(scale.unit(R)), or of `values` (one per grain)
/// when given; faded when chains are drawn.
void addGrains(DrawList& list, const sim::PileFrame& frame, const PanelMapping& map,
               const Colormap& colormap, const ColorScale& scale, const PanelStyle& style,
               const std::vector<double>* values = nullptr);
/// Contact-force chains: one segment between the centres of each pair with f_n > 0, half-width
/// proportional to f_n / mean f_n; nothing when the snapshot holds no contacts.
void addForceChains(DrawList& list, const sim::PileFrame& frame, const PanelMapping& map,
                    const PanelStyle& style);
/// Corner texts: `label` (bold, top left), quake and time (top right), scene and backend
/// (bottom left), Ψ (bottom right). Only the label when style.overlays is off.
void addOverlays(DrawList& list, const sim::PileFrame& frame, const Rect& panel,
                 const std::string& label, const PanelStyle& style);
/// A vertical colour bar in `strip` over the scale's shown range (barLo at the bottom), with
/// ticks and a title ('\n' separates its lines). With `swatches`, a categorical bar instead:
/// one framed square per category from the top down, filled with colormap(scale.unit(value))
/// (the colour addGrains gives a grain of that value) and labelled to its right; no gradient,
/// no ticks.
void addColorBar(DrawList& list, const Rect& strip, const Colormap& colormap,
                 const ColorScale& scale, const PanelStyle& style,
                 const std::string& title = "radius",
                 const std::vector<ColorBarSwatch>& swatches = {});

/// The overlay lines, for tests and captions: "quake 500", "t = 6262.5 s", "Ψ = 0.418",
/// "reference · soft".
std::string quakeLabel(const sim::Snapshot& s);
std::string timeLabel(const sim::Snapshot& s);
std::string psiLabel(const sim::Snapshot& s);
std::string sourceLabel(const sim::PileModel& m);
/// Panel letter "(a)", "(b)", … for index 0, 1, ….
std::string panelLetter(int index);
/// Tick values for [lo, hi]: multiples of a 1-2-2.5-5 step giving 3 to 7 ticks.
std::vector<double> colorBarTicks(double lo, double hi);

}  // namespace rubble::render
