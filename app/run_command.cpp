// rubble run SCENE [--quakes N] [--out DIR] [--set key=value ...] [--threads N] [--resume] [--force]
//                  [--frames-quakes 10,11 [--frames-every 0.05s]] [--frames-contacts] [--no-frames]

#include <cstdio>
#include <memory>

#include "app/command.h"
#include "app/options.h"
#include "app/progress.h"
#include "sim/io/run_directory.h"
#include "sim/io/run_loop.h"
#include "sim/world.h"

namespace rubble::app {
namespace {

struct RunArgs {
  SceneArgs scene;
  long long quakes = 50;
  std::string out;
  bool resume = false, force = false;
  double checkpointSeconds = 10.0;
  std::string framesQuakes, framesEvery = "0.05s";
  bool framesContacts = false, noFrames = false;
  bool profile = false;
  int threads = -1;  ///< --threads N (-1: not given, the scene's soft.threads)
};

sim::FramePlan framePlan(const RunArgs& a) {
  sim::FramePlan plan;
  plan.enabled = !a.noFrames;
  plan.contacts = a.framesContacts;
  if (!a.framesQuakes.empty()) {
    plan.quakes = *sim::parseQuakeList(a.framesQuakes, "--frames-quakes");  // checked by CLI11
    plan.everySeconds = *sim::parseSeconds(a.framesEvery, "--frames-every");
  }
  return plan;
}

void printSeries(const std::vector<sim::SeriesRow>& rows) {
  if (rows.empty()) return;
  std::printf("quake  time[s]      psi      Psi   kinetic[J]  contacts\n");
  const std::size_t stride = rows.size() > 60 ? rows.size() / 50 : 1;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i % stride != 0 && i + 1 != rows.size()) continue;
    const auto& r = rows[i];
    std::printf("%5lld %8.1f %8.5f %8.5f %12.4e %9lld\n", static_cast<long long>(r.quake), r.time,
                r.psi, r.bigPsi, r.kinetic, static_cast<long long>(r.contacts));
  }
}

int execute(const RunArgs& a) {
  sim::RunRequest req;
  req.resume = a.resume;
  req.force = a.force && !a.resume;
  req.ignoreEstimate = a.force;
  req.quakes = a.quakes;
  req.checkpointSeconds = a.checkpointSeconds;
  req.frames = framePlan(a);
  req.profile = a.profile;
  req.threads = a.threads;
  if (a.resume) {
    if (a.out.empty() || !a.scene.path.empty() || !a.scene.sets.empty() || !a.scene.backend.empty())
      return fail("run",
                  "--resume takes --out DIR and no SCENE, --set or --backend: the checkpoint "
                  "holds the scene",
                  kExitUsage);
    req.outDir = a.out;
  } else {
    SceneArgs sceneArgs = a.scene;
    if (a.threads >= 0) sceneArgs.sets.push_back("soft.threads=" + std::to_string(a.threads));
    auto scene = loadScene(sceneArgs);
    if (!scene) return fail("run", scene.error().message, kExitUsage);
    req.scene = *scene;
    req.sceneSource = a.scene.path;
    req.outDir = a.out.empty() ? sim::defaultRunDir(scene->name) : a.out;
  }
  InterruptGuard interrupt;
  InterruptGuard::exitAtOnce(true);  // until the first step: a signal within a second at any size
  std::unique_ptr<Progress> bar;
  sim::RunHooks hooks;
  hooks.stop = &InterruptGuard::stop();
  hooks.onStepping = [] { InterruptGuard::exitAtOnce(false); };
  hooks.onWarning = [](const std::string& m) {
    std::fprintf(stderr, "rubble run: warning: %s\n", m.c_str());
  };
  hooks.onEstimate = [](const sim::RunEstimate& e) {
    std::printf("%s", e.text().c_str());
    std::fflush(stdout);
  };
  hooks.onPeriodEnd = [&](const sim::SeriesRow& row, const sim::World& world) {
    if (!bar)
      bar = std::make_unique<Progress>(world.scene().name, static_cast<double>(a.quakes), "quakes");
    char extra[64];
    std::snprintf(extra, sizeof extra, "Psi %.3f", row.bigPsi);
    bar->update(static_cast<double>(row.quake), extra);
  };
  auto out = sim::executeRun(req, hooks);
  if (bar) bar->finish();
  if (!out) return fail("run", out.error());
  printSeries(out->series);
  std::printf("%s: %lld steps in %.2f s wall (%.2f us/step); files in %s\n",
              out->completed ? "completed" : (out->interrupted ? "interrupted" : "stopped"),
              static_cast<long long>(out->steps), out->wallSeconds, out->usPerStep(),
              req.outDir.c_str());
  if (a.profile)
    std::printf("\nwhere the time went (--profile):\n%s", out->profile.table().c_str());
  if (!out->failure.empty()) {
    std::fprintf(
        stderr,
        "rubble run: health check failed: %s\nseries so far and summary written to %s; %s\n",
        out->failure.c_str(), req.outDir.c_str(),
        out->checkpointed
            ? "checkpoint.bin holds the last period end before it (rubble run --resume)"
            : "it failed before its first period end, so there is no checkpoint");
    return kExitFailure;
  }
  return out->interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace

Action defineRun(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  app.footer(
      "usage: rubble run SCENE [options]\n       rubble run --resume --out DIR [--quakes N]");
  addSceneOptions(app, a->scene, true);
  app.add_option("--quakes", a->quakes, "quakes to run after the initial collapse (default 50)")
      ->check(wholeIn(0LL, 100000000LL));
  app.add_option("--out", a->out, "run directory (default runs/<scene name>)");
  auto* resume =
      app.add_flag("--resume", a->resume, "continue the run in --out from its checkpoint");
  app.add_flag("--force", a->force,
               "replace an existing run in --out, and run even when the estimate (rubble check) "
               "exceeds this machine's memory, disk or file-size limit");
  app.add_option("--checkpoint-seconds", a->checkpointSeconds,
                 "wall seconds between checkpoints (default 10)")
      ->check(numberIn(0.0, 1e6));
  auto* fq = app.add_option("--frames-quakes", a->framesQuakes,
                            "also record frames through these quakes: 10,11 or 10-12")
                 ->check(quakeListCheck());
  auto* fe =
      app.add_option("--frames-every", a->framesEvery, "interval of those frames (default 0.05s)")
          ->check(durationCheck());
  fe->needs(fq);
  auto* fc = app.add_flag("--frames-contacts", a->framesContacts,
                          "record contact forces with every frame (force chains)");
  auto* nf =
      app.add_flag("--no-frames", a->noFrames, "record no trajectory (then no pictures or movies)");
  nf->excludes(fq)->excludes(fc);
  app.add_flag("--profile", a->profile,
               "time every stage of the step (neighbour list, contacts, integration, "
               "observation) and print the table");
  app.add_option("--threads", a->threads,
                 "threads the soft solver steps on, the same as --set soft.threads=N (default: "
                 "the scene's soft.threads, 1 unless it says otherwise; 0 = automatic: a thread "
                 "per 4000 grains, at most every core). Any number gives the same bits. Use 1 "
                 "when several runs share the machine (a sweep): two 1-thread runs give more "
                 "than one 2-thread run. Also on --resume")
      ->check(wholeIn(0LL, 1024LL));
  // A resumed run records as it started: the trajectory holds the recording plan.
  for (CLI::Option* o : {fq, fe, fc, nf}) resume->excludes(o);
  return [a] { return execute(*a); };
}

}  // namespace rubble::app
