// rubble movie RUN [RUN …] --out lobes.mp4 [--fps 30] [--from Q --to Q] [--every K]
//              [--size 1920x1080] [--frames-dir DIR] [look options]
// Every recorded frame of quakes FROM..TO (period ends, and slow-motion frames when the run has
// them), one movie frame each, as H.264 MP4 or as a numbered PNG sequence. Several runs (the
// backends of a `rubble compare`) play side by side, frames matched by their clock.

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/picture_options.h"
#include "app/progress.h"
#include "render/movie_writer.h"
#include "render/png_io.h"

namespace rubble::app {
namespace {

std::vector<OptionSpec> movieOptions() {
  std::vector<OptionSpec> o = {
      {"out", true, false, "MP4 file to write (H.264)"},
      {"frames-dir", true, false, "or a directory for a PNG sequence frame_000000.png, …"},
      {"fps", true, false, "frames per second (default 30)"},
      {"from", true, false, "first quake (default: the first recorded)"},
      {"to", true, false, "last quake (default: the last recorded)"},
      {"every", true, false, "use every K-th frame (default 1)"},
      {"size", true, false, "frame size WxH, even (default 1920x1080)"},
      {"crf", true, false, "x264 quality, 0 lossless .. 51 (default 20)"},
      {"preset", true, false, "x264 speed preset (default veryfast)"},
      {"encoder", true, false, "libavcodec encoder (default libx264)"},
      {"png-level", true, false, "zlib level of a PNG sequence 0-9 (default 1)"},
  };
  for (const OptionSpec& s : pictureOptionSpecs()) o.push_back(s);
  o.push_back({"help", false, false, "show this help"});
  return o;
}

bool parseSize(const std::string& text, int& w, int& h) {
  char* end = nullptr;
  w = static_cast<int>(std::strtol(text.c_str(), &end, 10));
  if (*end != 'x') return false;
  h = static_cast<int>(std::strtol(end + 1, &end, 10));
  return *end == '\0' && w >= 16 && h >= 16 && w <= 8192 && h <= 8192;
}

}  // namespace

int movieCommand(const std::vector<std::string>& argv) {
  const auto specs = movieOptions();
  Args parsed;
  if (auto exit = parseCommand(
          "movie", specs, argv,
          "usage: rubble movie RUN [RUN ...] --out lobes.mp4 [--fps 30] [--from Q --to Q] "
          "[options]\n"
          "       rubble movie RUN --frames-dir DIR [options]\n"
          "RUN is a run directory (or its trajectory.bin); several runs play side by side.\n",
          parsed))
    return *exit;
  const Args* args = &parsed;
  auto usage = [](const std::string& message) {
    std::fprintf(stderr, "rubble movie: %s\n", message.c_str());
    return kExitUsage;
  };
  auto failure = [](const std::string& message) {
    std::fprintf(stderr, "rubble movie: %s\n", message.c_str());
    return kExitFailure;
  };
  if (args->positional.empty()) return usage("expected a RUN directory (see --help)");
  if (args->has("out") == args->has("frames-dir"))
    return usage("give --out FILE.mp4 or --frames-dir DIR (a PNG sequence), not both");
  auto setup = pictureSetupFromArgs(*args);
  if (!setup) return usage(setup.error().message);
  render::MovieOptions mo;
  if (args->has("size") && !parseSize(args->get("size"), mo.width, mo.height))
    return usage("--size " + args->get("size") + ": expected WxH such as 1920x1080 (16..8192)");
  auto fps = args->getInt("fps", 30, 1, 240);
  auto every = args->getInt("every", 1, 1, 1000000);
  auto crf = args->getInt("crf", 20, 0, 51);
  auto level = args->getInt("png-level", 1, 0, 9);
  for (auto* r : {&fps, &every, &crf, &level})
    if (!*r) return usage(r->error().message);
  mo.fps = static_cast<int>(*fps);
  mo.crf = static_cast<int>(*crf);
  mo.preset = args->get("preset", mo.preset);
  mo.encoder = args->get("encoder", mo.encoder);
  setup->png.level = static_cast<int>(*level);
  setup->style.width = mo.width;
  setup->style.height = mo.height;

  // The first run chooses the frames; other runs (side by side) show the same instants.
  std::vector<sim::TrajectoryReader> runs;
  for (const std::string& run : args->positional) {
    auto trajectory = openTrajectory(run);
    if (!trajectory) return usage(trajectory.error().message);
    runs.push_back(std::move(*trajectory));
  }
  const auto& frames = runs[0].frames();
  auto from = args->getInt("from", frames.front().quake, 0, 1LL << 40);
  auto to = args->getInt("to", frames.back().quake, 0, 1LL << 40);
  if (!from || !to) return usage((!from ? from : to).error().message);
  std::vector<std::size_t> firstPicks;
  for (std::size_t i = 0, k = 0; i < frames.size(); ++i)
    if (frames[i].quake >= *from && frames[i].quake <= *to && k++ % *every == 0)
      firstPicks.push_back(i);
  if (firstPicks.empty())
    return usage("no recorded frame between quakes " + std::to_string(*from) + " and " +
                 std::to_string(*to) + " (the trajectory holds quakes " +
                 std::to_string(frames.front().quake) + " to " +
                 std::to_string(frames.back().quake) + ")");
  // picks[r][k]: frame index in run r of movie frame k.
  std::vector<std::vector<std::size_t>> picks(runs.size());
  picks[0] = firstPicks;
  // Frames match by period end and quake, or else by time: backends step differently (soft
  // 25 000 steps a period, box2d 1 500), so their step counters never agree.
  for (std::size_t r = 1; r < runs.size(); ++r) {
    const auto& other = runs[r].frames();
    for (std::size_t i : firstPicks) {
      const sim::FrameInfo& f = frames[i];
      const double tolerance = 1e-6 * runs[0].header().quakePeriod;
      std::int64_t match = -1;
      for (std::size_t j = 0; j < other.size() && match < 0; ++j)
        if (f.periodEnd ? other[j].periodEnd && other[j].quake == f.quake
                        : !other[j].periodEnd && std::abs(other[j].time - f.time) <= tolerance)
          match = static_cast<std::int64_t>(j);
      if (match < 0)
        return usage("'" + args->positional[r] + "' has no frame at t = " + std::to_string(f.time) +
                     " s (quake " + std::to_string(f.quake) + "), which '" + args->positional[0] +
                     "' has: side-by-side runs need the same recorded instants");
      picks[r].push_back(static_cast<std::size_t>(match));
    }
  }
  if (setup->style.panel.chains) {
    for (std::size_t r = 0; r < runs.size(); ++r) {
      bool any = false;
      for (std::size_t i : picks[r]) any = any || runs[r].frames()[i].hasContacts;
      if (!any)
        return usage("--chains: the frames of '" + args->positional[r] +
                     "' hold no contacts; record them with rubble run --frames-contacts");
    }
  }

  // One view and one colour scale for the whole movie: fitted over every frame shown, so
  // nothing jitters or changes colour from frame to frame.
  std::vector<sim::Snapshot> probes;
  render::View view;
  view.halfWidth = 0.0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    for (std::size_t i : picks[r]) {
      auto s = runs[r].read(i);
      if (!s) return failure(s.error().message);
      view.halfWidth = std::max(view.halfWidth, render::fitView({&*s}).halfWidth);
      if (probes.size() == r) probes.push_back(std::move(*s));
    }
  }
  setup->style.view = view;
  std::vector<const sim::Snapshot*> probePointers;
  for (const auto& p : probes) probePointers.push_back(&p);
  if (!setup->style.scale)
    setup->style.scale = render::radiusScale(setup->colormap.kind(), probePointers);
  std::vector<std::string> labels(runs.size());
  if (runs.size() > 1) {
    if (!args->has("cols")) setup->style.columns = static_cast<int>(runs.size());
    bool backendsDiffer = false;
    for (const auto& p : probes) backendsDiffer |= p.backend != probes[0].backend;
    for (std::size_t r = 0; r < runs.size(); ++r)
      labels[r] = render::panelLetter(static_cast<int>(r)) + " " +
                  (backendsDiffer ? probes[r].backend
                                  : std::filesystem::path(args->positional[r]).filename().string());
  }
  const std::size_t frameCount = firstPicks.size();

  auto renderer = render::Renderer::create(setup->fonts);
  if (!renderer) return failure(renderer.error().message);
  std::unique_ptr<render::MovieWriter> movie;
  const std::string dir = args->get("frames-dir");
  if (args->has("out")) {
    auto opened = render::MovieWriter::open(args->get("out"), mo);
    if (!opened) return failure(opened.error().message);
    movie = std::move(*opened);
  } else {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return failure("cannot create '" + dir + "': " + ec.message());
  }

  Progress bar("movie", static_cast<double>(frameCount), "frames");
  std::vector<sim::Snapshot> shown(runs.size());
  std::vector<const sim::Snapshot*> panels;
  for (const auto& sn : shown) panels.push_back(&sn);
  for (std::size_t k = 0; k < frameCount; ++k) {
    for (std::size_t r = 0; r < runs.size(); ++r) {
      auto s = runs[r].read(picks[r][k]);
      if (!s) return failure(s.error().message);
      shown[r] = std::move(*s);
    }
    if (sim::Status st =
            render::renderFigure(**renderer, panels, labels, setup->colormap, setup->style);
        !st)
      return failure(st.error().message);
    if (movie) {
      if (sim::Status st = movie->addFrame((*renderer)->image()); !st)
        return failure(st.error().message);
    } else {
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%06zu.png", k);
      if (sim::Status st = render::writePng(dir + name, (*renderer)->image(), setup->png); !st)
        return failure(st.error().message);
    }
    char extra[48];
    std::snprintf(extra, sizeof extra, "quake %lld", static_cast<long long>(shown[0].quake));
    bar.update(static_cast<double>(k + 1), extra);
  }
  bar.finish();
  if (movie) {
    if (sim::Status st = movie->finish(); !st) return failure(st.error().message);
    std::printf("wrote %s (%zu frames, %dx%d, %d fps, %.1f s; quakes %lld to %lld)\n",
                args->get("out").c_str(), frameCount, mo.width, mo.height, mo.fps,
                static_cast<double>(frameCount) / mo.fps, static_cast<long long>(*from),
                static_cast<long long>(*to));
  } else {
    std::printf("wrote %zu frames to %s/frame_%06d.png …\n", frameCount, dir.c_str(), 0);
  }
  return kExitOk;
}

}  // namespace rubble::app
