// The worker pool runs every part of a job once, and its barrier makes each part's writes
// before it visible to all parts after it.

#include "sim/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace rubble::sim {
namespace {

TEST(WorkerPool, RunsEveryPartOnceAndReturnsWhenAllAreDone) {
  for (int parts : {1, 2, 3}) {
    WorkerPool pool(parts);
    EXPECT_EQ(pool.parts(), parts);
    std::vector<int> runs(parts, 0);
    for (int job = 0; job < 1000; ++job) pool.run([&](int p) { ++runs[p]; });
    for (int p = 0; p < parts; ++p) EXPECT_EQ(runs[p], 1000) << parts << " parts, part " << p;
  }
}

TEST(WorkerPool, BarrierPublishesEveryPartsWrites) {
  const int parts = 3;
  WorkerPool pool(parts);
  std::vector<long> slot(parts, 0);
  std::atomic<int> mismatches{0};
  for (int job = 0; job < 500; ++job)
    pool.run([&](int p) {
      for (int round = 0; round < 4; ++round) {
        slot[p] = 1000L * job + round;
        pool.barrier();
        for (int q = 0; q < parts; ++q)
          if (slot[q] != 1000L * job + round) ++mismatches;
        pool.barrier();  // nobody writes the next round before everyone has read this one
      }
    });
  EXPECT_EQ(mismatches.load(), 0);
}

TEST(WorkerPool, AutomaticCountIsTheCoresButNoMoreThanUseful) {
  EXPECT_EQ(resolveThreads(3, 1), 3);  // an explicit count is kept
  EXPECT_EQ(resolveThreads(0, 1), 1);
  EXPECT_GE(resolveThreads(0, 64), 1);
  EXPECT_LE(resolveThreads(0, 64), 64);
}

}  // namespace
}  // namespace rubble::sim
