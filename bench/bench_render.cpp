// Rendering costs: draw list + OSMesa render + read-back per frame (1000 and 100 000 grains at
// 1024² and 2048²), PNG encoding at several zlib levels, and 1080p H.264 encoding in frames/s.
// Run: build/bench/bench_render  (results in docs/PERFORMANCE.md, "Rendering")

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <random>

#include "render/colormap.h"
#include "render/figure.h"
#include "render/jpeg_io.h"
#include "render/movie_writer.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "sim/snapshot.h"

namespace {

using namespace rubble;

// n grains of the paper's populations (20 % large) on a hexagonal lattice inside a disk, about
// as dense as a collapsed pile (large grains overlap their neighbours a little: the renderer
// does not care).
// A model and one frame of it.
struct Pile {
  sim::PileModel model;
  sim::Snapshot frame;
  operator sim::PileFrame() const { return {&model, &frame}; }  // NOLINT: implicit by design
};

Pile pile(int n, std::uint64_t seed = 7) {
  Pile p;
  sim::Snapshot& s = p.frame;
  p.model.scene = "bench";
  p.model.backend = "soft";
  s.periodEnd = true;
  std::mt19937_64 bits(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double spacing = 1.5;  // a lattice cell holds spacing² √3/2 of area per grain
  const double radius = spacing * std::sqrt(n * std::sqrt(3.0) / 2.0 / M_PI) + spacing;
  for (int row = -1000; row <= 1000 && static_cast<int>(s.x.size()) < n; ++row)
    for (int col = -1000; col <= 1000 && static_cast<int>(s.x.size()) < n; ++col) {
      const double x = spacing * (col + 0.5 * (row & 1)), y = spacing * row * std::sqrt(3.0) / 2;
      if (std::hypot(x, y) > radius) continue;
      const bool large = u(bits) < 0.2;
      s.x.push_back(x);
      s.y.push_back(y);
      p.model.radius.push_back(large ? 0.8 + 0.4 * u(bits) : 0.4 + 0.2 * u(bits));
      p.model.large.push_back(large ? 1 : 0);
      s.angle.push_back(6.28 * u(bits));
    }
  return p;
}

// CPU seconds used by the whole process so far, every thread (llvmpipe's and x264's included):
// unlike wall time, it does not grow when other programs share the cores.
double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

render::Renderer& renderer() {
  static std::unique_ptr<render::Renderer> r = [] {
    auto made = render::Renderer::create();
    if (!made) std::abort();
    return std::move(*made);
  }();
  return *r;
}

const render::Colormap& colormap() {
  static const render::Colormap map =
      *render::Colormap::load(render::kDefaultColormap, RUBBLE_SOURCE_DIR "/assets");
  return map;
}

// One square panel of `size` px plus the colour bar, overlays on: what `rubble snap` draws.
render::FigureStyle panelStyle(int size, bool marks) {
  render::FigureStyle style;
  style.panelSize = size;
  style.panel.marks = marks;
  return style;
}

void BM_RenderFrame(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0)), size = static_cast<int>(st.range(1));
  const Pile s = pile(n);
  const render::FigureStyle style = panelStyle(size, st.range(2) != 0);
  const double cpu0 = processCpuSeconds();
  for (auto _ : st) {
    auto list = render::buildFigure({s}, {""}, colormap(), style);
    if (!renderer().render(*list)) st.SkipWithError("render failed");
    benchmark::DoNotOptimize(renderer().image().rgba.data());
  }
  st.counters["all_threads_cpu_ms"] =
      1e3 * (processCpuSeconds() - cpu0) / static_cast<double>(st.iterations());
  st.counters["grains"] = static_cast<double>(s.frame.size());
  st.counters["pixels"] = static_cast<double>(renderer().image().width) * renderer().image().height;
}
BENCHMARK(BM_RenderFrame)
    ->ArgNames({"grains", "px", "marks"})
    ->Args({1000, 1024, 0})
    ->Args({1000, 1024, 1})
    ->Args({1000, 2048, 0})
    ->Args({100000, 1024, 0})
    ->Args({100000, 2048, 0})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

// Where a 1000-grain 1024² frame's time goes: the full list, then only its disks, only its
// segments (colour bar, one rectangle per pixel row), only its texts, nothing but the clear.
void BM_RenderParts(benchmark::State& st) {
  const Pile s = pile(1000);
  render::DrawList list = *render::buildFigure({s}, {""}, colormap(), panelStyle(1024, false));
  const int part = static_cast<int>(st.range(0));
  if (part != 0 && part != 1) list.disks.clear();
  if (part != 0 && part != 2) list.lines.clear();
  if (part != 0 && part != 3) list.texts.clear();
  for (auto _ : st)
    if (!renderer().render(list)) st.SkipWithError("render failed");
}
BENCHMARK(BM_RenderParts)
    ->ArgName("part")  // 0 all, 1 disks, 2 segments, 3 texts, 4 clear only
    ->DenseRange(0, 4)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

// The GL-free part alone: snapshot to draw list.
void BM_BuildDrawList(benchmark::State& st) {
  const Pile s = pile(static_cast<int>(st.range(0)));
  const render::FigureStyle style = panelStyle(1024, false);
  for (auto _ : st) benchmark::DoNotOptimize(render::buildFigure({s}, {""}, colormap(), style));
}
BENCHMARK(BM_BuildDrawList)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

// PNG of a rendered 1000-grain 1024² frame: zlib level and libpng's row filters.
void BM_PngEncode(benchmark::State& st) {
  const Pile s = pile(1000);
  auto list = render::buildFigure({s}, {""}, colormap(), panelStyle(1024, false));
  renderer().render(*list);
  const render::Image image = renderer().image();
  const render::PngOptions o{static_cast<int>(st.range(0)), st.range(1) != 0};
  std::size_t bytes = 0;
  for (auto _ : st) bytes = render::encodePng(image, o)->size();
  st.counters["kB"] = static_cast<double>(bytes) / 1000.0;
}
BENCHMARK(BM_PngEncode)
    ->ArgNames({"level", "filters"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({3, 0})
    ->Args({3, 1})
    ->Args({6, 1})
    ->Args({9, 1})
    ->Unit(benchmark::kMillisecond);

// JPEG of the same frame (the viewer's stream), by quality.
void BM_JpegEncode(benchmark::State& st) {
  const Pile s = pile(1000);
  auto list = render::buildFigure({s}, {""}, colormap(), panelStyle(1024, false));
  renderer().render(*list);
  const render::Image image = renderer().image();
  std::size_t bytes = 0;
  for (auto _ : st) bytes = render::encodeJpeg(image, static_cast<int>(st.range(0)))->size();
  st.counters["kB"] = static_cast<double>(bytes) / 1000.0;
}
BENCHMARK(BM_JpegEncode)->ArgNames({"quality"})->Arg(75)->Arg(90)->Unit(benchmark::kMillisecond);

// A 300-frame 1080p movie of a 1000-grain pile whose grains drift a little every frame (so the
// encoder sees motion): render + encode per frame, reported as frames/s.
void BM_Movie1080p(benchmark::State& st) {
  const bool encodeOnly = st.range(0) != 0;
  Pile s = pile(1000);
  render::FigureStyle style = panelStyle(0, false);
  style.width = 1920;
  style.height = 1080;
  style.view = render::fitView({s}, 0.1);
  const std::string path =
      (std::filesystem::temp_directory_path() / "rubble_bench_movie.mp4").string();
  std::mt19937_64 bits(1);
  std::normal_distribution<double> jitter(0.0, 0.02);
  constexpr int kFrames = 300;
  auto list = render::buildFigure({s}, {""}, colormap(), style);
  renderer().render(*list);
  const render::Image still = renderer().image();
  const double cpu0 = processCpuSeconds();
  for (auto _ : st) {
    auto movie = render::MovieWriter::open(path, render::MovieOptions{});
    for (int f = 0; f < kFrames; ++f) {
      if (encodeOnly) {
        (*movie)->addFrame(still);
        continue;
      }
      for (std::size_t i = 0; i < s.frame.size(); ++i) {
        s.frame.x[i] += jitter(bits);
        s.frame.y[i] += jitter(bits);
      }
      auto frame = render::buildFigure({s}, {""}, colormap(), style);
      renderer().render(*frame);
      (*movie)->addFrame(renderer().image());
    }
    (*movie)->finish();
  }
  std::filesystem::remove(path);
  st.counters["all_threads_cpu_s"] =
      (processCpuSeconds() - cpu0) / static_cast<double>(st.iterations());
  st.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(kFrames) * st.iterations(),
                                                   benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Movie1080p)
    ->ArgName("encode_only")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
