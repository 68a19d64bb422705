// rubble keys [--markdown]: every scene key with its default, unit, range and meaning.

#include <cstdio>
#include <memory>

#include "app/command.h"
#include "sim/io/scene_io.h"
#include "sim/io/scene_params.h"

namespace rubble::app {
namespace {

int execute(bool markdown) {
  if (!markdown) {
    std::fputs(sim::formatScene(sim::SceneDef{}).c_str(), stdout);
    return kExitOk;
  }
  std::fputs(sim::sceneKeysMarkdown().c_str(), stdout);
  return kExitOk;
}

}  // namespace

Action defineKeys(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  app.add_flag("--markdown", *markdown, "a markdown table (docs/SCENE.md)");
  return [markdown] { return execute(*markdown); };
}

}  // namespace rubble::app
