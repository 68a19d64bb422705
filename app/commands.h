#pragma once
// The subcommands of `rubble`, one function each, listed in one table in main.cpp.

#include <string>
#include <vector>

namespace rubble::app {

/// Signature of a subcommand: its arguments after the subcommand name; returns the exit code.
using CommandFn = int (*)(const std::vector<std::string>& args);

int runCommand(const std::vector<std::string>& args);
int keysCommand(const std::vector<std::string>& args);
int columnsCommand(const std::vector<std::string>& args);
int plotCommand(const std::vector<std::string>& args);
int reportCommand(const std::vector<std::string>& args);
int checkCommand(const std::vector<std::string>& args);
int shellCommand(const std::vector<std::string>& args);
int exportCommand(const std::vector<std::string>& args);
int exportLammpsCommand(const std::vector<std::string>& args);
int importCommand(const std::vector<std::string>& args);
int sweepCommand(const std::vector<std::string>& args);
int compareCommand(const std::vector<std::string>& args);
int snapCommand(const std::vector<std::string>& args);
int movieCommand(const std::vector<std::string>& args);

/// Exit codes shared by all commands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  ///< the work failed (health check, I/O)
inline constexpr int kExitUsage = 2;    ///< bad input: arguments, scene file, checkpoint
inline constexpr int kExitInterrupted = 130;

}  // namespace rubble::app
