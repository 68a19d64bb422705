#pragma once
// The viewer's request parameters, parsed and checked in one place: what frame, which runs, what
// size, which window on the world, which colours. Every mistake is a message for a 400 answer
// naming the parameter, the value and what is allowed; unknown parameters are mistakes too, so
// a typo never silently shows the default.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "render/grain_values.h"
#include "render/scene_builder.h"
#include "sim/result.h"

namespace rubble::app::view {

/// Query parameters as the HTTP layer hands them over (httplib::Params is this type).
using QueryParams = std::multimap<std::string, std::string>;

/// What one picture shows.
struct FrameQuery {
  std::size_t frame = 0;             ///< index into the lead run's frame list
  std::vector<std::size_t> runs;     ///< panels, as indices of the opened runs; all when empty
  std::optional<std::size_t> lead;   ///< the run (opened index, one of runs) whose frames `frame`
                                     ///< counts; the first shown when absent
  int width = 1024, height = 768;    ///< image size [px]
  std::optional<render::View> view;  ///< window on the world (cx, cy, hw); the run's fitted one
  render::ColorBy color = render::ColorBy::Size;  ///< what the grain colours show
  std::int64_t since = 0;            ///< displacement reference: the period end of this quake
  std::string colormap = "redblue";  ///< one of the asset colormaps
  bool marks = false;                ///< orientation marks
  bool chains = false;               ///< force chains where the frame holds contacts
  bool overlays = true;              ///< corner texts
  bool colorBar = true;              ///< the colour-bar strip
  bool png = false;                  ///< lossless PNG frames instead of JPEG (fmt=png)
};

/// A movie of a quake range of what a FrameQuery shows.
struct MovieQuery {
  FrameQuery look;                ///< runs, size, window, colours (its frame is unused)
  std::int64_t from = 0, to = 0;  ///< quakes, inclusive
  std::int64_t every = 1;         ///< every k-th recorded frame
  std::optional<int> fps;         ///< frames per second; render::heldFrameRate when absent
};

/// Limits of what may be asked.
struct QueryLimits {
  std::size_t runs = 1;                ///< runs opened
  std::vector<std::string> colormaps;  ///< available colormap names
  int maxSide = 4096;                  ///< largest width or height [px]
};

/// Parses a frame request: frame, runs, lead, w, h, cx, cy, hw, color, since, cmap, marks,
/// chains, overlays, bar, fmt (and, with `extra`, those names too, left to the caller).
sim::Result<FrameQuery> parseFrameQuery(const QueryParams& params, const QueryLimits& limits,
                                        const std::vector<std::string>& extra = {});
/// Parses a movie request: the frame parameters and from, to, every, fps.
sim::Result<MovieQuery> parseMovieQuery(const QueryParams& params, const QueryLimits& limits);
/// The one value of `name`, if given; an error when it is given twice.
sim::Result<std::optional<std::string>> single(const QueryParams& params, const std::string& name);

}  // namespace rubble::app::view
