// rubble snap RUN [RUN …] --quakes 0,500,1000,2000 --out fig2.png [--size 768] [look options]
// A grid of snapshots like the paper's Fig. 2, panels labelled (a), (b), …; one panel for one
// quake. Frames come from the run's trajectory: the period-end frame of each quake asked, or
// the nearest recorded one (said on stderr); --times picks the frames nearest given times.
// Several runs (e.g. the backends of a `rubble compare`) go side by side, one column per run,
// labelled with their backend (or their directory when the backends are the same).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/commands.h"
#include "app/frame_recorder.h"
#include "app/picture_options.h"
#include "render/png_io.h"

namespace rubble::app {
namespace {

std::vector<OptionSpec> snapOptions() {
  std::vector<OptionSpec> o = {
      {"quakes", true, false, "quakes to show, one panel each: 0,500,1000,2000"},
      {"times", true, false, "or times [s]: the nearest recorded frames, e.g. 126.1,126.4"},
      {"out", true, false, "PNG file to write (default snap.png)"},
      {"size", true, false, "panel side in pixels (default 768)"},
      {"labels", true, false, "panel labels separated by '|' (default (a)|(b)|…; none for one)"},
      {"png-level", true, false, "zlib level 0-9 (default 3)"},
  };
  for (const OptionSpec& s : pictureOptionSpecs()) o.push_back(s);
  o.push_back({"help", false, false, "show this help"});
  return o;
}

// Index of the period-end frame of `quake`, else the nearest period-end frame when `quake` lies
// within the recorded range (with a note), else an error naming the range.
sim::Result<std::size_t> frameForQuake(const sim::TrajectoryReader& tr, std::int64_t quake,
                                       std::string& note) {
  std::int64_t best = -1, first = -1, last = -1;
  const auto& frames = tr.frames();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!frames[i].periodEnd) continue;
    const std::int64_t q = frames[i].quake;
    if (first < 0) first = q;
    last = q;
    if (best < 0 ||
        std::llabs(q - quake) < std::llabs(frames[static_cast<std::size_t>(best)].quake - quake))
      best = static_cast<std::int64_t>(i);
  }
  if (best < 0) return sim::Error{"trajectory '" + tr.path() + "' holds no period-end frame"};
  if (quake < first || quake > last)
    return sim::Error{"quake " + std::to_string(quake) + " is not in '" + tr.path() +
                      "': it holds quakes " + std::to_string(first) + " to " +
                      std::to_string(last) + " (run more quakes with rubble run --resume)"};
  const std::int64_t got = frames[static_cast<std::size_t>(best)].quake;
  if (got != quake)
    note += "quake " + std::to_string(quake) + " was not recorded; using quake " +
            std::to_string(got) + ", the nearest\n";
  return static_cast<std::size_t>(best);
}

sim::Result<std::size_t> frameForTime(const sim::TrajectoryReader& tr, double t,
                                      std::string& note) {
  const auto& frames = tr.frames();
  std::size_t best = 0;
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (std::abs(frames[i].time - t) < std::abs(frames[best].time - t)) best = i;
  if (std::abs(frames[best].time - t) > 1e-6)
    note += "t = " + std::to_string(t) +
            " s: using the nearest frame, t = " + std::to_string(frames[best].time) + " s\n";
  return best;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::istringstream in(text);
  std::string part;
  while (std::getline(in, part, sep)) parts.push_back(part);
  return parts;
}

}  // namespace

int snapCommand(const std::vector<std::string>& argv) {
  const auto specs = snapOptions();
  Args parsed;
  if (auto exit = parseCommand(
          "snap", specs, argv,
          "usage: rubble snap RUN [RUN ...] --quakes 0,500,1000,2000 [--out fig2.png] [options]\n"
          "RUN is a run directory (or its trajectory.bin); several runs go side by side, one\n"
          "column each, with one colour scale and one view.\n",
          parsed))
    return *exit;
  const Args* args = &parsed;
  auto usage = [](const std::string& message) {
    std::fprintf(stderr, "rubble snap: %s\n", message.c_str());
    return kExitUsage;
  };
  if (args->positional.empty()) return usage("expected a RUN directory (see --help)");
  if (args->has("quakes") == args->has("times"))
    return usage("give --quakes (e.g. 0,500,1000,2000) or --times, not both");
  auto setup = pictureSetupFromArgs(*args);
  if (!setup) return usage(setup.error().message);
  auto size = args->getInt("size", 768, 64, 8192);
  auto level = args->getInt("png-level", render::kDefaultPngLevel, 0, 9);
  if (!size || !level) return usage((!size ? size : level).error().message);
  setup->style.panelSize = static_cast<int>(*size);
  setup->png.level = static_cast<int>(*level);
  const std::string out = args->get("out", "snap.png");
  const std::size_t runs = args->positional.size();
  if (runs > 1 && !args->has("cols")) setup->style.columns = static_cast<int>(runs);

  // Panels row by row: one row per quake (or time), one column per run.
  std::vector<sim::Snapshot> snapshots;
  std::vector<std::string> runNames;
  std::string note;
  for (const std::string& run : args->positional) {
    auto trajectory = openTrajectory(run);
    if (!trajectory) return usage(trajectory.error().message);
    std::vector<std::size_t> picks;
    if (args->has("quakes")) {
      auto quakes = parseQuakeList(args->get("quakes"), "--quakes");
      if (!quakes) return usage(quakes.error().message);
      for (std::int64_t q : *quakes) {  // sorted: panels come in time order
        auto i = frameForQuake(*trajectory, q, note);
        if (!i) return usage(i.error().message);
        picks.push_back(*i);
      }
    } else {
      for (const std::string& t : split(args->get("times"), ',')) {
        char* end = nullptr;
        const double v = std::strtod(t.c_str(), &end);
        if (t.empty() || *end != '\0')
          return usage("--times " + args->get("times") + ": '" + t + "' is not a time in seconds");
        auto i = frameForTime(*trajectory, v, note);
        if (!i) return usage(i.error().message);
        picks.push_back(*i);
      }
    }
    for (std::size_t i : picks) {
      auto s = trajectory->read(i);
      if (!s) {
        std::fprintf(stderr, "rubble snap: %s\n", s.error().message.c_str());
        return kExitFailure;
      }
      if (setup->style.panel.chains && !s->hasContacts)
        return usage("--chains: the frame of quake " + std::to_string(s->quake) + " in " + run +
                     " holds no contacts; record them with rubble run --frames-contacts");
      snapshots.push_back(std::move(*s));
      runNames.push_back(std::filesystem::path(run).filename().string());
    }
  }
  std::fputs(note.c_str(), stderr);
  const std::size_t perRun = snapshots.size() / runs;
  std::vector<const sim::Snapshot*> panels;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < perRun; ++k)
    for (std::size_t r = 0; r < runs; ++r) {
      panels.push_back(&snapshots[r * perRun + k]);
      names.push_back(runNames[r * perRun + k]);
    }
  // Several runs: each letter also names its run, by backend when those differ.
  bool backendsDiffer = false;
  for (const sim::Snapshot* p : panels) backendsDiffer |= p->backend != panels[0]->backend;
  std::vector<std::string> labels(panels.size());
  if (args->has("labels")) {
    labels = split(args->get("labels"), '|');
    if (labels.size() != panels.size())
      return usage("--labels has " + std::to_string(labels.size()) + " labels for " +
                   std::to_string(panels.size()) + " panels");
  } else if (panels.size() > 1) {
    for (std::size_t k = 0; k < labels.size(); ++k) {
      labels[k] = render::panelLetter(static_cast<int>(k));
      if (runs > 1) labels[k] += " " + (backendsDiffer ? panels[k]->backend : names[k]);
    }
  }

  auto renderer = render::Renderer::create(setup->fonts);
  if (!renderer) {
    std::fprintf(stderr, "rubble snap: %s\n", renderer.error().message.c_str());
    return kExitFailure;
  }
  if (sim::Status s =
          render::renderFigure(**renderer, panels, labels, setup->colormap, setup->style);
      !s)
    return usage(s.error().message);
  if (sim::Status s = render::writePng(out, (*renderer)->image(), setup->png); !s) {
    std::fprintf(stderr, "rubble snap: %s\n", s.error().message.c_str());
    return kExitFailure;
  }
  const render::Image& image = (*renderer)->image();
  std::printf("wrote %s (%dx%d px, %zu panel%s", out.c_str(), image.width, image.height,
              panels.size(), panels.size() == 1 ? "" : "s");
  for (std::size_t k = 0; k < panels.size(); ++k)
    std::printf(", %s%squake %lld", runs > 1 ? names[k].c_str() : "", runs > 1 ? " " : "",
                static_cast<long long>(panels[k]->quake));
  std::printf(")\n");
  return kExitOk;
}

}  // namespace rubble::app
