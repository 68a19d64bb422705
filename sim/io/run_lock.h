#pragma once
// The run directory's lock (docs/FORMATS.md, "Run directory"): a writer holds flock(LOCK_EX) on
// DIR/run.lock for as long as it writes there, and the file names the holder (pid, host, start
// time). A second writer is refused with the first one's name instead of interleaving its files
// with the first's. The kernel drops the lock when the holder exits, however it exits (kill -9
// included), so no stale lock is ever left to clear by hand; the file itself stays.

#include <string>

#include "sim/io/binary_codec.h"
#include "sim/result.h"

namespace rubble::sim {

/// An exclusive hold on a directory; released on destruction (or when the process ends).
class RunLock {
 public:
  /// Locks `dir` (which must exist) without waiting. A lock held by another process is an
  /// Error (failure) naming that process: "pid 4242 on host, since 2024-05-01T10:00:00Z".
  static Result<RunLock> acquire(const std::string& dir);
  /// The lock file's path, DIR/run.lock.
  static std::string pathFor(const std::string& dir);
  RunLock(RunLock&&) noexcept = default;
  RunLock& operator=(RunLock&&) noexcept = default;

 private:
  RunLock() = default;
  UniqueFd fd_;
};

}  // namespace rubble::sim
