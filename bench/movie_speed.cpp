// Where a movie frame's time goes, and frames/s of output for encoder settings, measured side by
// side in one run (docs/PERFORMANCE.md, "Movies"):
//   1. planning (one view fitted over every frame: record heads only), decoding the trajectory
//      frames, rendering them at 1080p (figure + OSMesa), RGBA → YUV 4:2:0 by libswscale and by
//      render/yuv.h (its SSE2 and, where the CPU has it, AVX2 kernel), each stage alone over
//      STORED frames held in memory;
//   2. encoding alone those STORED frames for each setting: wall, all threads' CPU, bytes per
//      frame, and the pictures' fidelity: PSNR over R, G, B of the decoded movie against the
//      rendered frames (mean and worst frame) and against the first setting's decoded movie,
//      and SSIM against the rendered frames (mean over R, G, B and frames, and worst frame);
//   3. `rubble movie` end to end (render::writeMovie, what the command calls) over FRAMES frames
//      for each setting: frames/s of output.
//
//   build/bench/movie_speed RUN FRAMES [STORED] [SETTING,SETTING,...]
// RUN: a run directory with one frame per quake (e.g. of the reference scene); FRAMES: frames of
// the end-to-end movie (quakes from the first recorded); STORED (default 60): frames held for
// stages 1-2 (8.3 MB each at 1080p). SETTING:
// PRESET[/THREADS][/sws][/crfN|/qpN][/tune=T][/K=V:K=V] (x264 preset, encoder threads, 0 =
// x264's choice; "sws" converts with libswscale; CRF N or constant quantiser N, default the
// movie's, qp 22; x264 tune; x264-params), default
// veryfast/0/sws,veryfast,superfast,ultrafast.
// With MOVIE_SPEED_PNG=DIR set, the middle held frame is written there as rendered
// (source.png) and as each setting's movie shows it (setting name with '/' as '_').

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

extern "C" {
#include <libavutil/pixfmt.h>
#include <libswscale/swscale.h>
}

#include "render/movie_reader.h"
#include "render/pictures.h"
#include "render/yuv.h"
#include "sim/io/run_directory.h"

namespace {

using namespace rubble;
using Clock = std::chrono::steady_clock;

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Timer {
  Clock::time_point wall0 = Clock::now();
  double cpu0 = cpuSeconds();
  double wall() const { return std::chrono::duration<double>(Clock::now() - wall0).count(); }
  double cpu() const { return cpuSeconds() - cpu0; }
};

struct Setting {
  std::string preset = "veryfast";
  int threads = 0;
  bool swscale = false;
  int crf = render::MovieOptions{}.crf;  // >= 0: CRF, else the constant quantiser qp
  int qp = render::MovieOptions{}.qp;
  std::string tune;
  std::string params;
  std::string name() const {
    return preset + "/" + std::to_string(threads) + (swscale ? "/sws" : "") +
           (crf >= 0 ? "/crf" + std::to_string(crf) : "/qp" + std::to_string(qp)) +
           (tune.empty() ? "" : "/tune=" + tune) +
           (params.empty() ? "" : "/" + params);
  }
};

std::vector<Setting> parseSettings(const std::string& text) {
  std::vector<Setting> out;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    Setting s;
    std::stringstream parts(item);
    std::string part;
    int k = 0;
    while (std::getline(parts, part, '/')) {
      if (k == 0) s.preset = part;
      else if (part == "sws") s.swscale = true;
      else if (part.rfind("crf", 0) == 0) s.crf = std::atoi(part.c_str() + 3);
      else if (part.rfind("tune=", 0) == 0) s.tune = part.substr(5);
      else if (part.rfind("qp", 0) == 0 && part.find('=') == std::string::npos) {
        s.qp = std::atoi(part.c_str() + 2);
        s.crf = -1;
      }
      else if (part.find('=') != std::string::npos) s.params = part;
      else s.threads = std::atoi(part.c_str());
      ++k;
    }
    out.push_back(s);
  }
  return out;
}

// Mean squared error over R, G, B.
double mse(const render::Image& a, const render::Image& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a.rgba[i + c]) - static_cast<double>(b.rgba[i + c]);
      sum += d * d;
    }
  return sum / (3.0 * static_cast<double>(a.rgba.size() / 4));
}

// Structural similarity (Wang, Bovik, Sheikh & Simoncelli 2004, IEEE Trans. Image Process. 13,
// 600, eq. 13, with C1 = (0.01 L)^2, C2 = (0.03 L)^2, L = 255) of each of R, G, B over 8 x 8
// windows on a 4-pixel grid (as x264's and libavfilter's ssim: plain window means in place of
// the paper's Gaussian weights, variances over the 64 pixels), averaged over windows and the
// three channels.
double ssim(const render::Image& a, const render::Image& b) {
  const int bw = a.width / 4, bh = a.height / 4;  // 4 x 4 blocks
  struct Sums {
    double sa, sb, ss, sab;
  };
  std::vector<Sums> blocks(static_cast<std::size_t>(bw) * bh);
  const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
  double total = 0.0;
  for (int c = 0; c < 3; ++c) {
    for (int by = 0; by < bh; ++by)
      for (int bx = 0; bx < bw; ++bx) {
        long sa = 0, sb = 0, ss = 0, sab = 0;
        for (int y = 4 * by; y < 4 * by + 4; ++y)
          for (int x = 4 * bx; x < 4 * bx + 4; ++x) {
            const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 4 + c;
            const long va = a.rgba[i], vb = b.rgba[i];
            sa += va;
            sb += vb;
            ss += va * va + vb * vb;
            sab += va * vb;
          }
        blocks[static_cast<std::size_t>(by) * bw + bx] = {double(sa), double(sb), double(ss),
                                                          double(sab)};
      }
    double sum = 0.0;
    for (int by = 0; by + 1 < bh; ++by)
      for (int bx = 0; bx + 1 < bw; ++bx) {
        Sums w{0, 0, 0, 0};
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const Sums& q = blocks[static_cast<std::size_t>(by + dy) * bw + bx + dx];
            w.sa += q.sa;
            w.sb += q.sb;
            w.ss += q.ss;
            w.sab += q.sab;
          }
        // means, and variances and covariance over the window's 64 pixels (N - 1, as eqs. 14-16)
        const double n = 64.0, ma = w.sa / n, mb = w.sb / n;
        const double vars = (w.ss - n * (ma * ma + mb * mb)) / (n - 1.0);
        const double cov = (w.sab - n * ma * mb) / (n - 1.0);
        sum += (2.0 * ma * mb + c1) * (2.0 * cov + c2) / ((ma * ma + mb * mb + c1) * (vars + c2));
      }
    total += sum / (static_cast<double>(bw - 1) * (bh - 1));
  }
  return total / 3.0;
}

double psnr(double meanSquare) {
  return meanSquare > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / meanSquare) : 99.0;
}

int die(const std::string& message) {
  std::fprintf(stderr, "movie_speed: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3)
    return die("usage: movie_speed RUN FRAMES [STORED] [PRESET[/THREADS][/sws],...]");
  const std::string run = argv[1];
  const std::size_t frames = std::strtoul(argv[2], nullptr, 10);
  const std::size_t storedWanted = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 60;
  const std::vector<Setting> settings =
      parseSettings(argc > 4 ? argv[4] : "veryfast/0/sws,veryfast,superfast,ultrafast");
  auto look = render::defaultLook();
  if (!look) return die(look.error().message);
  const std::filesystem::path tmp = std::filesystem::temp_directory_path();

  // 1. Stages alone.
  auto reader = sim::openTrajectory(run);
  if (!reader) return die(reader.error().message);
  if (reader->frames().size() < frames)
    return die(run + " holds " + std::to_string(reader->frames().size()) + " frames");
  render::MovieRequest req;
  req.runs = {run};
  req.from = reader->frames().front().quake;
  req.to = reader->frames()[frames - 1].quake;
  Timer planTimer;
  auto plan = render::planRunMovie(req, *look);
  if (!plan) return die(plan.error().message);
  const double planWall = planTimer.wall();
  const std::size_t stored = std::min(storedWanted, plan->frameCount());
  std::printf("run %s: movie of %zu frames (quakes %lld..%lld), %zu held for the stages\n",
              run.c_str(), plan->frameCount(), static_cast<long long>(plan->from),
              static_cast<long long>(plan->to), stored);
  std::printf("%-34s %10s %10s\n", "stage (per frame)", "wall ms", "CPU ms");
  std::printf("%-34s %10.3f %10s\n", "plan: fit one view (whole movie)", 1e3 * planWall, "");

  std::vector<sim::Snapshot> snaps;
  Timer decodeTimer;
  for (std::size_t k = 0; k < stored; ++k) {
    auto s = plan->runs[0].read(plan->picks[0][k]);
    if (!s) return die(s.error().message);
    snaps.push_back(std::move(*s));
  }
  const double n = static_cast<double>(stored);
  std::printf("%-34s %10.3f %10.3f\n", "decode trajectory frame", 1e3 * decodeTimer.wall() / n,
              1e3 * decodeTimer.cpu() / n);

  auto renderer = render::Renderer::create(plan->look.fonts);
  if (!renderer) return die(renderer.error().message);
  const sim::PileModel model = plan->runs[0].header().pile;
  std::vector<render::Image> images(stored);
  double renderWall = 0.0, renderCpu = 0.0;
  for (std::size_t k = 0; k < stored; ++k) {
    Timer t;
    if (sim::Status s = render::renderFigure(**renderer, {{&model, &snaps[k]}}, plan->labels,
                                             plan->look.colormap, plan->look.style);
        !s)
      return die(s.error().message);
    renderWall += t.wall();
    renderCpu += t.cpu();
    images[k] = (*renderer)->image();  // not timed
  }
  std::printf("%-34s %10.3f %10.3f\n", "render 1080p (figure + OSMesa)", 1e3 * renderWall / n,
              1e3 * renderCpu / n);

  const int w = images[0].width, h = images[0].height;
  std::vector<std::uint8_t> yuv(static_cast<std::size_t>(w) * h * 3 / 2);
  std::uint8_t* planes[3] = {yuv.data(), yuv.data() + w * h, yuv.data() + w * h + w * h / 4};
  const int strides[3] = {w, w / 2, w / 2};
  SwsContext* sws = sws_getContext(w, h, AV_PIX_FMT_RGBA, w, h, AV_PIX_FMT_YUV420P, SWS_BILINEAR,
                                   nullptr, nullptr, nullptr);
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  Timer swsTimer;
  for (const render::Image& im : images) {
    const std::uint8_t* src[1] = {im.rgba.data()};
    const int srcStride[1] = {im.stride()};
    sws_scale(sws, src, srcStride, 0, h, planes, strides);
  }
  std::printf("%-34s %10.3f %10.3f\n", "RGBA->YUV libswscale (bilinear)", 1e3 * swsTimer.wall() / n,
              1e3 * swsTimer.cpu() / n);
  sws_freeContext(sws);
  for (render::YuvKernel kernel : {render::YuvKernel::sse2, render::YuvKernel::avx2}) {
    if (!render::yuvKernelAvailable(kernel)) continue;
    Timer yuvTimer;
    for (const render::Image& im : images)
      render::rgbaToYuv420(im, {planes[0], planes[1], planes[2], strides[0], strides[1], strides[2]},
                           kernel);
    std::printf("%-34s %10.3f %10.3f%s\n",
                kernel == render::YuvKernel::sse2 ? "RGBA->YUV render/yuv.h SSE2"
                                                  : "RGBA->YUV render/yuv.h AVX2",
                1e3 * yuvTimer.wall() / n, 1e3 * yuvTimer.cpu() / n,
                kernel == render::yuvKernelChosen() ? "  (the movie's)" : "");
  }

  // 2. Encoding alone, and fidelity.
  std::printf("\nencode %zu held frames (conversion included)\n", stored);
  std::printf("%-24s %9s %9s %8s %9s %9s %9s %9s %8s %8s\n", "setting", "wall ms", "CPU ms",
              "fps", "kB/frame", "PSNR src", "min PSNR", "vs 1st", "SSIM", "min SSIM");
  std::vector<render::Image> first;
  const char* pngDir = std::getenv("MOVIE_SPEED_PNG");
  const std::size_t shown = stored / 2;
  auto pngName = [&](std::string name) {
    std::replace(name.begin(), name.end(), '/', '_');
    return std::string(pngDir) + "/" + name + ".png";
  };
  if (pngDir) render::writePng(pngName("source"), images[shown]);
  for (std::size_t v = 0; v < settings.size(); ++v) {
    const Setting& st = settings[v];
    const std::string path = (tmp / ("rubble_movie_speed_" + std::to_string(v) + ".mp4")).string();
    render::MovieOptions o;
    o.width = w;
    o.height = h;
    o.preset = st.preset;
    o.threads = st.threads;
    o.swscale = st.swscale;
    o.crf = st.crf;
    o.qp = st.qp;
    o.tune = st.tune;
    o.params = st.params;
    Timer t;
    auto movie = render::MovieWriter::open(path, o);
    if (!movie) return die(movie.error().message);
    for (const render::Image& im : images)
      if (sim::Status s = (*movie)->addFrame(im); !s) return die(s.error().message);
    if (sim::Status s = (*movie)->finish(); !s) return die(s.error().message);
    const double wall = t.wall(), cpu = t.cpu();
    double sumSrc = 0.0, minSrc = 1e9, sumFirst = 0.0, sumSsim = 0.0, minSsim = 1.0;
    auto info = render::readMovie(path, [&](std::int64_t k, const render::Image& im) {
      if (static_cast<std::size_t>(k) >= stored) return false;
      const double p = psnr(mse(im, images[static_cast<std::size_t>(k)]));
      sumSrc += p;
      minSrc = std::min(minSrc, p);
      const double q = ssim(im, images[static_cast<std::size_t>(k)]);
      sumSsim += q;
      minSsim = std::min(minSsim, q);
      if (pngDir && static_cast<std::size_t>(k) == shown) render::writePng(pngName(st.name()), im);
      if (v == 0) first.push_back(im);
      else sumFirst += psnr(mse(im, first[static_cast<std::size_t>(k)]));
      return true;
    });
    if (!info) return die(info.error().message);
    if (static_cast<std::size_t>(info->frames) != stored)
      return die(path + ": " + std::to_string(info->frames) + " frames decoded");
    std::printf("%-24s %9.2f %9.2f %8.1f %9.1f %9.2f %9.2f %9s %8.5f %8.5f\n", st.name().c_str(),
                1e3 * wall / n, 1e3 * cpu / n, n / wall,
                static_cast<double>(info->bytes) / 1e3 / n, sumSrc / n, minSrc,
                v == 0 ? "-" : std::to_string(sumFirst / n).substr(0, 6).c_str(), sumSsim / n,
                minSsim);
    std::filesystem::remove(path);
  }
  images.clear();
  first.clear();

  // 3. End to end.
  std::printf("\nrubble movie end to end, %zu frames (writeMovie: decode, render, convert, encode)\n",
              plan->frameCount());
  std::printf("%-24s %9s %9s %8s\n", "setting", "wall s", "CPU s", "fps");
  for (const Setting& st : settings) {
    render::MovieOutput out;
    out.mp4 = (tmp / "rubble_movie_speed_e2e.mp4").string();
    out.encoder.fps = 30;
    out.encoder.preset = st.preset;
    out.encoder.threads = st.threads;
    out.encoder.swscale = st.swscale;
    out.encoder.crf = st.crf;
    out.encoder.qp = st.qp;
    out.encoder.tune = st.tune;
    out.encoder.params = st.params;
    Timer t;
    if (sim::Status s = render::writeMovie(*plan, out); !s) return die(s.error().message);
    const double wall = t.wall();
    std::printf("%-24s %9.2f %9.2f %8.1f\n", st.name().c_str(), wall, t.cpu(),
                static_cast<double>(plan->frameCount()) / wall);
    std::filesystem::remove(out.mp4);
  }
  return 0;
}
