#include "app/scene_args.h"

#include "sim/io/scene_io.h"

namespace rubble::app {

sim::Result<sim::SceneDef> loadSceneWithOverrides(const std::string& path,
                                                  const std::vector<std::string>& sets) {
  auto scene = sim::loadScene(path);
  if (!scene) return scene;
  for (const std::string& s : sets)
    if (sim::Status st = sim::applyOverride(*scene, s); !st) return st.error();
  return scene;
}

}  // namespace rubble::app
