// rubble view RUN [RUN ...] [--port P] [--bind ADDR] [--out DIR]
// rubble view SCENE [--quakes N] [--run-dir DIR] [--set key=value] [--paused] …
// A local HTTP server with a random access token (printed in the URL, as Jupyter does) whose
// page shows the runs rendered off-screen, or a live world stepped into a run directory
// (app/view/view_server.h, app/view/live_run.h). Ctrl-C stops it; a live run is checkpointed.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "app/command.h"
#include "app/options.h"
#include "app/view/live_run.h"
#include "app/view/view_server.h"
#include "app/view_attach.h"

namespace rubble::app {
namespace {

namespace fs = std::filesystem;

struct ViewArgs {
  std::vector<std::string> inputs;
  ViewListen listen;
  long long quakes = 1000;
  std::string runDir;
  std::vector<std::string> sets;
  bool paused = false, force = false, resume = false, contacts = false;
};

bool isScene(const std::string& path) {
  return fs::is_regular_file(path) && fs::path(path).extension() == ".toml";
}

class ShellViewImpl : public ShellView {
 public:
  ShellViewImpl(std::shared_ptr<view::LiveFeed> feed, std::unique_ptr<view::ViewServer> server)
      : feed_(std::move(feed)), server_(std::move(server)) {}
  void publish(const sim::World& world, const sim::SeriesRow* row) override {
    feed_->publish(world, row);
  }
  void reset() override { feed_->reset(); }
  std::string url() const override { return server_->url(); }

 private:
  std::shared_ptr<view::LiveFeed> feed_;
  std::unique_ptr<view::ViewServer> server_;
};

view::ViewConfig configOf(const ViewListen& l) {
  view::ViewConfig c;
  c.host = l.host;
  c.port = l.port;
  c.outDir = l.outDir;
  return c;
}

int execute(const ViewArgs& a) {
  std::vector<std::shared_ptr<view::PanelSource>> sources;
  std::unique_ptr<view::LiveRun> live;
  const bool scene = a.inputs.size() == 1 && isScene(a.inputs[0]);
  std::string liveDir;
  if (scene) {
    auto def = loadScene(SceneArgs{a.inputs[0], a.sets, ""});
    if (!def) return fail("view", def.error().message, kExitUsage);
    sim::RunRequest req;
    req.scene = *def;
    req.sceneSource = a.inputs[0];
    req.outDir = a.runDir.empty() ? "runs/view-" + def->name : a.runDir;
    req.quakes = a.quakes;
    req.force = a.force;
    req.resume = a.resume;
    req.frames.contacts = a.contacts;
    liveDir = req.outDir;
    auto feed = std::make_shared<view::LiveFeed>("live", req.outDir);
    sources.push_back(feed);
    live = std::make_unique<view::LiveRun>(req, feed, a.paused);
  } else {
    if (!a.sets.empty() || a.resume || a.force)
      return fail("view", "--set, --resume and --force apply to a SCENE (a live run), not to runs",
                  kExitUsage);
    for (const std::string& run : a.inputs) {
      auto s = view::openRecordedRun(run);
      if (!s) return fail("view", s.error().message, kExitUsage);
      sources.push_back(std::move(*s));
    }
  }
  auto server = view::ViewServer::create(configOf(a.listen), sources, live.get());
  if (!server) return fail("view", server.error().message, kExitFailure);
  InterruptGuard interrupt;
  (*server)->start();
  if (live) live->start();
  std::printf("%s", viewBanner((*server)->url(), a.listen.host, (*server)->port()).c_str());
  if (live) std::printf("live run into %s (Ctrl-C stops it, checkpointed)\n", liveDir.c_str());
  std::fflush(stdout);
  while (!InterruptGuard::stop().load())
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::fprintf(stderr, "rubble view: stopping\n");
  if (live) live->stop();
  (*server)->stop();
  return kExitInterrupted;
}

}  // namespace

std::string viewBanner(const std::string& url, const std::string& host, int port) {
  std::string s = "rubble view: open " + url + "\n";
  char host_name[256] = "HOST";
  ::gethostname(host_name, sizeof host_name - 1);
  s += "  from a laptop: ssh -N -L " + std::to_string(port) + ":localhost:" + std::to_string(port) +
       " " + host_name + "   then open the URL there\n";
  if (!view::isLoopback(host))
    s += "rubble view: warning: listening on " + host +
         ", not loopback: anyone who can reach this address and has the token can see and steer "
         "the run\n";
  return s;
}

sim::Result<std::unique_ptr<ShellView>> startShellView(const ViewListen& listen) {
  auto feed = std::make_shared<view::LiveFeed>("shell", "");
  auto server = view::ViewServer::create(configOf(listen), {feed}, nullptr);
  if (!server) return server.error();
  (*server)->start();
  return std::unique_ptr<ShellView>(std::make_unique<ShellViewImpl>(feed, std::move(*server)));
}

Action defineView(CLI::App& app) {
  auto a = std::make_shared<ViewArgs>();
  app.footer(
      "usage: rubble view RUN [RUN ...] [--port 8470] [--bind 127.0.0.1]\n"
      "       rubble view SCENE [--quakes N] [--run-dir DIR] [--set key=value] [--paused]\n"
      "Prints a URL with a random access token; from a laptop, tunnel the port with ssh -L.");
  app.add_option("INPUT", a->inputs, "run directories (side by side), or one scene file (live)")
      ->required();
  app.add_option("--port", a->listen.port, "TCP port (default 8470; 0 for any free port)")
      ->check(wholeIn(0, 65535));
  app.add_option("--bind", a->listen.host,
                 "address to listen on (default 127.0.0.1; others warn: the token is the only "
                 "guard)");
  app.add_option("--out", a->listen.outDir,
                 "directory for saved pictures and movies (default rubble-view)");
  app.add_option("--quakes", a->quakes, "live: quakes to run (default 1000; more on request)")
      ->check(wholeIn(0LL, 100000000LL));
  app.add_option("--run-dir", a->runDir, "live: run directory (default runs/view-<scene name>)");
  app.add_option("--set", a->sets, "live: override a scene key (repeatable)");
  app.add_flag("--paused", a->paused, "live: wait at the first period end for the page's run");
  app.add_flag("--force", a->force, "live: replace the run directory's files");
  app.add_flag("--resume", a->resume, "live: continue the run in --run-dir");
  app.add_flag("--frames-contacts", a->contacts, "live: record contacts (force chains)");
  return [a] { return execute(*a); };
}

}  // namespace rubble::app
