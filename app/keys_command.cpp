// rubble keys: every scene key with its default, unit, range and meaning.

#include <cstdio>

#include "app/commands.h"
#include "sim/scene.h"
#include "sim/scene_io.h"

namespace rubble::app {

int keysCommand(const std::vector<std::string>& args) {
  if (!args.empty()) {
    std::fprintf(stderr, "rubble keys takes no arguments\n");
    return kExitUsage;
  }
  std::fputs(sim::formatScene(sim::SceneDef{}).c_str(), stdout);
  return kExitOk;
}

}  // namespace rubble::app
