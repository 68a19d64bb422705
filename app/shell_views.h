#pragma once
// What the shell prints and writes about its session: status, fit, plot, snap. Each prints
// "error: …" and returns false when it cannot.

#include <string>

#include "app/shell_session.h"

namespace rubble::app {

/// Prints "error: WHY" on stdout (the shell's transcript) and returns false.
bool error(const std::string& why);
/// Time, quake, Ψ, the energies, contacts, centre-of-mass offset.
bool status(const ShellSession& session);
/// Both Ψ fits of the series so far.
bool fit(const ShellSession& session);
/// Fig. 3 of the series so far to `path`.
bool plot(const ShellSession& session, const std::string& path);
/// A picture of the pile now: "snap FILE [marks] [chains]".
bool snap(const ShellSession& session, const std::string& arg);

}  // namespace rubble::app
