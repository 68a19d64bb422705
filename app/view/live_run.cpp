#include "app/view/live_run.h"

#include <chrono>
#include <ctime>
#include <fstream>

#include "app/world_change.h"
#include "sim/io/atomic_file.h"
#include "sim/io/checkpoint.h"
#include "sim/io/json.h"
#include "sim/io/run_directory.h"
#include "sim/io/scene_io.h"

namespace rubble::app::view {

LiveRun::LiveRun(sim::RunRequest request, std::shared_ptr<LiveFeed> feed, bool startPaused)
    : request_(std::move(request)), feed_(std::move(feed)), paused_(startPaused) {}

LiveRun::~LiveRun() { stop(); }

void LiveRun::start() {
  thread_ = std::thread([this] { loop(); });
}

void LiveRun::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quitting_ = true;
  }
  stopFlag_ = true;
  wake_.notify_all();
  wait();
}

void LiveRun::wait() {
  if (thread_.joinable()) thread_.join();
}

void LiveRun::onPeriodEnd(const sim::SeriesRow& row, const sim::World& world) {
  feed_->publish(world, &row);
  std::unique_lock<std::mutex> lock(mutex_);
  quake_ = row.quake;
  if (stepsLeft_ > 0 && --stepsLeft_ == 0) {
    paused_ = true;
    stepsLeft_ = -1;
  }
  state_ = paused_ ? "paused" : "running";
  // Paused: the run waits here, at a period end, until the page asks for something.
  wake_.wait(lock, [&] {
    return !paused_ || quitting_ || checkpointWanted_ || !pendingSets_.empty() || stepsLeft_ > 0;
  });
  if (quitting_ || checkpointWanted_ || !pendingSets_.empty()) stopFlag_ = true;
  if (!paused_) state_ = "running";
}

sim::Status LiveRun::applyChange(const std::string& assignment) {
  // Between two invocations of the run loop: the checkpoint holds the period end just reached;
  // the changed world replaces it, and the resumed run continues from there.
  const sim::RunFiles files(request_.outDir);
  auto bytes = sim::readFile(files.checkpoint());
  if (!bytes) return bytes.error();
  auto cp = sim::decodeCheckpoint(*bytes, files.checkpoint());
  if (!cp) return cp.error();
  auto changed = changedWorld(*cp->world, assignment);
  if (!changed) return changed.error();
  if (sim::Status s = sim::writeFileAtomic(files.checkpoint(),
                                           sim::encodeCheckpoint(**changed, cp->seriesRows));
      !s)
    return s;
  // scene.toml describes the physics the run continues with (a resume refuses a scene file that
  // differs from its checkpoint's); log.txt keeps which quakes ran with the earlier value.
  if (sim::Status s = sim::writeFileAtomic(files.scene(), sim::formatScene((*changed)->scene()));
      !s)
    return s;
  // The change goes into the run's log beside the run loop's own lines, so the directory says
  // which quakes ran with which value.
  std::ofstream log(files.log(), std::ios::app);
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", std::localtime(&now));
  log << stamp << " view: set " << assignment << " after quake " << cp->world->period() << "\n";
  return sim::okStatus();
}

void LiveRun::applyPending(std::unique_lock<std::mutex>& lock) {
  std::vector<std::string> sets;
  sets.swap(pendingSets_);
  for (const std::string& s : sets) {
    lock.unlock();
    const sim::Status applied = applyChange(s);
    lock.lock();
    if (applied)
      changes_.push_back("quake " + std::to_string(quake_) + ": " + s);
    else
      message_ = "set " + s + ": " + applied.error().message;
  }
}

bool LiveRun::waitBetweenRuns(std::unique_lock<std::mutex>& lock) {
  // The run loop has returned at a period end and written its checkpoint: a checkpoint asked
  // for is on disk, a change goes into it; a paused (or finished) run waits here, so neither
  // moves it on by a quake.
  while (true) {
    if (quitting_) return false;
    if (checkpointWanted_) {
      checkpointWanted_ = false;
      message_ = "checkpoint written at quake " + std::to_string(quake_);
    }
    if (!pendingSets_.empty()) applyPending(lock);
    if (!paused_ || stepsLeft_ > 0) break;
    state_ = finished_ ? "finished" : "paused";
    wake_.wait(lock, [&] {
      return quitting_ || !paused_ || stepsLeft_ > 0 || checkpointWanted_ ||
             !pendingSets_.empty();
    });
  }
  if (finished_) {
    // Done with the quakes asked for: "run" or "step" asks for more.
    request_.quakes += stepsLeft_ > 0 ? stepsLeft_ : 100;
    finished_ = false;
  }
  stopFlag_ = false;
  return true;
}

void LiveRun::loop() {
  bool resume = false;
  while (true) {
    if (resume) {
      std::unique_lock<std::mutex> lock(mutex_);
      if (!waitBetweenRuns(lock)) {
        state_ = "stopped";
        return;
      }
    }
    sim::RunRequest r = request_;
    r.resume = resume;
    if (resume) r.force = false;
    sim::RunHooks hooks;
    hooks.onPeriodEnd = [this](const sim::SeriesRow& row, const sim::World& w) {
      onPeriodEnd(row, w);
    };
    hooks.stop = &stopFlag_;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      state_ = paused_ ? "paused" : "running";
    }
    auto out = sim::executeRun(r, hooks);
    std::lock_guard<std::mutex> lock(mutex_);
    if (!out || !out->failure.empty()) {
      state_ = "failed";
      message_ = out ? out->failure : out.error().message;
      return;
    }
    resume = true;
    if (out->completed) {
      state_ = "finished";
      message_ = "completed " + std::to_string(request_.quakes) + " quakes";
      paused_ = true;
      finished_ = true;
    }
  }
}

sim::Status LiveRun::command(const std::string& verb, const std::string& arg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (state_ == "failed" || state_ == "stopped")
      return sim::Error{"the run has " + state_ + (message_.empty() ? "" : ": " + message_)};
    if (verb == "run") {
      paused_ = false;
      stepsLeft_ = -1;
    } else if (verb == "pause") {
      paused_ = true;
    } else if (verb == "step") {
      paused_ = true;
      stepsLeft_ = 1;
    } else if (verb == "checkpoint") {
      checkpointWanted_ = true;
    } else if (verb == "set") {
      if (arg.find('=') == std::string::npos)
        return sim::Error{"set needs key=value, e.g. contact.mu=0.5"};
      // Refused now what is refused anyway (unknown key, bad value, the grains' own keys);
      // the rest is applied at the next period end.
      if (sim::Status s = checkChange(request_.scene, arg); !s) return s;
      pendingSets_.push_back(arg);
    } else {
      return sim::Error{"unknown live command '" + verb + "'"};
    }
  }
  wake_.notify_all();
  return sim::okStatus();
}

std::string LiveRun::stateJson() const {
  std::lock_guard<std::mutex> lock(mutex_);
  sim::Json j;
  j["state"] = state_;
  j["quake"] = quake_;
  j["target"] = request_.quakes;
  j["dir"] = request_.outDir;
  j["message"] = message_;
  j["changes"] = changes_;
  j["pending"] = pendingSets_.size() + (checkpointWanted_ ? 1 : 0);
  return j.dump();
}

}  // namespace rubble::app::view
