#include "app/cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rubble::app {

std::string Args::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() || it->second.empty() ? fallback : it->second.back();
}

std::vector<std::string> Args::all(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

sim::Result<long long> Args::getInt(const std::string& name, long long fallback, long long lo,
                                    long long hi) const {
  if (!has(name)) return fallback;
  const std::string text = get(name);
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
    return sim::Error{"--" + name + " " + text + ": not an integer"};
  if (v < lo || v > hi)
    return sim::Error{"--" + name + " " + text + ": out of range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]"};
  return v;
}

sim::Result<double> Args::getDouble(const std::string& name, double fallback, double lo,
                                    double hi) const {
  if (!has(name)) return fallback;
  const std::string text = get(name);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || std::isnan(v))
    return sim::Error{"--" + name + " " + text + ": not a number"};
  if (v < lo || v > hi)
    return sim::Error{"--" + name + " " + text + ": out of range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]"};
  return v;
}

sim::Result<Args> parseArgs(const std::string& command, const std::vector<OptionSpec>& specs,
                            const std::vector<std::string>& argv) {
  Args args;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() < 3 || a.rfind("--", 0) != 0) {
      if (a.size() > 1 && a[0] == '-' && a != "-")
        return sim::Error{"rubble " + command + ": unknown option '" + a + "' (see --help)"};
      args.positional.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    bool inlineValue = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      inlineValue = true;
    }
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& s : specs)
      if (name == s.name) spec = &s;
    if (!spec)
      return sim::Error{"rubble " + command + ": unknown option '--" + name + "' (see --help)"};
    if (spec->takesValue && !inlineValue) {
      if (i + 1 >= argv.size())
        return sim::Error{"rubble " + command + ": option '--" + name + "' needs a value"};
      value = argv[++i];
    }
    if (!spec->takesValue && inlineValue)
      return sim::Error{"rubble " + command + ": option '--" + name + "' takes no value"};
    if (!spec->repeatable && args.has(name))
      return sim::Error{"rubble " + command + ": option '--" + name + "' given twice"};
    args.values_[name].push_back(value);
  }
  return args;
}

std::string optionsHelp(const std::vector<OptionSpec>& specs) {
  std::string out;
  for (const OptionSpec& s : specs) {
    std::string left = std::string("  --") + s.name + (s.takesValue ? " VALUE" : "");
    if (left.size() < 26) left.resize(26, ' ');
    out += left + " " + s.help + "\n";
  }
  return out;
}

}  // namespace rubble::app

namespace rubble::app {

std::optional<int> parseCommand(const std::string& command, const std::vector<OptionSpec>& specs,
                                const std::vector<std::string>& argv, const std::string& usage,
                                Args& out) {
  auto args = parseArgs(command, specs, argv);
  if (!args) {
    std::fprintf(stderr, "%s\n", args.error().message.c_str());
    return 2;  // kExitUsage (app/commands.h)
  }
  out = std::move(*args);
  if (out.has("help")) {
    std::printf("%s\n%s", usage.c_str(), optionsHelp(specs).c_str());
    return 0;
  }
  return std::nullopt;
}

}  // namespace rubble::app
