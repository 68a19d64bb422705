#include "sim/io/comparison.h"

#include <cstdio>

#include "sim/io/atomic_file.h"
#include "sim/io/compare_files.h"
#include "sim/io/path_status.h"
#include "sim/io/run_directory.h"
#include "sim/placement.h"
#include "sim/state_hash.h"

namespace rubble::sim {

std::string initialGrainHash(const SceneDef& scene) {
  const GrainModel model = drawGrains(scene);
  const GrainState state = placeOnRings(scene, model);
  std::uint64_t h = fnv1a(model.radius.data(), model.radius.size() * sizeof(double));
  for (const auto* v : {&state.x, &state.y, &state.angle})
    h = fnv1a(v->data(), v->size() * sizeof(double), h);
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Result<ComparisonOutcome> runComparison(const ComparisonRequest& req, const RunHooks& hooks,
                                        const std::function<void(const std::string&)>& onRunStart) {
  auto previous = pathKind(req.outDir + "/compare.json");
  if (!previous) return previous.error();
  if (!req.resume && !req.force && *previous != PathKind::Missing)
    return Error{"'" + req.outDir +
                 "' already holds a comparison; use --resume to continue it, --force to replace "
                 "it, or another --out"};
  ComparisonOutcome out;
  CompareContext context{req.scene.name, req.sceneSource, req.command, {}};
  for (int k = 0; k < req.seeds; ++k) {
    out.seeds.push_back(req.scene.init.seed + static_cast<std::uint64_t>(k));
    SceneDef s = req.scene;
    s.init.seed = out.seeds.back();
    context.initialHashes.push_back(initialGrainHash(s));
  }
  const std::size_t total = out.seeds.size() * req.backends.size();
  for (std::uint64_t seed : out.seeds) {
    for (const std::string& backend : req.backends) {
      if (out.interrupted) break;
      RunRequest run;
      run.scene = req.scene;
      run.scene.backend = backend;
      run.scene.init.seed = seed;
      run.sceneSource = req.sceneSource;
      run.outDir = req.outDir + "/runs/" + backend + "-seed" + std::to_string(seed);
      run.quakes = req.quakes;
      auto checkpoint = pathKind(RunFiles(run.outDir).checkpoint());
      if (!checkpoint) return checkpoint.error();
      // A run interrupted before its first period end has no checkpoint: it starts again.
      run.resume = req.resume && *checkpoint != PathKind::Missing;
      run.sceneMustMatch = true;  // --set on a resumed comparison must not be recorded unrun
      run.force = req.force || (req.resume && !run.resume);
      if (onRunStart)
        onRunStart("run " + std::to_string(out.runs.size() + 1) + "/" + std::to_string(total) +
                   ": " + backend + ", seed " + std::to_string(seed) + " -> " + run.outDir);
      auto done = executeRun(run, hooks);
      if (!done) return done.error();
      CompareRun r;
      r.backend = backend;
      r.seed = seed;
      r.dir = run.outDir;
      r.series = done->series;
      r.analysis = analyzeSeries(r.series);
      r.wallSeconds = done->wallSeconds;
      r.steps = done->steps;
      r.periodsTimed = std::max<std::int64_t>(
          0, static_cast<std::int64_t>(done->series.size()) - done->resumedRows);
      r.failure = done->failure;
      out.failed = out.failed || !done->failure.empty();
      out.interrupted = done->interrupted;
      if (seed == out.seeds.front()) out.firstSeedRuns.push_back(run.outDir);
      out.runs.push_back(std::move(r));
    }
  }
  out.table = buildCompareTable(out.runs, req.backends, out.seeds, req.quakes, req.at);
  out.markdown = compareMarkdown(out.table, context, out.runs);
  for (const auto& [name, text] :
       {std::pair<std::string, std::string>{"compare.md", out.markdown},
        {"compare.json", compareJson(out.table, context, out.runs)},
        {"psi.csv", psiLongCsv(out.runs)},
        {"psi_stats.csv", psiStatsCsv(out.runs, req.backends, req.quakes)}})
    if (Status s = writeFileAtomic(req.outDir + "/" + name, text); !s) return s.error();
  return out;
}

}  // namespace rubble::sim
