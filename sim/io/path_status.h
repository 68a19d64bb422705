#pragma once
// What lies at a path, asked without exceptions: std::filesystem's throwing overloads abort the
// program on a symlink loop, a name too long or a directory it may not search, and its
// error-code overloads read every such error as "not there". Here only a missing path is
// Missing; any other error is returned with the path and the system's reason.

#include <string>

#include "sim/result.h"

namespace rubble::sim {

/// The kind of file at a path.
enum class PathKind { Missing, File, Directory, Link, Other };

/// What `path` is; Missing when it (or a parent) does not exist, an Error (input) naming the
/// path and the reason when it cannot be told (ELOOP, ENAMETOOLONG, EACCES, ENOTDIR …).
/// Symlinks are followed unless `follow` is false; then a symlink is Link.
Result<PathKind> pathKind(const std::string& path, bool follow = true);

}  // namespace rubble::sim
