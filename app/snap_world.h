#pragma once
// A picture of a World as it is now (the interactive shell's `snap`), through the same figure
// layout and renderer as `rubble snap`. Without the renderer it returns a clear error.

#include <string>

#include "sim/result.h"
#include "sim/world.h"

namespace rubble::app {

/// Renders one panel of `world` (orientation marks if `marks`, force chains if `chains`) to a
/// PNG at `path`; returns the image size as "WxH".
sim::Result<std::string> snapWorld(const sim::World& world, const std::string& path, bool marks,
                                   bool chains);

}  // namespace rubble::app
