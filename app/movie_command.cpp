// rubble movie RUN --out lobes.mp4 [--fps 30] [--from Q --to Q] [--every K] [--size 1920x1080]
//              [--frames-dir DIR] [look options]
// Every recorded frame of quakes FROM..TO (period ends, and slow-motion frames when the run has
// them), one movie frame each, as H.264 MP4 or as a numbered PNG sequence.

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
  auto args = parseArgs("movie", specs, argv);
  if (!args) {
    std::fprintf(stderr, "%s\n", args.error().message.c_str());
    return kExitUsage;
  }
  if (args->has("help")) {
    std::printf(
        "usage: rubble movie RUN --out lobes.mp4 [--fps 30] [--from Q --to Q] [options]\n"
        "       rubble movie RUN --frames-dir DIR [options]\n"
        "RUN is a run directory (or its trajectory.bin).\n\n%s",
        optionsHelp(specs).c_str());
    return kExitOk;
  }
  auto usage = [](const std::string& message) {
    std::fprintf(stderr, "rubble movie: %s\n", message.c_str());
    return kExitUsage;
  };
  auto failure = [](const std::string& message) {
    std::fprintf(stderr, "rubble movie: %s\n", message.c_str());
    return kExitFailure;
  };
  if (args->positional.size() != 1)
    return usage("expected one RUN directory, got " + std::to_string(args->positional.size()));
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

  auto trajectory = openTrajectory(args->positional[0]);
  if (!trajectory) return usage(trajectory.error().message);
  const auto& frames = trajectory->frames();
  auto from = args->getInt("from", frames.front().quake, 0, 1LL << 40);
  auto to = args->getInt("to", frames.back().quake, 0, 1LL << 40);
  if (!from || !to) return usage((!from ? from : to).error().message);
  std::vector<std::size_t> picks;
  for (std::size_t i = 0, k = 0; i < frames.size(); ++i)
    if (frames[i].quake >= *from && frames[i].quake <= *to && k++ % *every == 0) picks.push_back(i);
  if (picks.empty())
    return usage("no recorded frame between quakes " + std::to_string(*from) + " and " +
                 std::to_string(*to) + " (the trajectory holds quakes " +
                 std::to_string(frames.front().quake) + " to " +
                 std::to_string(frames.back().quake) + ")");
  if (setup->style.panel.chains) {
    bool any = false;
    for (std::size_t i : picks) any = any || frames[i].hasContacts;
    if (!any)
      return usage(
          "--chains: these frames hold no contacts; record them with "
          "rubble run --frames-contacts");
  }

  // One view and one colour scale for the whole movie: fitted over every frame shown, so
  // nothing jitters or changes colour from frame to frame.
  std::vector<sim::Snapshot> probe;
  render::View view;
  view.halfWidth = 0.0;
  for (std::size_t i : picks) {
    auto s = trajectory->read(i);
    if (!s) return failure(s.error().message);
    const render::View v = render::fitView({&*s});
    view.halfWidth = std::max(view.halfWidth, v.halfWidth);
    if (probe.empty()) probe.push_back(std::move(*s));
  }
  setup->style.view = view;
  if (!setup->style.scale)
    setup->style.scale = render::radiusScale(setup->colormap.kind(), {&probe.front()});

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

  Progress bar("movie", static_cast<double>(picks.size()), "frames");
  for (std::size_t k = 0; k < picks.size(); ++k) {
    auto s = trajectory->read(picks[k]);
    if (!s) return failure(s.error().message);
    if (sim::Status st =
            render::renderFigure(**renderer, {&*s}, {""}, setup->colormap, setup->style);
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
    std::snprintf(extra, sizeof extra, "quake %lld", static_cast<long long>(s->quake));
    bar.update(static_cast<double>(k + 1), extra);
  }
  bar.finish();
  if (movie) {
    if (sim::Status st = movie->finish(); !st) return failure(st.error().message);
    std::printf("wrote %s (%zu frames, %dx%d, %d fps, %.1f s; quakes %lld to %lld)\n",
                args->get("out").c_str(), picks.size(), mo.width, mo.height, mo.fps,
                static_cast<double>(picks.size()) / mo.fps, static_cast<long long>(*from),
                static_cast<long long>(*to));
  } else {
    std::printf("wrote %zu frames to %s/frame_%06d.png …\n", picks.size(), dir.c_str(), 0);
  }
  return kExitOk;
}

}  // namespace rubble::app
