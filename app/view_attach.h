#pragma once
// The browser view of the shell's world (`view` in `rubble shell`): the shell publishes its world
// after every command that steps it, and the page shows it as `rubble view` shows a run. Built
// with the renderer (app/view_command.cpp) or without it (app/render_unavailable.cpp: an error).

#include <memory>
#include <string>

#include "sim/analysis/series.h"
#include "sim/result.h"
#include "sim/world.h"

namespace rubble::app {

/// Where the viewer listens.
struct ViewListen {
  std::string host = "127.0.0.1";      ///< --bind
  int port = 8470;                     ///< --port; 0 for any free port
  std::string outDir = "rubble-view";  ///< saved pictures and movies
};

class ShellView {
 public:
  virtual ~ShellView() = default;
  /// Shows the world as it is now; `row` is its period end's series row, when it is one.
  virtual void publish(const sim::World& world, const sim::SeriesRow* row) = 0;
  /// Forgets what was shown (the shell loaded a new world).
  virtual void reset() = 0;
  /// The URL with its token.
  virtual std::string url() const = 0;
};

/// Starts the server on a background thread; the shell's prompt stays usable.
sim::Result<std::unique_ptr<ShellView>> startShellView(const ViewListen& listen);
/// The lines printed when a viewer starts: the URL, the ssh -L line, a warning off loopback.
std::string viewBanner(const std::string& url, const std::string& host, int port);

}  // namespace rubble::app
