#pragma once
// Progress with an ETA on a terminal (stderr); silent when stderr is not a terminal.

#include <chrono>
#include <string>

namespace rubble::app {

class Progress {
 public:
  /// `total` units of work named `unit` ("quakes", "frames").
  Progress(std::string label, double total, std::string unit);
  ~Progress();
  /// Reports `done` units; redraws at most ~10 times a second.
  void update(double done, const std::string& extra = "");
  /// Ends the line.
  void finish();
  /// Whether output goes to a terminal.
  bool enabled() const { return enabled_; }

 private:
  std::string label_, unit_;
  double total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, lastDraw_;
};

/// "1h02m", "3m05s", "12.3s".
std::string formatDuration(double seconds);

}  // namespace rubble::app
