// How long a cache line takes to pass from one core to another: two threads, pinned to CPUs 0
// and 1, hand one atomic counter back and forth (a ping-pong). The round trip is two passes of
// the line; half of it is the price of each line two threads' parts share (docs/PERFORMANCE.md,
// session 9: why two threads do not pay on the 1000-grain pile).
// Run: build/bench/core_to_core [round trips, default 200000]

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace {

alignas(64) std::atomic<long> ball{0};

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  const long trips = argc > 1 ? std::atol(argv[1]) : 200000;
  if (trips <= 0 || std::thread::hardware_concurrency() < 2) {
    std::fprintf(stderr, "core_to_core: needs a positive round-trip count and two CPUs\n");
    return 1;
  }
  // The partner answers each odd value with the next even one; spinning on a plain load (no
  // pause) so that the time is the line's, not a pause instruction's.
  std::thread partner([trips] {
    if (!pin(1)) std::fprintf(stderr, "core_to_core: could not pin to CPU 1\n");
    for (long k = 0; k < trips; ++k) {
      while (ball.load(std::memory_order_acquire) != 2 * k + 1) {
      }
      ball.store(2 * k + 2, std::memory_order_release);
    }
  });
  if (!pin(0)) std::fprintf(stderr, "core_to_core: could not pin to CPU 0\n");
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < trips; ++k) {
    ball.store(2 * k + 1, std::memory_order_release);
    while (ball.load(std::memory_order_acquire) != 2 * k + 2) {
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  partner.join();
  std::printf("round trip %.0f ns, one pass of the line %.0f ns (%ld round trips, CPUs 0 and 1)\n",
              1e9 * s / trips, 0.5e9 * s / trips, trips);
  return 0;
}
