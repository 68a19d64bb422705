#pragma once
// Command-line parsing for the subcommands: positionals, "--name value", "--name=value" and
// flags, checked against the options each subcommand declares. Unknown options are errors.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/result.h"

namespace rubble::app {

/// One option a subcommand accepts.
struct OptionSpec {
  const char* name;  ///< without dashes: "quakes"
  bool takesValue;   ///< false for flags
  bool repeatable;   ///< may appear several times (--set)
  const char* help;  ///< one line
};

/// Parsed arguments of one subcommand.
class Args {
 public:
  std::vector<std::string> positional;
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  /// Last value of an option, or `fallback`.
  std::string get(const std::string& name, const std::string& fallback = "") const;
  /// Every value of a repeatable option.
  std::vector<std::string> all(const std::string& name) const;
  /// Integer option with range check; errors name the option and the range.
  sim::Result<long long> getInt(const std::string& name, long long fallback, long long lo,
                                long long hi) const;
  /// Floating option with range check.
  sim::Result<double> getDouble(const std::string& name, double fallback, double lo,
                                double hi) const;
  std::map<std::string, std::vector<std::string>> values_;
};

/// Parses argv[first..] for a subcommand named `command`.
sim::Result<Args> parseArgs(const std::string& command, const std::vector<OptionSpec>& specs,
                            const std::vector<std::string>& argv);
/// Usage text for a subcommand's options.
std::string optionsHelp(const std::vector<OptionSpec>& specs);

/// The start every subcommand shares: parses argv into `out`; on a parse error prints it and
/// returns the usage exit code, on --help prints `usage` and the options and returns 0, else
/// returns nothing and the command goes on.
std::optional<int> parseCommand(const std::string& command, const std::vector<OptionSpec>& specs,
                                const std::vector<std::string>& argv, const std::string& usage,
                                Args& out);

}  // namespace rubble::app
