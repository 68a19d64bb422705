// The worker pool runs every part of a job exactly once, on any of its threads, and the parts'
// writes are visible to the caller when forEach returns.

#include "sim/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace rubble::sim {
namespace {

TEST(WorkerPool, RunsEveryPartExactlyOnce) {
  for (int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (int parts : {1, 2, 5}) {
      std::vector<std::atomic<int>> runs(parts);
      for (int job = 0; job < 500; ++job) pool.forEach(parts, [&](int p) { ++runs[p]; });
      for (int p = 0; p < parts; ++p)
        EXPECT_EQ(runs[p].load(), 500) << threads << " threads, " << parts << " parts, part " << p;
    }
  }
}

TEST(WorkerPool, PartsWritesAreVisibleWhenForEachReturns) {
  WorkerPool pool(2);
  std::vector<long> slot(4, 0);
  int mismatches = 0;
  for (int job = 1; job <= 2000; ++job) {
    pool.forEach(4, [&](int p) { slot[p] = 10L * job + p; });
    for (int p = 0; p < 4; ++p) mismatches += slot[p] != 10L * job + p;
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(WorkerPool, TheCallerTakesThePartOfAWorkerThatHasNotStartedIt) {
  // A job of one part per thread whose worker sleeps (idle between jobs for 20 ms, far past its
  // spin): waking it takes the scheduler microseconds, while the caller's own part takes none, so
  // the caller takes the worker's part instead of waiting. Before, part 1 always waited for the
  // worker, and a step beside another program waited for the scheduler every time.
  WorkerPool pool(2);
  const std::thread::id caller = std::this_thread::get_id();
  int byCaller = 0;
  for (int job = 0; job < 20; ++job) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::vector<std::atomic<int>> runs(2);
    std::thread::id ranPart1;
    pool.forEach(2, [&](int p) {
      ++runs[p];
      if (p == 1) ranPart1 = std::this_thread::get_id();
    });
    EXPECT_EQ(runs[0].load(), 1);
    EXPECT_EQ(runs[1].load(), 1);
    byCaller += ranPart1 == caller;
  }
  EXPECT_GT(byCaller, 0) << "part 1 always waited for its sleeping worker";
}

TEST(WorkerPool, ManyShortJobsRunEachPartOnceWhoeverTakesIt) {
  // Jobs so short that the caller often takes the worker's part and starts the next job while
  // the worker is still looking at the last one: a worker held up between reading a job and
  // taking its part must not take a newer job's part a second time (it did, in a first version
  // of taking: 2 threads then gave other bits than 1 under load).
  // Two spinning threads beside the pool's two make the scheduler preempt the worker at random
  // points, sometimes right between the two.
  std::atomic<bool> stop{false};
  std::vector<std::thread> hogs;
  for (int h = 0; h < 2; ++h)
    hogs.emplace_back([&] {
      while (!stop.load(std::memory_order_relaxed)) {
      }
    });
  WorkerPool pool(2);
  std::atomic<int> runs[2];
  int wrong = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1500);
  for (int job = 0; job < 2000000 && std::chrono::steady_clock::now() < until; ++job) {
    runs[0].store(0, std::memory_order_relaxed);
    runs[1].store(0, std::memory_order_relaxed);
    pool.forEach(2, [&](int p) { runs[p].fetch_add(1, std::memory_order_relaxed); });
    const int a = runs[0].load(std::memory_order_relaxed), b = runs[1].load(std::memory_order_relaxed);
    wrong += a != 1 || b != 1;
  }
  stop.store(true);
  for (auto& h : hogs) h.join();
  EXPECT_EQ(wrong, 0) << "jobs in which a part ran twice or not at all before forEach returned";
}

TEST(WorkerPool, AutomaticCountIsTheCoresButNoMoreThanUseful) {
  EXPECT_EQ(resolveThreads(3, 1), 3);  // an explicit count is kept
  EXPECT_EQ(resolveThreads(0, 1), 1);
  EXPECT_GE(resolveThreads(0, 64), 1);
  EXPECT_LE(resolveThreads(0, 64), 64);
}

}  // namespace
}  // namespace rubble::sim
