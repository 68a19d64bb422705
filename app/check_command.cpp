// rubble check SCENE [--set key=value ...]: the scene's time-step limits (every run does the same
// check before it steps) and whether its dt is stable, close to a limit, or past one.

#include <cstdio>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/scene_args.h"
#include "sim/stability.h"
#include "sim/world.h"

namespace rubble::app {

int checkCommand(const std::vector<std::string>& argv) {
  const std::vector<OptionSpec> specs = {
      {"set", true, true, "override a scene key (repeatable)"},
      {"help", false, false, "show this help"},
  };
  Args parsed;
  if (auto exit = parseCommand("check", specs, argv,
                               "usage: rubble check SCENE [--set key=value ...]\n", parsed))
    return *exit;
  const Args* args = &parsed;
  if (args->positional.size() != 1) {
    std::fprintf(stderr, "rubble check: expected one SCENE file (see --help)\n");
    return kExitUsage;
  }
  auto scene = loadSceneWithOverrides(args->positional[0], args->all("set"));
  if (!scene) {
    std::fprintf(stderr, "rubble check: %s\n", scene.error().message.c_str());
    return kExitUsage;
  }
  auto world = sim::World::create(*scene);
  if (!world) {
    std::fprintf(stderr, "rubble check: %s\n", world.error().message.c_str());
    return kExitUsage;
  }
  const sim::StabilityReport r = sim::analyzeStability(*scene, (*world)->model(), (*world)->rAst());
  std::printf("scene '%s', backend %s, dt = %g s\n\n%s\n%s\n", scene->name.c_str(),
              scene->backend.c_str(), (*world)->dt(), r.table().c_str(), r.verdict().c_str());
  if (r.pastLimit) return scene->allowUnstableDt ? kExitOk : kExitFailure;
  return kExitOk;
}

}  // namespace rubble::app
