// snap and movie when rubble is built without the renderer (RUBBLE_WITH_RENDER=OFF, or OSMesa,
// libpng, FreeType or the ffmpeg libraries missing): a clear error instead of a missing command.

#include <cstdio>

#include "app/commands.h"
#include "app/snap_world.h"

namespace rubble::app {
namespace {

int unavailable(const char* command) {
  std::fprintf(stderr,
               "rubble %s: this rubble was built without the renderer (configure with "
               "-DRUBBLE_WITH_RENDER=ON after scripts/setup.sh installs OSMesa, libpng, "
               "FreeType and the ffmpeg libraries)\n",
               command);
  return kExitFailure;
}

}  // namespace

int snapCommand(const std::vector<std::string>&) { return unavailable("snap"); }
int movieCommand(const std::vector<std::string>&) { return unavailable("movie"); }

sim::Result<std::string> snapWorld(const sim::World&, const std::string&, bool, bool) {
  return sim::Error{
      "this rubble was built without the renderer (configure with "
      "-DRUBBLE_WITH_RENDER=ON)"};
}

}  // namespace rubble::app
