#include "sim/worker_pool.h"

#include <algorithm>

namespace rubble::sim {
namespace {

// Spins this many times (a few microseconds) before a waiting thread gives up its core.
constexpr int kSpins = 4000;

inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

WorkerPool::WorkerPool(int parts) : parts_(std::max(1, parts)) {
  threads_.reserve(parts_ - 1);
  for (int p = 1; p < parts_; ++p) threads_.emplace_back([this, p] { work(p); });
}

WorkerPool::~WorkerPool() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::run(const std::function<void(int)>& job) {
  if (parts_ == 1) {
    job(0);
    return;
  }
  job_ = &job;
  finished_.store(0, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  job(0);
  for (int spin = 0; finished_.load(std::memory_order_acquire) < parts_ - 1; ++spin) {
    if (spin < kSpins)
      pause();
    else
      std::this_thread::yield();
  }
}

void WorkerPool::barrier() {
  if (parts_ == 1) return;
  const std::uint64_t round = barrierRound_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) == parts_ - 1) {
    arrived_.store(0, std::memory_order_relaxed);
    barrierRound_.fetch_add(1, std::memory_order_release);
    return;
  }
  for (int spin = 0; barrierRound_.load(std::memory_order_acquire) == round; ++spin) {
    if (spin < kSpins)
      pause();
    else
      std::this_thread::yield();
  }
}

void WorkerPool::work(int part) {
  std::uint64_t seen = 0;
  for (;;) {
    std::uint64_t now = generation_.load(std::memory_order_acquire);
    for (int spin = 0; now == seen && spin < kSpins; ++spin) {
      pause();
      now = generation_.load(std::memory_order_acquire);
    }
    if (now == seen) {
      generation_.wait(seen, std::memory_order_acquire);
      continue;
    }
    seen = now;
    if (stop_.load(std::memory_order_relaxed)) return;
    (*job_)(part);
    finished_.fetch_add(1, std::memory_order_release);
  }
}

int resolveThreads(int threads, int useful) {
  if (threads > 0) return threads;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(cores, useful));
}

}  // namespace rubble::sim
