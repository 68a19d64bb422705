#pragma once
// The command template every subcommand follows: a `define` function declares the command's
// options on its CLI11 sub-app and returns the action that runs once they are parsed. Actions
// call the library (sim/, render/) and print; they hold no analysis, format or figure code.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "sim/result.h"

namespace rubble::app {

/// Runs a parsed command; returns the exit code.
using Action = std::function<int()>;

/// One row of the command table (app/main.cpp).
struct CommandDef {
  const char* name;                 ///< "run", "snap", …
  const char* summary;              ///< one line for `rubble --help`
  Action (*define)(CLI::App& app);  ///< declares the options, returns the action
};

/// Exit codes shared by all commands (docs/FORMATS.md lists them).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  ///< the work failed (health check, I/O)
inline constexpr int kExitUsage = 2;    ///< bad input: arguments, scene file, checkpoint
inline constexpr int kExitInterrupted = 130;

/// The whole command line as typed ("rubble compare scene.toml --seeds 3"), for file headers.
const std::string& invocation();
/// Sets it (main, once).
void setInvocation(int argc, char** argv);

/// Prints "rubble COMMAND: MESSAGE" on stderr and returns `code`.
int fail(const std::string& command, const std::string& message, int code);
/// The exit code of a library error: kExitUsage for bad input, kExitFailure when the machine
/// failed (a write, a full disk, a busy run directory).
int exitCodeOf(const sim::Error& error);
/// Prints the library error as fail() does and returns exitCodeOf(error).
int fail(const std::string& command, const sim::Error& error);

Action defineRun(CLI::App& app);
Action defineCheck(CLI::App& app);
Action defineKeys(CLI::App& app);
Action defineColumns(CLI::App& app);
Action definePlot(CLI::App& app);
Action defineReport(CLI::App& app);
Action defineRefit(CLI::App& app);
Action defineSnap(CLI::App& app);
Action defineMovie(CLI::App& app);
Action defineExport(CLI::App& app);
Action defineShell(CLI::App& app);
Action defineCompare(CLI::App& app);
Action defineView(CLI::App& app);
Action defineExportLammps(CLI::App& app);
Action defineImport(CLI::App& app);
Action defineSweep(CLI::App& app);

}  // namespace rubble::app
