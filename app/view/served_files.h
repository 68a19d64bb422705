#pragma once
// Which files the viewer may send: those inside an opened run directory (or the viewer's own
// output directory), reached without "..", without a symbolic link anywhere on the way, and
// regular files only. Everything else is refused with the reason, before any byte is read.

#include <string>

#include "sim/result.h"

namespace rubble::app::view {

/// The file `relative` (as it came in the URL, "/"-separated) inside `root`, checked: no empty,
/// "." or ".." component, no NUL, no backslash, no leading "/", no symbolic link on the path
/// (the root's own path may contain links: it was named by the user), a regular file.
sim::Result<std::string> resolveServedFile(const std::string& root, const std::string& relative);

}  // namespace rubble::app::view
