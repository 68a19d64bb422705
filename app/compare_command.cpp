// rubble compare SCENE [--backends soft,box2d] [--seeds 3] [--quakes N] [--at 0,1,10,50,100]
//                      [--out DIR] [--set key=value ...] [--force | --resume]
// Every backend from the same initial grains of each seed (sim/io/comparison.h), the table and
// its files, the Ψ plot (psi.png) and the first seed side by side (side_by_side.png/.mp4).

#include <algorithm>
#include <cstdio>
#include <memory>
#include <set>
#include <sstream>

#include "app/command.h"
#include "app/look_options.h"
#include "app/options.h"
#include "render/plot/compare_figures.h"
#include "sim/backend.h"
#include "sim/io/comparison.h"
#include "sim/io/run_directory.h"

namespace rubble::app {
namespace {

struct CompareArgs {
  SceneArgs scene;
  std::string backends = "soft,box2d", at, out;
  int seeds = 3;
  long long quakes = 100;
  bool force = false, resume = false;
  std::string command;
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

int execute(const CompareArgs& a) {
  sim::ComparisonRequest req;
  req.backends = splitList(a.backends);
  if (req.backends.empty())
    return fail("compare", "--backends needs at least one backend name", kExitUsage);
  std::set<std::string> seen;
  for (const std::string& b : req.backends) {
    if (!seen.insert(b).second)
      return fail("compare", "backend '" + b + "' is listed twice in --backends", kExitUsage);
    sim::SceneDef probe;
    probe.backend = b;
    if (auto made = sim::createBackend(probe); !made)
      return fail("compare", made.error().message, kExitUsage);
  }
  for (const std::string& item : splitList(a.at)) {
    char* end = nullptr;
    const long long q = std::strtoll(item.c_str(), &end, 10);
    if (*end != '\0' || q < 0 || q > a.quakes)
      return fail(
          "compare",
          "--at value '" + item + "' is not a quake in [0, " + std::to_string(a.quakes) + "]",
          kExitUsage);
    req.at.push_back(q);
  }
  if (a.at.empty())
    for (long long q : {0LL, 1LL, 10LL, a.quakes / 2, a.quakes})
      if (q <= a.quakes) req.at.push_back(q);
  std::sort(req.at.begin(), req.at.end());
  req.at.erase(std::unique(req.at.begin(), req.at.end()), req.at.end());
  auto scene = loadScene(a.scene);
  if (!scene) return fail("compare", scene.error().message, kExitUsage);
  req.scene = *scene;
  req.sceneSource = a.scene.path;
  req.command = a.command;
  req.seeds = a.seeds;
  req.quakes = a.quakes;
  req.outDir = a.out.empty() ? sim::defaultRunDir(scene->name, "compare-") : a.out;
  req.force = a.force;
  req.resume = a.resume;

  InterruptGuard interrupt;
  sim::RunHooks hooks;
  hooks.stop = &InterruptGuard::stop();
  auto out = sim::runComparison(req, hooks, [](const std::string& line) {
    std::fprintf(stderr, "compare: %s\n", line.c_str());
  });
  if (!out) return fail("compare", out.error());
  std::string title = "Ψ(n), " + scene->name + ":";
  for (std::size_t k = 0; k < req.backends.size(); ++k)
    title += (k ? " vs " : " ") + req.backends[k];
  title += ", " + std::to_string(out->seeds.size()) + " seeds";
  if (sim::Status s = render::plot::savePlot(
          render::plot::comparePsiFigure(out->runs, req.backends, req.quakes, title),
          req.outDir + "/psi.png");
      !s)
    return fail("compare", s.error().message, kExitFailure);
  sim::Status pictures = sim::Error{"interrupted"};
  if (!out->interrupted)
    pictures = writeSideBySide(out->firstSeedRuns, req.at, req.outDir + "/side_by_side.png",
                               req.outDir + "/side_by_side.mp4");
  std::fputs(out->markdown.c_str(), stdout);
  std::printf("\nfiles in %s: compare.md, compare.json, psi.csv, psi_stats.csv, psi.png, %sruns/\n",
              req.outDir.c_str(), pictures ? "side_by_side.png, side_by_side.mp4, " : "");
  if (!pictures)
    std::fprintf(stderr,
                 "rubble compare: the side-by-side picture and movie were not made (%s); the "
                 "numbers are complete\n",
                 pictures.error().message.c_str());
  if (out->interrupted)
    return fail("compare", "interrupted; continue with --resume", kExitInterrupted);
  if (out->failed)
    return fail("compare",
                "at least one run failed a health check (see the runs table); the others are "
                "compared as they are",
                kExitFailure);
  return kExitOk;
}

}  // namespace

Action defineCompare(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  addSceneOptions(app, a->scene, false);
  app.add_option("--backends", a->backends,
                 "comma-separated backends (default soft,box2d; first = reference)");
  app.add_option("--seeds", a->seeds,
                 "seeds per backend: init.seed, init.seed + 1, ... (default 3)")
      ->check(wholeIn(1, 1000));
  app.add_option("--quakes", a->quakes, "quakes per run after the initial collapse (default 100)")
      ->check(wholeIn(0LL, 100000000LL));
  app.add_option("--at", a->at, "quakes at which the table lists Psi (default 0,1,10,N/2,N)");
  app.add_option("--out", a->out, "comparison directory (default runs/compare-<scene name>)");
  auto* force = app.add_flag("--force", a->force, "replace the runs and tables in --out");
  auto* resume =
      app.add_flag("--resume", a->resume, "continue the runs in --out (e.g. to more quakes)");
  force->excludes(resume);
  return [a] {
    a->command = invocation();
    return execute(*a);
  };
}

}  // namespace rubble::app
