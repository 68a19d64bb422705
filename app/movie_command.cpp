// rubble movie RUN [RUN …] --out lobes.mp4 [--fps 30] [--from Q --to Q] [--every K]
//              [--size 1920x1080] [--frames-dir DIR] [--qp N | --crf N] [--preset P] [--tune T]
//              [--x264-params K=V:…] [look options]
// Every recorded frame of quakes FROM..TO, one movie frame each, as H.264 MP4 or a numbered PNG
// sequence (render/pictures.h); several runs play side by side, frames matched by their clock.

#include <cstdio>
#include <memory>

#include "app/command.h"
#include "app/look_setup.h"
#include "app/options.h"
#include "app/progress.h"

namespace rubble::app {
namespace {

struct MovieArgs {
  std::vector<std::string> runs;
  std::string out, framesDir, size;
  std::optional<int> fps;  // none: render::heldFrameRate of the frame count
  std::optional<int> crf, qp;  // none: the encoder's default (render::MovieOptions)
  int pngLevel = 1;
  long long every = 1;
  std::optional<long long> from, to;
  std::string preset = "ultrafast", encoder = "libx264", tune, x264Params;
  LookArgs look;
};

bool parseSize(const std::string& text, int& w, int& h) {
  char* end = nullptr;
  w = static_cast<int>(std::strtol(text.c_str(), &end, 10));
  if (*end != 'x') return false;
  h = static_cast<int>(std::strtol(end + 1, &end, 10));
  return *end == '\0' && w >= 16 && h >= 16 && w <= 8192 && h <= 8192;
}

int execute(const MovieArgs& a) {
  if (a.crf && a.qp)
    return fail("movie", "give --crf N or --qp N, not both (two kinds of rate control)",
                kExitUsage);
  if (a.out.empty() == a.framesDir.empty())
    return fail("movie", "give --out FILE.mp4 or --frames-dir DIR (a PNG sequence), not both",
                kExitUsage);
  render::MovieRequest req;
  req.runs = a.runs;
  req.every = a.every;
  if (a.from) req.from = *a.from;
  if (a.to) req.to = *a.to;
  if (!a.size.empty() && !parseSize(a.size, req.width, req.height))
    return fail("movie", "--size " + a.size + ": expected WxH such as 1920x1080 (16..8192)",
                kExitUsage);
  req.needContacts = a.look.chains;
  auto look = lookFrom(a.look);
  if (!look) return fail("movie", look.error().message, kExitUsage);
  look->png.level = a.pngLevel;
  auto plan = render::planRunMovie(req, *look);
  if (!plan) return fail("movie", plan.error().message, kExitUsage);
  render::MovieOutput output;
  output.mp4 = a.out;
  output.framesDir = a.framesDir;
  const int fps = a.fps.value_or(render::heldFrameRate(plan->frameCount()));
  output.encoder.fps = fps;
  if (a.crf) {
    output.encoder.crf = *a.crf;
  } else if (a.qp) {
    output.encoder.crf = -1;
    output.encoder.qp = *a.qp;
  }
  output.encoder.tune = a.tune;
  output.encoder.preset = a.preset;
  output.encoder.encoder = a.encoder;
  output.encoder.params = a.x264Params;
  Progress bar("movie", static_cast<double>(plan->frameCount()), "frames");
  const sim::Status s =
      render::writeMovie(*plan, output, [&](std::size_t done, std::size_t, std::int64_t quake) {
        bar.update(static_cast<double>(done), "quake " + std::to_string(quake));
      });
  bar.finish();
  if (!s) return fail("movie", s.error().message, kExitFailure);
  if (!a.out.empty())
    std::printf("wrote %s (%zu frames, %dx%d, %d fps, %.1f s; quakes %lld to %lld)\n",
                a.out.c_str(), plan->frameCount(), req.width, req.height, fps,
                static_cast<double>(plan->frameCount()) / fps, static_cast<long long>(plan->from),
                static_cast<long long>(plan->to));
  else
    std::printf("wrote %zu frames to %s/frame_%06d.png …\n", plan->frameCount(),
                a.framesDir.c_str(), 0);
  return kExitOk;
}

}  // namespace

Action defineMovie(CLI::App& app) {
  auto a = std::make_shared<MovieArgs>();
  app.footer(
      "usage: rubble movie RUN [RUN ...] --out lobes.mp4 [--fps 30] [--from Q --to Q] [options]\n"
      "       rubble movie RUN --frames-dir DIR [options]\n"
      "RUN is a run directory (or its trajectory.bin); several runs play side by side.");
  app.add_option("RUN", a->runs, "run directories or trajectory files")->required();
  app.add_option("--out", a->out, "MP4 file to write (H.264)");
  app.add_option("--frames-dir", a->framesDir,
                 "or a directory for a PNG sequence frame_000000.png, …");
  app.add_option("--fps", a->fps,
                 "frames per second (default 30, slower for fewer than 120 frames so each is seen)")
      ->check(wholeIn(1, 240));
  app.add_option("--from", a->from, "first quake (default: the first recorded)")
      ->check(wholeIn(0LL, 1LL << 40));
  app.add_option("--to", a->to, "last quake (default: the last recorded)")
      ->check(wholeIn(0LL, 1LL << 40));
  app.add_option("--every", a->every, "use every K-th frame (default 1)")
      ->check(wholeIn(1LL, 1000000LL));
  app.add_option("--size", a->size, "frame size WxH, even (default 1920x1080)");
  app.add_option("--crf", a->crf, "x264 constant rate factor 0 (lossless) .. 51, instead of --qp")
      ->check(wholeIn(0, 51));
  app.add_option("--qp", a->qp,
                 "x264 constant quantiser 0 (lossless) .. 51 (default " +
                     std::to_string(render::MovieOptions{}.qp) +
                     ": CRF 20's bytes and fidelity for less CPU, docs/PERFORMANCE.md)")
      ->check(wholeIn(0, 51));
  app.add_option("--preset", a->preset,
                 "x264 speed preset (default ultrafast: >= 60 frames/s at 1080p on 2 cores, "
                 "closest to the rendered frames; veryfast: files 2.6x smaller, 0.65x the speed)");
  app.add_option("--tune", a->tune, "x264 tune, e.g. animation (default none)");
  app.add_option("--encoder", a->encoder, "libavcodec encoder (default libx264)");
  app.add_option("--x264-params", a->x264Params,
                 "extra libx264 settings key=value:key=value (e.g. keyint=60); a setting x264 "
                 "does not take is an error");
  app.add_option("--png-level", a->pngLevel, "zlib level of a PNG sequence 0-9 (default 1)")
      ->check(wholeIn(0, 9));
  addLookOptions(app, a->look);
  return [a] { return execute(*a); };
}

}  // namespace rubble::app
