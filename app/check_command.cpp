// rubble check SCENE [--set key=value ...]: the scene's time-step limits (every run does the same
// check before it steps) and whether its dt is stable, close to a limit, or past one.

#include <cstdio>
#include <memory>

#include "app/command.h"
#include "app/options.h"
#include "sim/stability.h"
#include "sim/world.h"

namespace rubble::app {
namespace {

int execute(const SceneArgs& args) {
  auto scene = loadScene(args);
  if (!scene) return fail("check", scene.error().message, kExitUsage);
  auto world = sim::World::create(*scene);
  if (!world) return fail("check", world.error().message, kExitUsage);
  const sim::StabilityReport r = sim::analyzeStability(*scene, (*world)->model(), (*world)->rAst());
  std::printf("scene '%s', backend %s, dt = %g s\n\n%s\n%s\n", scene->name.c_str(),
              scene->backend.c_str(), (*world)->dt(), r.table().c_str(), r.verdict().c_str());
  if (r.pastLimit) return scene->allowUnstableDt ? kExitOk : kExitFailure;
  return kExitOk;
}

}  // namespace

Action defineCheck(CLI::App& app) {
  auto a = std::make_shared<SceneArgs>();
  addSceneOptions(app, *a, false);
  return [a] { return execute(*a); };
}

}  // namespace rubble::app
