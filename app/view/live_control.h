#pragma once
// What the page may ask of a live world: run, pause, step one quake, checkpoint, change a key.
// `rubble view SCENE` implements it (app/view/live_run.h); the shell's `view` offers none (the
// shell steers its own world), and the page then shows the buttons disabled.

#include <string>

#include "sim/result.h"

namespace rubble::app::view {

class LiveControl {
 public:
  virtual ~LiveControl() = default;
  /// "run", "pause", "step", "checkpoint", or "set" with `arg` "key=value". Errors explain.
  virtual sim::Status command(const std::string& verb, const std::string& arg) = 0;
  /// {"state": "running|paused|finished|failed", "quake": n, "target": n, "message": "…", …}
  virtual std::string stateJson() const = 0;
};

}  // namespace rubble::app::view
