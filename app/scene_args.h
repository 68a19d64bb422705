#pragma once
// Loading a scene from the command line: SCENE path plus --set key=value overrides.

#include <string>
#include <vector>

#include "sim/result.h"
#include "sim/scene.h"

namespace rubble::app {

/// Loads `path` and applies every "key=value" in `sets` in order.
sim::Result<sim::SceneDef> loadSceneWithOverrides(const std::string& path,
                                                  const std::vector<std::string>& sets);

}  // namespace rubble::app
