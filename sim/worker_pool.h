#pragma once
// A fixed set of threads that run one job split into parts, for the solver's steps: part 0 on
// the calling thread, parts 1.. on workers that stay alive between jobs. Made for jobs of a few
// microseconds (one time step): workers and barriers spin briefly before they sleep or yield, so
// a job starts and syncs in well under a microsecond when the cores are free. Nothing here knows
// about physics, and nothing here decides what is summed in which order: a job that gives each
// part its own data and combines them in part order gives the same bits for any number of parts.

#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace rubble::sim {

class WorkerPool {
 public:
  /// parts >= 1: the calling thread plus parts - 1 workers.
  explicit WorkerPool(int parts);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Number of parts a job is split into (typ. 1-2 on the project's machines).
  int parts() const { return parts_; }
  /// Runs job(part) for every part, part 0 on this thread; returns when all have returned.
  void run(const std::function<void(int part)>& job);
  /// Called by every part of a running job: returns once all parts have called it (the
  /// writes of each part before it are then visible to all).
  void barrier();

 private:
  void work(int part);

  int parts_;
  std::vector<std::thread> threads_;
  const std::function<void(int)>* job_ = nullptr;
  std::atomic<std::uint64_t> generation_{0};  // bumped to start a job; workers wait on it
  std::atomic<int> finished_{0};              // workers done with the current job
  std::atomic<int> arrived_{0};               // parts at the current barrier
  std::atomic<std::uint64_t> barrierRound_{0};
  std::atomic<bool> stop_{false};
};

/// The parts to use for `threads` (0 = automatic: this machine's cores, at most `useful`).
int resolveThreads(int threads, int useful);

}  // namespace rubble::sim
