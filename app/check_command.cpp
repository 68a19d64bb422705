// rubble check SCENE [--set key=value ...] [--quakes N] [--no-frames]: what a run of the scene
// will cost (memory, disk, time) against what this machine has, and the scene's time-step limits
// with the margin of its dt. Every run makes the same two checks before it steps. Nothing here
// makes the pile: a scene of 10^7 grains is judged from its numbers (the stability limits need
// only the drawn radii).

#include <cstdio>
#include <memory>

#include "app/command.h"
#include "app/options.h"
#include "sim/backend.h"
#include "sim/io/run_estimate.h"
#include "sim/placement.h"
#include "sim/stability.h"
#include "sim/world.h"

namespace rubble::app {
namespace {

struct CheckArgs {
  SceneArgs scene;
  long long quakes = 50;
  bool noFrames = false;
  std::string out = ".";
};

int execute(const CheckArgs& a) {
  auto scene = loadScene(a.scene);
  if (!scene) return fail("check", scene.error());
  const sim::BackendInfo* backend = sim::findBackend(scene->backend);
  if (!backend || !backend->create)
    return fail("check",
                "backend '" + scene->backend + "' is not available" +
                    (backend ? std::string(": ") + backend->missingReason : ""),
                kExitUsage);
  sim::FramePlan plan;
  plan.enabled = !a.noFrames;
  const sim::RunEstimate estimate = sim::estimateRun(*scene, a.quakes, plan);
  const sim::MachineLimits machine = sim::probeMachine(a.out);
  const std::string why = sim::whyItDoesNotFit(estimate, machine);
  std::printf("scene '%s', backend %s, %lld quakes%s\n%s", scene->name.c_str(),
              scene->backend.c_str(), a.quakes, a.noFrames ? ", no frames" : "",
              estimate.text().c_str());
  std::printf("  machine %s memory available (%s), %s free on the disk of %s\n%s\n\n",
              sim::formatBytes(machine.memoryBytes).c_str(), machine.memorySource.c_str(),
              sim::formatBytes(machine.diskBytes).c_str(), a.out.c_str(),
              why.empty() ? "  it fits" : ("  " + why).c_str());
  const sim::GrainModel model = sim::drawGrains(*scene);
  const double rAst = scene->field.rAst > 0.0
                          ? scene->field.rAst
                          : sim::autoAsteroidRadius(model, scene->field.packingFraction);
  const double dt = scene->quake.period / static_cast<double>(sim::stepsPerPeriodOf(*scene));
  const sim::StabilityReport r = sim::analyzeStability(*scene, model, rAst);
  std::printf("dt = %g s\n\n%s\n%s\n", dt, r.table().c_str(), r.verdict().c_str());
  if (r.pastLimit && !scene->allowUnstableDt) return kExitFailure;
  return why.empty() ? kExitOk : kExitFailure;
}

}  // namespace

Action defineCheck(CLI::App& app) {
  auto a = std::make_shared<CheckArgs>();
  addSceneOptions(app, a->scene, false);
  app.add_option("--quakes", a->quakes, "quakes the estimate is for (default 50, as rubble run)")
      ->check(wholeIn(0LL, 100000000LL));
  app.add_flag("--no-frames", a->noFrames, "estimate a run without a trajectory");
  app.add_option("--out", a->out, "where the run would go, for its free disk space (default .)");
  return [a] { return execute(*a); };
}

}  // namespace rubble::app
