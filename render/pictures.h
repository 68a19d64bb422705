#pragma once
// Pictures and movies of runs as library calls: the one path `rubble snap`, `rubble movie`,
// `rubble compare`, the shell and the viewer share. Each is planned first (frames chosen and
// read, labels, view and colour scale fixed: everything that can be wrong with the request)
// and then drawn (render, encode, write: everything that can fail on the machine), so a caller
// can tell a bad request from a failed write, and draw one plan many times.
//
//   auto plan = render::planRunGrid({{"runs/ref"}, {0, 500, 1000, 2000}});
//   auto look = render::defaultLook();
//   auto r = render::Renderer::create();
//   render::renderGrid(**r, *plan, *look);          // pixels in (*r)->image()
//   render::writePng("fig2.png", (*r)->image(), look->png);

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "render/colormap.h"
#include "render/figure.h"
#include "render/movie_writer.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "sim/io/trajectory.h"
#include "sim/result.h"
#include "sim/snapshot.h"
#include "sim/world.h"

namespace rubble::render {

/// How pictures look: layout and style, colormap, fonts, PNG settings.
struct PictureLook {
  FigureStyle style;      ///< layout, marks, chains, overlays, colours
  Colormap colormap;      ///< grain colours by radius
  RendererOptions fonts;  ///< where the fonts are
  PngOptions png;         ///< zlib level of stills
};
/// Directory holding the assets (colormaps): $RUBBLE_ASSETS, else the source tree's assets/.
std::string assetDir();
/// The paper look: the default colormap, colour bar, overlays.
sim::Result<PictureLook> defaultLook();

/// A grid of snapshots (the paper's Fig. 2): one row per quake (or time), one column per run.
struct GridRequest {
  std::vector<std::string> runs;     ///< run directories or trajectory files
  std::vector<std::int64_t> quakes;  ///< period ends to show (the nearest recorded, with a note)
  std::vector<double> times;         ///< or times [s] (the nearest recorded frames)
  std::vector<std::string> labels;   ///< one per panel, or empty for the default labels
  bool needContacts = false;         ///< every frame must hold contacts (force chains)
};

/// The frames of a grid, read and labelled.
struct GridPlan {
  std::vector<sim::PileModel> models;   ///< one per run
  std::vector<sim::Snapshot> frames;    ///< one per panel, row by row
  std::vector<std::size_t> modelOf;     ///< per panel: index into models
  std::vector<std::string> labels;      ///< per panel
  std::vector<std::string> panelNames;  ///< per panel: "<run> quake N", for messages
  int columns = 0;                      ///< runs side by side (0: the default layout)
  std::string note;                     ///< substitutions made ("quake 7 not recorded; …")
  /// The panels as the figure builder takes them (valid while the plan lives).
  std::vector<sim::PileFrame> panels() const;
};
/// Chooses and reads the frames. Errors: no runs, neither or both of quakes/times, a run
/// without frames, a quake outside the recorded range, missing contacts, wrong label count.
sim::Result<GridPlan> planRunGrid(const GridRequest& request);
/// Draws the plan; the pixels are then in renderer.image().
sim::Status renderGrid(Renderer& renderer, const GridPlan& plan, const PictureLook& look);

/// A movie of runs side by side, frames matched by their clock.
struct MovieRequest {
  std::vector<std::string> runs;     ///< run directories or trajectory files
  std::optional<std::int64_t> from;  ///< first quake (default the first recorded)
  std::optional<std::int64_t> to;    ///< last quake (default the last recorded)
  std::int64_t every = 1;            ///< every k-th recorded frame
  int width = 1920, height = 1080;   ///< frame size [px]
  bool needContacts = false;         ///< the frames must hold contacts (force chains)
};

/// The frames of a movie, with one view and colour scale for all of them.
struct MoviePlan {
  std::vector<sim::TrajectoryReader> runs;
  std::vector<std::vector<std::size_t>> picks;  ///< picks[r][k]: frame of run r in movie frame k
  std::vector<std::string> labels;              ///< per run ("" for a single run)
  std::int64_t from = 0, to = 0;                ///< quakes covered
  PictureLook look;                             ///< the caller's look with view, scale, size fixed
  std::size_t frameCount() const { return picks.empty() ? 0 : picks[0].size(); }
};
/// Chooses the frames and fixes the look (a view holding every grain of every frame shown, and
/// one colour scale, so nothing jitters or changes colour). Errors as planRunGrid's.
sim::Result<MoviePlan> planRunMovie(const MovieRequest& request, const PictureLook& look);
/// Where a movie goes: an MP4 (`mp4` set) or a PNG sequence in `framesDir`.
struct MovieOutput {
  std::string mp4;                 ///< H.264 file
  /// fps (0: heldFrameRate), crf, preset, threads (size: the plan's)
  MovieOptions encoder = [] {
    MovieOptions o;
    o.fps = 0;
    return o;
  }();
  std::string framesDir;           ///< or frame_000000.png, … here
};
/// The frame rate of a movie of `frames` frames when the user sets none: 30 fps once there are
/// enough frames for kMinMovieSeconds, else slower, down to 1 fps, so that a short run's few
/// recorded frames are each held long enough to be seen (3 frames: 1 fps, 3 s, not 0.1 s).
int heldFrameRate(std::size_t frames);
/// The shortest movie heldFrameRate aims for [s].
inline constexpr double kMinMovieSeconds = 4.0;
/// Called after each frame: frames done, total, quake of the frame.
using MovieProgress = std::function<void(std::size_t done, std::size_t total, std::int64_t quake)>;
/// Renders and writes every frame of the plan.
sim::Status writeMovie(const MoviePlan& plan, const MovieOutput& output,
                       const MovieProgress& progress = {});

/// One panel of a live world (the shell, the viewer): its pile as it is now.
sim::Status renderWorld(Renderer& renderer, const sim::World& world, const PictureLook& look);

}  // namespace rubble::render
