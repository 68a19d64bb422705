#pragma once
// A fixed set of threads for the solver's steps: a job is a number of parts, each run exactly once.
// Made for jobs of a few microseconds (half a time step): workers spin briefly before they sleep,
// so a job starts in well under a microsecond when the cores are free. A job of one part per
// thread runs part t on thread t (the caller is thread 0), every time, so that a part's grains
// stay in one core's cache from step to step: when parts were claimed by whichever thread came
// first, they wandered between the cores with their data, and two threads were slower than one
// (docs/PERFORMANCE.md). A part is only its thread's if that thread takes it in time: once the
// caller has run its own part it takes every part whose thread has not started it yet (a worker
// asleep or descheduled on a loaded machine), so that a step never waits for the scheduler to
// run a worker; before, it did, and a run on 2 threads beside another program went ~25× slower.
// Any other job's parts are claimed by whichever thread comes first, the calling thread
// included. Nothing here decides what is summed in which order: a job whose parts each write
// their own data, combined afterwards in part order, gives the same bits on any number of threads
// and whichever thread runs which part.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

namespace rubble::sim {

class WorkerPool {
 public:
  /// threads >= 1: the calling thread plus threads - 1 workers.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Threads that run parts (typ. 1-2 on the project's machines).
  int threads() const { return threads_; }
  /// Runs job(part) once for every part in [0, parts), in any order and on any thread; returns
  /// when all have returned (their writes are then visible to the caller).
  void forEach(int parts, const std::function<void(int part)>& job);

 private:
  void work(int self);
  // Claims and runs parts of job `generation` until none is left.
  void claimParts(std::uint32_t generation);
  // Takes part p of the one-part-per-thread job `generation`: true for the one thread that does.
  bool take(int part, std::uint32_t generation);

  int threads_;
  std::vector<std::thread> workers_;
  const std::function<void(int)>* job_ = nullptr;
  int parts_ = 0;
  std::atomic<std::uint64_t> claim_{0};  // job generation << 32 | next part to claim (or kFixed)
  std::atomic<int> done_{0};                  // parts finished in the current job
  std::atomic<std::uint32_t> generation_{0};  // bumped per job; idle workers sleep on it
  std::atomic<bool> stop_{false};
  std::unique_ptr<std::atomic<std::uint32_t>[]> taken_;  // per part: the job that took it last
};

/// Threads to use for `threads` (0 = automatic: this machine's cores, at most `useful`).
int resolveThreads(int threads, int useful);

}  // namespace rubble::sim
