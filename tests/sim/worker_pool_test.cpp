// The worker pool runs every part of a job exactly once, on any of its threads, and the parts'
// writes are visible to the caller when forEach returns.

#include "sim/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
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

TEST(WorkerPool, AutomaticCountIsTheCoresButNoMoreThanUseful) {
  EXPECT_EQ(resolveThreads(3, 1), 3);  // an explicit count is kept
  EXPECT_EQ(resolveThreads(0, 1), 1);
  EXPECT_GE(resolveThreads(0, 64), 1);
  EXPECT_LE(resolveThreads(0, 64), 64);
}

}  // namespace
}  // namespace rubble::sim
