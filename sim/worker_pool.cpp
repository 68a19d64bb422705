#include "sim/worker_pool.h"

#include <algorithm>

namespace rubble::sim {
namespace {

// Spins this many times (several microseconds) before a waiting thread gives up its core.
constexpr int kSpins = 20000;
// In claim_'s part field: this job has one part per thread, run by that thread (nothing to claim).
constexpr std::uint64_t kFixed = 0x80000000u;

inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

}  // namespace

WorkerPool::WorkerPool(int threads)
    : threads_(std::max(1, threads)),
      taken_(std::make_unique<std::atomic<std::uint32_t>[]>(static_cast<std::size_t>(threads_))) {
  for (int t = 0; t < threads_; ++t) taken_[t].store(0, std::memory_order_relaxed);
  workers_.reserve(threads_ - 1);
  for (int t = 1; t < threads_; ++t) workers_.emplace_back([this, t] { work(t); });
}

WorkerPool::~WorkerPool() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::forEach(int parts, const std::function<void(int)>& job) {
  if (threads_ == 1 || parts <= 1) {
    for (int p = 0; p < parts; ++p) job(p);
    return;
  }
  // Every part of the previous job is done (the wait below), so no thread touches these.
  job_ = &job;
  parts_ = parts;
  done_.store(0, std::memory_order_relaxed);
  const std::uint32_t generation = generation_.load(std::memory_order_relaxed) + 1;
  const bool fixed = parts == threads_;
  claim_.store(static_cast<std::uint64_t>(generation) << 32 | (fixed ? kFixed : 0),
               std::memory_order_release);
  generation_.store(generation, std::memory_order_release);
  generation_.notify_all();
  if (fixed) {
    job(0);
    done_.fetch_add(1, std::memory_order_release);
    // A part its thread has not taken yet (the thread sleeps or waits for a core): ours too.
    for (int p = 1; p < parts; ++p)
      if (take(p, generation)) {
        job(p);
        done_.fetch_add(1, std::memory_order_release);
      }
  } else {
    claimParts(generation);
  }
  for (int spin = 0; done_.load(std::memory_order_acquire) < parts; ++spin) {
    if (spin < kSpins)
      pause();
    else
      std::this_thread::yield();
  }
}

bool WorkerPool::take(int part, std::uint32_t generation) {
  // Only forward: a worker that read an older job's generation and was then held up (while the
  // caller finished that job and took this part of a newer one) must not take the newer job's
  // part again. Generations compare by their difference, so wrapping past 2^32 is harmless.
  std::uint32_t last = taken_[part].load(std::memory_order_acquire);
  while (static_cast<std::int32_t>(generation - last) > 0)
    if (taken_[part].compare_exchange_weak(last, generation, std::memory_order_acq_rel,
                                           std::memory_order_acquire))
      return true;
  return false;
}

void WorkerPool::claimParts(std::uint32_t generation) {
  std::uint64_t c = claim_.load(std::memory_order_acquire);
  for (;;) {
    // A worker late for an earlier job sees another generation and claims nothing.
    if (static_cast<std::uint32_t>(c >> 32) != generation) return;
    const int part = static_cast<int>(c & 0xffffffffu);
    if (part >= parts_) return;
    if (!claim_.compare_exchange_weak(c, c + 1, std::memory_order_acq_rel,
                                      std::memory_order_acquire))
      continue;
    (*job_)(part);
    done_.fetch_add(1, std::memory_order_release);
    c = claim_.load(std::memory_order_acquire);
  }
}

void WorkerPool::work(int self) {
  std::uint32_t seen = 0;  // the last job this thread looked at
  for (;;) {
    std::uint32_t now = generation_.load(std::memory_order_acquire);
    for (int spin = 0; now == seen && spin < kSpins; ++spin) {
      pause();
      now = generation_.load(std::memory_order_acquire);
    }
    if (now == seen) {
      generation_.wait(seen, std::memory_order_acquire);
      continue;
    }
    if (stop_.load(std::memory_order_relaxed)) return;
    // The job is the one claim_ names (published before generation_, so never older than now).
    const std::uint64_t c = claim_.load(std::memory_order_acquire);
    const auto job = static_cast<std::uint32_t>(c >> 32);
    if (job == seen) continue;  // generation_ lags claim_ by a moment: nothing new
    seen = job;
    if (c & kFixed) {  // our own part, unless the caller took it while we were away
      if (take(self, job)) {
        (*job_)(self);
        done_.fetch_add(1, std::memory_order_release);
      }
    } else {
      claimParts(job);
    }
  }
}

int resolveThreads(int threads, int useful) {
  if (threads > 0) return threads;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(cores, useful));
}

}  // namespace rubble::sim
