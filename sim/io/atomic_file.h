#pragma once
// Atomic file writes (DESIGN.md §5): write a temporary beside the target, flush it to disk, then
// rename over the target. A killed run leaves either the old file or the new one, never a torn one.

#include <string>
#include <string_view>

#include "sim/result.h"

namespace rubble::sim {

/// Replaces `path` with `bytes` atomically.
Status writeFileAtomic(const std::string& path, std::string_view bytes);
/// Reads a whole file.
Result<std::string> readFile(const std::string& path);

}  // namespace rubble::sim
