// rubble compare SCENE [--backends soft,box2d] [--seeds 3] [--quakes N] [--at 0,1,10,50,100]
//                      [--out DIR] [--set key=value ...] [--force | --resume]
//
// Runs every backend from the same initial grains of each seed (one ordinary run directory per
// backend × seed, through executeRun), then writes the comparison table (compare.md,
// compare.json), the Ψ series (psi.csv, psi_stats.csv), their plot (psi.png), and the first
// seed's runs side by side as a picture (side_by_side.png) and a movie (side_by_side.mp4).
// Formats: docs/FORMATS.md.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/compare_figures.h"
#include "app/compare_table.h"
#include "app/run_session.h"
#include "app/scene_args.h"
#include "sim/io/atomic_file.h"
#include "sim/backend.h"
#include "sim/io/checkpoint.h"
#include "sim/placement.h"
#include "sim/io/series_csv.h"

namespace rubble::app {
namespace {

const std::vector<OptionSpec> kCompareOptions = {
    {"backends", true, false, "comma-separated backends (default soft,box2d; first = reference)"},
    {"seeds", true, false, "seeds per backend: init.seed, init.seed + 1, ... (default 3)"},
    {"quakes", true, false, "quakes per run after the initial collapse (default 100)"},
    {"at", true, false, "quakes at which the table lists Psi (default 0,1,10,N/2,N)"},
    {"out", true, false, "comparison directory (default runs/compare-<scene name>)"},
    {"set", true, true, "override a scene key for every run: --set contact.mu=0.5"},
    {"force", false, false, "replace the runs and tables in --out"},
    {"resume", false, false, "continue the runs in --out (e.g. to more quakes)"},
    {"help", false, false, "show this help"},
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

// Hash of what the initial grains are (radii, positions, orientations) for a seed; the runs
// build them with the same sim::drawGrains/placeOnRings, which the backend does not enter.
std::string initialGrainHash(const sim::SceneDef& scene) {
  const sim::GrainModel model = sim::drawGrains(scene);
  const sim::GrainState state = sim::placeOnRings(scene, model);
  std::uint64_t h = sim::fnv1a(model.radius.data(), model.radius.size() * sizeof(double));
  for (const auto* v : {&state.x, &state.y, &state.angle})
    h = sim::fnv1a(v->data(), v->size() * sizeof(double), h);
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// Rows a run directory's series already holds (to time only the periods run now on --resume).
std::int64_t existingRows(const std::string& seriesPath) {
  auto text = sim::readFile(seriesPath);
  if (!text) return 0;
  auto rows = sim::parseSeriesCsv(*text, seriesPath);
  return rows ? static_cast<std::int64_t>(rows->size()) : 0;
}

}  // namespace

int compareCommand(const std::vector<std::string>& argv) {
  namespace fs = std::filesystem;
  Args parsed;
  if (auto exit = parseCommand("compare", kCompareOptions, argv,
                               "usage: rubble compare SCENE [options]\n", parsed))
    return *exit;
  const Args* args = &parsed;
  if (args->positional.size() != 1) {
    std::fprintf(stderr, "rubble compare: expected one SCENE file, got %zu (see --help)\n",
                 args->positional.size());
    return kExitUsage;
  }
  if (args->has("force") && args->has("resume")) {
    std::fprintf(stderr, "rubble compare: --force and --resume exclude each other\n");
    return kExitUsage;
  }
  auto seedCount = args->getInt("seeds", 3, 1, 1000);
  auto quakes = args->getInt("quakes", 100, 0, 100000000);
  if (!seedCount || !quakes) {
    std::fprintf(stderr, "rubble compare: %s\n",
                 (!seedCount ? seedCount.error() : quakes.error()).message.c_str());
    return kExitUsage;
  }
  const std::vector<std::string> backends = splitList(args->get("backends", "soft,box2d"));
  if (backends.empty()) {
    std::fprintf(stderr, "rubble compare: --backends needs at least one backend name\n");
    return kExitUsage;
  }
  std::set<std::string> seen;
  for (const std::string& b : backends) {
    if (!seen.insert(b).second) {
      std::fprintf(stderr, "rubble compare: backend '%s' is listed twice in --backends\n",
                   b.c_str());
      return kExitUsage;
    }
    sim::SceneDef probe;
    probe.backend = b;
    if (auto made = sim::createBackend(probe); !made) {
      std::fprintf(stderr, "rubble compare: %s\n", made.error().message.c_str());
      return kExitUsage;
    }
  }
  std::vector<std::int64_t> at;
  if (args->has("at")) {
    for (const std::string& item : splitList(args->get("at"))) {
      char* end = nullptr;
      const long long q = std::strtoll(item.c_str(), &end, 10);
      if (*end != '\0' || q < 0 || q > *quakes) {
        std::fprintf(stderr, "rubble compare: --at value '%s' is not a quake in [0, %lld]\n",
                     item.c_str(), *quakes);
        return kExitUsage;
      }
      at.push_back(q);
    }
  } else {
    for (long long q : {0LL, 1LL, 10LL, *quakes / 2, *quakes})
      if (q <= *quakes) at.push_back(q);
  }
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end()), at.end());

  auto scene = loadSceneWithOverrides(args->positional[0], args->all("set"));
  if (!scene) {
    std::fprintf(stderr, "rubble compare: %s\n", scene.error().message.c_str());
    return kExitUsage;
  }
  const std::string outDir = args->get("out", "runs/compare-" + scene->name);
  const bool resume = args->has("resume"), force = args->has("force");
  if (!resume && !force && fs::exists(outDir + "/compare.json")) {
    std::fprintf(stderr,
                 "rubble compare: '%s' already holds a comparison; use --resume to "
                 "continue it, --force to replace it, or another --out\n",
                 outDir.c_str());
    return kExitUsage;
  }

  std::string command = "rubble compare";
  for (const std::string& a : argv) command += " " + a;
  CompareContext context{scene->name, args->positional[0], command, {}};
  std::vector<std::uint64_t> seeds;
  for (long long k = 0; k < *seedCount; ++k) {
    seeds.push_back(scene->init.seed + static_cast<std::uint64_t>(k));
    sim::SceneDef s = *scene;
    s.init.seed = seeds.back();
    context.initialHashes.push_back(initialGrainHash(s));
  }

  std::vector<CompareRun> runs;
  bool interrupted = false, failed = false;
  const std::size_t total = seeds.size() * backends.size();
  for (std::uint64_t seed : seeds) {
    for (const std::string& backend : backends) {
      if (interrupted) break;
      RunRequest req;
      req.scene = *scene;
      req.scene.backend = backend;
      req.scene.init.seed = seed;
      req.sceneSource = args->positional[0];
      req.outDir = outDir + "/runs/" + backend + "-seed" + std::to_string(seed);
      req.quakes = *quakes;
      req.force = force;
      req.resume = resume && fs::exists(RunFiles(req.outDir).checkpoint());
      const std::int64_t before = req.resume ? existingRows(RunFiles(req.outDir).series()) : 0;
      std::fprintf(stderr, "compare: run %zu/%zu: %s, seed %llu -> %s\n", runs.size() + 1, total,
                   backend.c_str(), static_cast<unsigned long long>(seed), req.outDir.c_str());
      auto out = executeRun(req);
      if (!out) {
        std::fprintf(stderr, "rubble compare: %s\n", out.error().message.c_str());
        return kExitUsage;
      }
      CompareRun run;
      run.backend = backend;
      run.seed = seed;
      run.dir = req.outDir;
      run.series = out->series;
      run.wallSeconds = out->wallSeconds;
      run.steps = out->steps;
      run.periodsTimed =
          std::max<std::int64_t>(0, static_cast<std::int64_t>(out->series.size()) - before);
      run.failure = out->failure;
      failed = failed || !out->failure.empty();
      interrupted = out->interrupted;
      runs.push_back(std::move(run));
    }
  }

  const CompareTable table = buildCompareTable(runs, backends, seeds, *quakes, at);
  const std::string md = compareMarkdown(table, context, runs);
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"compare.md", md},
                                   {"compare.json", compareJson(table, context, runs)},
                                   {"psi.csv", psiLongCsv(runs)},
                                   {"psi_stats.csv", psiStatsCsv(runs, backends, *quakes)}}) {
    if (sim::Status s = sim::writeFileAtomic(outDir + "/" + name, text); !s) {
      std::fprintf(stderr, "rubble compare: %s\n", s.error().message.c_str());
      return kExitFailure;
    }
  }
  std::string title = "Ψ(n), " + scene->name + ":";
  for (std::size_t k = 0; k < backends.size(); ++k) title += (k ? " vs " : " ") + backends[k];
  title += ", " + std::to_string(seeds.size()) + " seeds";
  if (sim::Status s = render::plot::savePlot(comparePsiFigure(runs, backends, *quakes, title),
                                             outDir + "/psi.png");
      !s) {
    std::fprintf(stderr, "rubble compare: %s\n", s.error().message.c_str());
    return kExitFailure;
  }
  // Side by side, the first seed: every backend's pile at the table's quakes, and the whole run
  // as a movie, through `rubble snap` / `rubble movie` with several runs (one colormap and scale,
  // each panel labelled with its backend).
  std::vector<std::string> firstSeed;
  for (const CompareRun& r : runs)
    if (r.seed == seeds.front()) firstSeed.push_back(r.dir);
  std::string quakeList;
  for (const std::int64_t q : at) quakeList += (quakeList.empty() ? "" : ",") + std::to_string(q);
  std::vector<std::string> snapArgs = firstSeed, movieArgs = firstSeed;
  snapArgs.insert(snapArgs.end(), {"--quakes", quakeList, "--out", outDir + "/side_by_side.png"});
  movieArgs.insert(movieArgs.end(), {"--out", outDir + "/side_by_side.mp4"});
  const bool pictures =
      !interrupted && snapCommand(snapArgs) == kExitOk && movieCommand(movieArgs) == kExitOk;
  std::fputs(md.c_str(), stdout);
  std::printf("\nfiles in %s: compare.md, compare.json, psi.csv, psi_stats.csv, psi.png, %sruns/\n",
              outDir.c_str(), pictures ? "side_by_side.png, side_by_side.mp4, " : "");
  if (!pictures)
    std::fprintf(stderr,
                 "rubble compare: the side-by-side picture and movie were not made "
                 "(see the message above); the numbers are complete\n");
  if (interrupted) {
    std::fprintf(stderr, "rubble compare: interrupted; continue with --resume\n");
    return kExitInterrupted;
  }
  if (failed) {
    std::fprintf(stderr,
                 "rubble compare: at least one run failed a health check (see the "
                 "runs table); the others are compared as they are\n");
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace rubble::app
