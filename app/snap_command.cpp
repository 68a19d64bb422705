// rubble snap RUN [RUN …] --quakes 0,500,1000,2000 --out fig2.png [--size 768] [look options]
// A grid of snapshots like the paper's Fig. 2 (render/pictures.h): one panel per quake (or
// --times), several runs side by side, one colour scale and one view.

#include <cstdio>
#include <memory>
#include <sstream>

#include "app/command.h"
#include "app/look_setup.h"
#include "app/options.h"
#include "sim/io/frame_plan.h"

namespace rubble::app {
namespace {

struct SnapArgs {
  std::vector<std::string> runs;
  std::string quakes, times, labels;
  std::string out = "snap.png";
  int size = 768;
  int pngLevel = render::kDefaultPngLevel;
  LookArgs look;
};

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, sep);) parts.push_back(part);
  return parts;
}

int execute(const SnapArgs& a) {
  render::GridRequest req;
  req.runs = a.runs;
  if (!a.quakes.empty()) req.quakes = *sim::parseQuakeList(a.quakes, "--quakes");
  for (const std::string& t : a.times.empty() ? std::vector<std::string>{} : split(a.times, ',')) {
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0')
      return fail("snap", "--times " + a.times + ": '" + t + "' is not a time in seconds",
                  kExitUsage);
    req.times.push_back(v);
  }
  if (!a.labels.empty()) req.labels = split(a.labels, '|');
  req.needContacts = a.look.chains;
  auto look = lookFrom(a.look);
  if (!look) return fail("snap", look.error().message, kExitUsage);
  look->style.panelSize = a.size;
  look->png.level = a.pngLevel;
  auto plan = render::planRunGrid(req);
  if (!plan) return fail("snap", plan.error().message, kExitUsage);
  std::fputs(plan->note.c_str(), stderr);
  auto renderer = render::Renderer::create(look->fonts);
  if (!renderer) return fail("snap", renderer.error().message, kExitFailure);
  if (sim::Status s = render::renderGrid(**renderer, *plan, *look); !s)
    return fail("snap", s.error());
  const render::Image& image = (*renderer)->image();
  if (sim::Status s = render::writePng(a.out, image, look->png); !s)
    return fail("snap", s.error().message, kExitFailure);
  std::printf("wrote %s (%dx%d px, %zu panel%s", a.out.c_str(), image.width, image.height,
              plan->frames.size(), plan->frames.size() == 1 ? "" : "s");
  for (const std::string& name : plan->panelNames) std::printf(", %s", name.c_str());
  std::printf(")\n");
  return kExitOk;
}

}  // namespace

Action defineSnap(CLI::App& app) {
  auto a = std::make_shared<SnapArgs>();
  app.footer(
      "usage: rubble snap RUN [RUN ...] --quakes 0,500,1000,2000 [--out fig2.png] [options]\n"
      "RUN is a run directory (or its trajectory.bin); several runs go side by side, one\n"
      "column each, with one colour scale and one view.");
  app.add_option("RUN", a->runs, "run directories or trajectory files")->required();
  auto* q = app.add_option("--quakes", a->quakes, "quakes to show, one panel each: 0,500,1000,2000")
                ->check(quakeListCheck());
  auto* t = app.add_option("--times", a->times,
                           "or times [s]: the nearest recorded frames, e.g. 126.1,126.4");
  q->excludes(t);
  app.add_option("--out", a->out, "PNG file to write (default snap.png)");
  app.add_option("--size", a->size, "panel side in pixels (default 768)")->check(wholeIn(64, 8192));
  app.add_option("--labels", a->labels,
                 "panel labels separated by '|' (default (a)|(b)|…; none for one)");
  app.add_option("--png-level", a->pngLevel, "zlib level 0-9 (default 3)")->check(wholeIn(0, 9));
  addLookOptions(app, a->look);
  return [a] {
    if (a->quakes.empty() && a->times.empty())
      return fail("snap", "give --quakes (e.g. 0,500,1000,2000) or --times, not both", kExitUsage);
    return execute(*a);
  };
}

}  // namespace rubble::app
