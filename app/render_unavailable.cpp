// The picture commands and helpers when rubble is built without the renderer
// (RUBBLE_WITH_RENDER=OFF, or OSMesa, libpng, FreeType or the ffmpeg libraries missing): a
// clear error instead of a missing command.

#include <cstdio>

#include "app/command.h"
#include "app/look_options.h"

namespace rubble::app {
namespace {

const char* kWhy =
    "this rubble was built without the renderer (configure with -DRUBBLE_WITH_RENDER=ON after "
    "scripts/setup.sh installs OSMesa, libpng, FreeType and the ffmpeg libraries)";

Action unavailable(CLI::App& app, const char* name) {
  app.allow_extras();
  return [name] { return fail(name, kWhy, kExitFailure); };
}

}  // namespace

Action defineSnap(CLI::App& app) { return unavailable(app, "snap"); }
Action defineMovie(CLI::App& app) { return unavailable(app, "movie"); }

void addLookOptions(CLI::App&, LookArgs&) {}

sim::Status writeSideBySide(const std::vector<std::string>&, const std::vector<std::int64_t>&,
                            const std::string&, const std::string&) {
  return sim::Error{kWhy};
}

sim::Result<std::string> snapWorldPng(const sim::World&, const std::string&, bool, bool) {
  return sim::Error{kWhy};
}

}  // namespace rubble::app
