// rubble view's speed, measured side by side in one run (docs/PERFORMANCE.md, "Viewer"):
//   1. one frame of a recorded 1000-grain run at 1024² served over HTTP (trajectory read, figure,
//      render, PNG encode, transfer), every request a frame not seen before (no cache);
//   2. playback as the page does it: the next frame asked for once the last one arrived;
//   3. a live run's simulation speed, stepped by sim::executeRun alone and by LiveRun with a
//      client beside it, alternating, same quakes. Two clients: the page's pace (app/view/page/
//      viewer.js polls /api/info every 700 ms and fetches a frame when a new period end
//      appears) and a worst case that fetches the newest frame and polls without pause.
//
//   build/bench/view_speed RUN_WITH_FRAMES SCENE [quakes per live run, default 6]
// RUN_WITH_FRAMES: a run of the 1000-grain reference scene with >= 40 recorded frames, e.g.
//   build/rubble run assets/scenes/reference.toml --quakes 20 --out runs/view_bench
//     --frames-quakes 5 --frames-every 0.25s

#include <httplib.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "app/view/live_run.h"
#include "app/view/view_server.h"
#include "sim/io/run_loop.h"
#include "sim/io/scene_io.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace rubble;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// CPU time of the whole process, every thread (llvmpipe's rasterisers, the server's) [s]: on a
// shared machine it grows far less with other programs' load than wall time does.
double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

int servedFrames(const std::string& run) {
  auto source = app::view::openRecordedRun(run);
  if (!source) {
    std::fprintf(stderr, "%s\n", source.error().message.c_str());
    return 1;
  }
  const std::size_t frames = (*source)->frames().size();
  app::view::ViewConfig c;
  c.port = 0;
  c.outDir = (std::filesystem::temp_directory_path() / "rubble_view_bench").string();
  auto server = app::view::ViewServer::create(c, {std::move(*source)});
  if (!server) return 1;
  (*server)->start();
  httplib::Client client("127.0.0.1", (*server)->port());
  client.set_keep_alive(true);
  const std::string token = (*server)->token();
  auto get = [&](std::size_t frame, const std::string& extra) {
    auto r = client.Get("/api/frame?frame=" + std::to_string(frame) + extra + "&token=" + token);
    return r && r->status == 200 ? r->body.size() : 0;
  };
  get(0, "&w=64&h=64");  // connection and renderer warm
  // Each (frame, colour mode) once: nothing comes from the cache.
  for (const char* format : {"jpeg", "png"}) {
    std::vector<double> ms;
    std::size_t bytes = 0;
    const auto t0 = Clock::now();
    const double cpu0 = processCpuSeconds();
    for (const char* mode : {"size", "population"})
      for (std::size_t f = 0; f < frames; ++f) {
        const auto a = Clock::now();
        bytes += get(f, std::string("&w=1024&h=1024&fmt=") + format + "&color=" + mode);
        ms.push_back(1e3 * seconds(a, Clock::now()));
      }
    const double total = seconds(t0, Clock::now()), cpu = processCpuSeconds() - cpu0;
    std::sort(ms.begin(), ms.end());
    const double n = static_cast<double>(ms.size());
    std::printf(
        "| frame served, 1000 grains, 1024x1024, %s | %zu requests | wall median %.1f ms, "
        "p90 %.1f ms | CPU %.1f ms per frame (all threads) | %.1f frames/s | %.0f kB |\n",
        format, ms.size(), ms[ms.size() / 2], ms[ms.size() * 9 / 10], 1e3 * cpu / n, n / total,
        static_cast<double>(bytes) / 1e3 / n);
  }
  // Playback at the page's size (a 1400x900 window leaves a ~1080x810 stage).
  const auto p0 = Clock::now();
  std::size_t n = 0;
  for (std::size_t f = 0; f < frames; ++f, ++n) get(f, "&w=1080&h=810&color=speed&since=0");
  std::printf("| playback, 1080x810, colour by speed | %zu frames | %.1f frames/s |\n", n,
              static_cast<double>(n) / seconds(p0, Clock::now()));
  (*server)->stop();
  return 0;
}

enum class Client { None, PagePace, FlatOut };

// µs per step of a live run of `quakes` quakes, with or without a viewer fetching frames.
double liveRun(const sim::SceneDef& scene, long quakes, Client client_kind, int round) {
  const bool viewer = client_kind != Client::None;
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("rubble_view_bench_live_" + std::to_string(round)))
          .string();
  sim::RunRequest req;
  req.scene = scene;
  req.sceneSource = "bench";
  req.outDir = dir;
  req.quakes = quakes;
  req.force = true;
  // Both ways timed alike: wall time from the call to the finished run, per step.
  const double steps = static_cast<double>(quakes + 1) * 25000.0;  // the collapse period too
  if (!viewer) {
    const auto t0 = Clock::now();
    auto out = sim::executeRun(req);
    return out && out->completed ? 1e6 * seconds(t0, Clock::now()) / steps : -1;
  }
  auto feed = std::make_shared<app::view::LiveFeed>("live", dir);
  app::view::LiveRun run(req, feed, false);
  app::view::ViewConfig c;
  c.port = 0;
  auto server = app::view::ViewServer::create(c, {feed}, &run);
  if (!server) return -1;
  (*server)->start();
  std::atomic<bool> done{false};
  std::atomic<long> fetched{0};
  std::thread page([&] {
    httplib::Client client("127.0.0.1", (*server)->port());
    const std::string token = (*server)->token();
    std::size_t shown = 0;
    while (!done) {
      const std::size_t n = feed->frames().size();
      if (n == 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
      if (client_kind == Client::FlatOut || n != shown) {
        auto r = client.Get("/api/frame?frame=" + std::to_string(n - 1) +
                            "&w=1080&h=810&color=speed&token=" + token);
        fetched += r && r->status == 200;
        shown = n;
      }
      client.Get("/api/info?token=" + token);  // the page's poll
      if (client_kind == Client::PagePace)
        for (int i = 0; i < 70 && !done; ++i)  // 700 ms, as viewer.js, but quick to end
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  const auto t0 = Clock::now();
  run.start();
  while (true) {
    auto state = run.stateJson();
    if (state.find("\"finished\"") != std::string::npos ||
        state.find("\"failed\"") != std::string::npos)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const double wall = seconds(t0, Clock::now());
  done = true;
  page.join();
  run.stop();
  (*server)->stop();
  std::fprintf(stderr, "  live with viewer: %ld frames fetched\n", fetched.load());
  return 1e6 * wall / steps;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: view_speed RUN_WITH_FRAMES SCENE [quakes]\n");
    return 2;
  }
  if (int r = servedFrames(argv[1]); r != 0) return r;
  auto scene = sim::loadScene(argv[2]);
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().message.c_str());
    return 2;
  }
  const long quakes = argc > 3 ? std::atol(argv[3]) : 6;
  double plain = 0, paced = 0, flat = 0;
  for (int round = 0; round < 2; ++round) {
    const double a = liveRun(*scene, quakes, Client::None, 3 * round);
    const double b = liveRun(*scene, quakes, Client::PagePace, 3 * round + 1);
    const double c = liveRun(*scene, quakes, Client::FlatOut, 3 * round + 2);
    std::printf("| live run, round %d | without viewer %.1f us/step | page-paced viewer %.1f "
                "us/step | flat-out client %.1f us/step |\n",
                round + 1, a, b, c);
    plain += a;
    paced += b;
    flat += c;
  }
  std::printf("| live run, both rounds | speed with a page-paced viewer = %.0f %% of without | "
              "with a flat-out client = %.0f %% |\n",
              100.0 * plain / paced, 100.0 * plain / flat);
  return 0;
}
