#pragma once
// The viewer's HTTP server (Debian's cpp-httplib): the page, frames rendered off-screen to the
// browser's size, the runs' series, saved pictures and movies, the runs' own files and the live
// controls. Every request needs the access token (query `token`, header X-Rubble-Token, or the
// cookie the first page load sets): without it, 403. Routes and their parameters:
// docs/VIEWER.md.

#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/view/live_control.h"
#include "app/view/panel_source.h"
#include "sim/result.h"

namespace rubble::app::view {

/// Where and how the server listens.
struct ViewConfig {
  std::string host = "127.0.0.1";      ///< bind address; loopback unless asked
  int port = 8470;                     ///< TCP port; 0 takes any free one
  std::string outDir = "rubble-view";  ///< saved pictures and movies go here
  std::string token;                   ///< access token; "" makes a new random one
  int threads = 8;                     ///< request threads (concurrent clients)
};

/// True for 127.0.0.0/8, ::1 and "localhost".
bool isLoopback(const std::string& host);

class ViewServer {
 public:
  /// Binds the port and prepares the renderer. Errors: port taken, no renderer, no output dir.
  static sim::Result<std::unique_ptr<ViewServer>> create(
      const ViewConfig& config, std::vector<std::shared_ptr<PanelSource>> sources,
      LiveControl* live = nullptr);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  /// The port bound (the one asked, or the free one found for 0).
  int port() const;
  /// The access token.
  const std::string& token() const;
  /// "http://HOST:PORT/?token=TOKEN".
  std::string url() const;
  /// Answers requests until stop() (blocks).
  void serve();
  /// serve() on a background thread.
  void start();
  /// Stops answering; returns once the server thread, if any, has ended.
  void stop();
  /// Frames rendered and encoded so far (the rest came from the cache).
  std::uint64_t framesRendered() const;

 private:
  struct Impl;
  explicit ViewServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  std::thread thread_;
};

}  // namespace rubble::app::view
