#pragma once
// `rubble view SCENE`: a World stepped into a normal run directory by sim::executeRun on a
// background thread, while the page shows each period end as it comes and steers it: pause
// (the run waits inside its period-end hook), run, step one quake, checkpoint, change a key
// that may change mid-run. A checkpoint or a change stops the run at the period end (which
// writes series, summary and checkpoint as any interrupted run does) and resumes it from the
// checkpoint, so afterwards the directory is what `rubble run` and `--resume` would have made.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/view/live_control.h"
#include "app/view/panel_source.h"
#include "sim/io/run_loop.h"

namespace rubble::app::view {

class LiveRun : public LiveControl {
 public:
  /// `request` as `rubble run` would make it; frames go to `feed`. Paused at the first period
  /// end when `startPaused`.
  LiveRun(sim::RunRequest request, std::shared_ptr<LiveFeed> feed, bool startPaused);
  /// Stops the run (checkpointed) and joins its thread.
  ~LiveRun() override;

  /// Starts stepping on a background thread.
  void start();
  /// Asks the run to stop at its next period end (checkpointed) and waits for it.
  void stop();
  /// Blocks until the run finished, failed or was stopped.
  void wait();

  sim::Status command(const std::string& verb, const std::string& arg) override;
  std::string stateJson() const override;

 private:
  void loop();
  void onPeriodEnd(const sim::SeriesRow& row, const sim::World& world);
  sim::Status applyChange(const std::string& assignment);
  void applyPending(std::unique_lock<std::mutex>& lock);
  bool waitBetweenRuns(std::unique_lock<std::mutex>& lock);

  sim::RunRequest request_;
  std::shared_ptr<LiveFeed> feed_;
  std::atomic<bool> stopFlag_{false};  // RunHooks::stop: checkpoint and return
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::string state_ = "starting";  // starting | running | paused | finished | failed | stopped
  bool paused_ = false;
  bool quitting_ = false;
  bool checkpointWanted_ = false;
  bool finished_ = false;  // the quakes asked for are done; "run" or "step" asks for more
  long stepsLeft_ = -1;  // quakes until the next pause; -1: none planned
  std::vector<std::string> pendingSets_;
  std::vector<std::string> changes_;  // "quake 12: contact.friction=0.5", applied
  std::string message_;
  std::int64_t quake_ = -1;
  std::thread thread_;
};

}  // namespace rubble::app::view
