#pragma once
// What the renderer draws, GL-free: disks, line segments (rectangles are thick segments) and
// text items, all in image pixels with y down and (0, 0) the top-left corner of the image.
// Scene building (render/scene_builder.h) fills one; render/renderer.h draws it.

#include <string>
#include <vector>

#include "render/color.h"

namespace rubble::render {

/// One grain. A pixel whose centre lies at distance d from (x, y) gets coverage
/// clamp(r - d + 0.5, 0, 1): a one-pixel anti-aliased edge.
struct DiskItem {
  float x = 0, y = 0;   ///< centre [px]
  float r = 0;          ///< radius [px]; e.g. 12 for a small grain in a 1024 px panel
  Color fill;           ///< interior colour (from the colormap)
  float markAngle = 0;  ///< orientation mark direction [rad], on screen: 0 = +x, π/2 = down
  bool mark = false;    ///< draw the orientation mark
};

/// How every disk of a list is drawn.
struct DiskStyle {
  float outlineWidth = 0.0f;   ///< dark rim [px]; 0 for none; ~1 px separates touching grains
  float outlineShade = 0.55f;  ///< rim colour = fill scaled by this
  float markLength = 0.85f;    ///< orientation mark from the centre to this fraction of r
  float markWidth = 0.16f;     ///< mark width as a fraction of r (at least 1 px)
  float markShade = 0.25f;     ///< mark colour = fill scaled by this
};

/// A straight segment with butt ends; coverage is anti-aliased across and along it. A gradient
/// segment goes linearly from `color` at (x0, y0) to `endColor` at (x1, y1) and, so that
/// abutting gradients leave no seam, covers exactly the pixels whose centres lie along it
/// (half-open: from the start up to, not including, the end), without anti-aliasing its ends.
struct LineItem {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< end points [px]
  float halfWidth = 0.5f;                ///< half the thickness [px]
  Color color;
  bool gradient = false;  ///< colour runs from `color` to `endColor`
  Color endColor;         ///< colour at (x1, y1) of a gradient
};

/// Where a text item's (x, y) sits on the string.
enum class TextAnchor {
  TopLeft,
  TopRight,
  BottomLeft,
  BottomRight,
  Centre,
  MiddleLeft,
};

/// A line of text.
struct TextItem {
  std::string text;    ///< UTF-8
  float x = 0, y = 0;  ///< anchor point [px]
  int size = 16;       ///< font size [px]
  bool bold = false;
  Color color;
  TextAnchor anchor = TextAnchor::TopLeft;
};

/// A rectangle that clips the disks and lines listed before `disksEnd` and `linesEnd` (and after
/// the previous region's ends): the grains of a zoomed panel stay inside it. Items after the
/// last region are not clipped.
struct ClipRegion {
  float x = 0, y = 0, w = 0, h = 0;  ///< the rectangle [px]
  std::size_t disksEnd = 0;          ///< one past the last disk it clips
  std::size_t linesEnd = 0;          ///< one past the last line it clips
};

/// Everything drawn in one image, in drawing order: background, disks, lines, texts.
struct DrawList {
  int width = 0, height = 0;     ///< image size [px]
  Color background{1, 1, 1, 1};  ///< cleared to this first
  DiskStyle diskStyle;
  std::vector<DiskItem> disks;
  std::vector<LineItem> lines;  ///< force chains, colour bar, ticks (drawn over the disks)
  std::vector<TextItem> texts;
  std::vector<ClipRegion> clips;  ///< panels, in item order; empty: nothing clipped

  /// Adds an axis-aligned filled rectangle as one thick segment.
  void addRect(float x0, float y0, float x1, float y1, Color color);
};

}  // namespace rubble::render
