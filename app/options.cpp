#include "app/options.h"

#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>

#include <unistd.h>

#include "sim/io/frame_plan.h"
#include "sim/io/scene_io.h"

namespace rubble::app {
namespace {

std::atomic<bool> gStop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

std::atomic<bool> gImmediate{false};
static_assert(std::atomic<bool>::is_always_lock_free, "read in a signal handler");

void onSignal(int) {
  if (gImmediate.load()) {
    // Still setting up (making or reading a pile of any size): nothing is worth keeping yet, and
    // every file is written so that a kill at any moment leaves it whole (docs/FORMATS.md).
    static const char msg[] = "\nrubble: interrupted before the first step; nothing to keep\n";
    (void)!::write(2, msg, sizeof msg - 1);
    std::_Exit(130);
  }
  if (gStop.load()) std::_Exit(130);  // second signal: leave now (files stay as last written)
  gStop.store(true);
}

}  // namespace

void addSceneOptions(CLI::App& app, SceneArgs& args, bool withBackend) {
  app.add_option("SCENE", args.path, "scene file (TOML; rubble keys lists every key)");
  app.add_option("--set", args.sets, "override a scene key: --set contact.mu=0.5 (repeatable)")
      ->allow_extra_args(false);
  if (withBackend)
    app.add_option("--backend", args.backend, "physics backend, same as --set backend=NAME");
}

sim::Result<sim::SceneDef> loadScene(const SceneArgs& args) {
  if (args.path.empty()) return sim::Error{"expected a SCENE file (see --help)"};
  auto scene = sim::loadScene(args.path);
  if (!scene) return scene;
  std::vector<std::string> sets = args.sets;
  if (!args.backend.empty()) sets.push_back("backend=" + args.backend);
  for (const std::string& s : sets)
    if (sim::Status st = sim::applyOverride(*scene, s); !st) return st.error();
  return scene;
}

CLI::Validator wholeIn(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || errno == ERANGE)
          return "'" + sim::abbreviate(text) + "' is not a whole number in " + range;
        if (v < lo || v > hi) return sim::abbreviate(text) + " is outside " + range;
        return std::string();
      },
      "INT in " + range);
}

CLI::Validator numberIn(double lo, double hi) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%g, %g]", lo, hi);
  const std::string range = buf;
  return CLI::Validator(
      [lo, hi, range](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v))
          return "'" + sim::abbreviate(text) + "' is not a number in " + range;
        if (v < lo || v > hi) return sim::abbreviate(text) + " is outside " + range;
        return std::string();
      },
      "NUMBER in " + range);
}

CLI::Validator quakeListCheck() {
  return CLI::Validator(
      [](std::string& text) {
        auto list = sim::parseQuakeList(text, "quake list");
        return list ? std::string() : list.error().message;
      },
      "QUAKES");
}

CLI::Validator durationCheck() {
  return CLI::Validator(
      [](std::string& text) {
        auto v = sim::parseSeconds(text, "duration");
        return v ? std::string() : v.error().message;
      },
      "SECONDS");
}

InterruptGuard::InterruptGuard() {
  gStop.store(false);
  oldInt_ = std::signal(SIGINT, onSignal);
  oldTerm_ = std::signal(SIGTERM, onSignal);
}

void InterruptGuard::exitAtOnce(bool yes) { gImmediate.store(yes); }

InterruptGuard::~InterruptGuard() {
  gImmediate.store(false);
  std::signal(SIGINT, oldInt_);
  std::signal(SIGTERM, oldTerm_);
}

const std::atomic<bool>& InterruptGuard::stop() { return gStop; }

void InterruptGuard::clear() { gStop.store(false); }

}  // namespace rubble::app
