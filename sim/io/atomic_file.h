#pragma once
// Atomic file writes (docs/FORMATS.md): write a temporary beside the target (its name unique to
// the process), flush it to disk, then rename it over the target. A killed run leaves either the
// old file or the new one, never a torn one; two processes never share a temporary.

#include <cstdint>
#include <string>
#include <string_view>

#include "sim/io/binary_codec.h"
#include "sim/result.h"

namespace rubble::sim {

/// A file written in pieces that appears under its name only when commit() succeeds; otherwise
/// the temporary is removed (destruction without commit abandons it).
class AtomicFile {
 public:
  /// Opens the temporary for `path`. Errors: the target exists and is not a regular file (a
  /// device, FIFO or directory is never replaced), or the directory is not writable.
  static Result<AtomicFile> open(const std::string& path);
  AtomicFile(AtomicFile&&) noexcept = default;
  AtomicFile& operator=(AtomicFile&&) noexcept = default;
  ~AtomicFile();

  /// Appends bytes.
  Status write(std::string_view bytes);
  /// Flushes to disk and renames over the target.
  Status commit();
  const std::string& path() const { return path_; }

 private:
  AtomicFile() = default;
  std::string path_, tmp_;
  UniqueFd fd_;
};

/// Replaces `path` with `bytes` atomically.
Status writeFileAtomic(const std::string& path, std::string_view bytes);
/// Reads a whole file of at most `maxBytes`; a directory, or a longer file, is an error.
Result<std::string> readFile(const std::string& path, std::size_t maxBytes = SIZE_MAX);
/// A temporary name beside `path`, unique to this process: "<path>.tmp.<pid>".
std::string temporaryPathFor(const std::string& path);

}  // namespace rubble::sim
