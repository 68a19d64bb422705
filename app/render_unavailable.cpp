// The picture commands and helpers when rubble is built without the renderer
// (RUBBLE_WITH_RENDER=OFF, or OSMesa, libpng, FreeType or the ffmpeg libraries missing): a
// clear error instead of a missing command.

#include <cstdio>

#include "app/command.h"
#include "app/look_options.h"
#include "app/view_attach.h"
#include "app/world_movie.h"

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
Action defineView(CLI::App& app) { return unavailable(app, "view"); }

sim::Result<std::unique_ptr<ShellView>> startShellView(const ViewListen&) {
  return sim::Error{kWhy};
}

sim::Result<std::unique_ptr<WorldMovie>> startWorldMovie(const std::string&, int, int, int) {
  return sim::Error{kWhy};
}

std::string viewBanner(const std::string&, const std::string&, int) { return ""; }

void addLookOptions(CLI::App&, LookArgs&) {}

sim::Status writeSideBySide(const std::vector<std::string>&, const std::vector<std::int64_t>&,
                            const std::string&, const std::string&) {
  return sim::Error{kWhy};
}

sim::Result<std::string> snapWorldPng(const sim::World&, const std::string&, bool, bool) {
  return sim::Error{kWhy};
}

}  // namespace rubble::app
