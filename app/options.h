#pragma once
// Option groups several commands share, declared once: the scene (SCENE, --set, --backend), and
// checks for quake lists and durations. Each command's file declares only its own options.

#include <CLI/CLI.hpp>

#include <atomic>
#include <string>
#include <vector>

#include "sim/result.h"
#include "sim/scene.h"

namespace rubble::app {

/// SCENE plus --set overrides (and --backend when offered).
struct SceneArgs {
  std::string path;               ///< scene file
  std::vector<std::string> sets;  ///< "section.key=value", applied in order
  std::string backend;            ///< --backend NAME, "" when not given
};
/// Declares SCENE (positional), --set (repeatable) and, when `withBackend`, --backend.
void addSceneOptions(CLI::App& app, SceneArgs& args, bool withBackend);
/// Loads the scene and applies the overrides (--backend last).
sim::Result<sim::SceneDef> loadScene(const SceneArgs& args);

/// Validator of a whole number in [lo, hi]: names the text when it is no number at all.
CLI::Validator wholeIn(long long lo, long long hi);
/// Validator of a number in [lo, hi].
CLI::Validator numberIn(double lo, double hi);
/// Validator of a quake list "10,11,20-25".
CLI::Validator quakeListCheck();
/// Validator of a duration "0.05s".
CLI::Validator durationCheck();

/// Installs SIGINT/SIGTERM handlers for its lifetime that set `stop()`; a second signal exits at
/// once (130) with the files as last written. The previous handlers come back on destruction.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  /// The flag the library polls (RunHooks::stop).
  static const std::atomic<bool>& stop();
  /// Clears it (the shell returns to its prompt after Ctrl-C).
  static void clear();
  /// While set, a signal exits at once (130) instead of setting `stop()`: for the setup of a
  /// run (RunHooks::onStepping ends it), when a pile of 10^7 grains can take longer than a
  /// second to make or read and there is nothing yet to keep.
  static void exitAtOnce(bool yes);

 private:
  void (*oldInt_)(int) = nullptr;
  void (*oldTerm_)(int) = nullptr;
};

}  // namespace rubble::app
