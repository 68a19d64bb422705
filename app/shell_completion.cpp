#include "app/shell_completion.h"

#include <sstream>

#include "sim/backend.h"
#include "sim/io/scene_params.h"

namespace rubble::app {
namespace {

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::vector<std::string> matching(const std::vector<std::string>& all, const std::string& word) {
  std::vector<std::string> out;
  for (const std::string& c : all)
    if (c.compare(0, word.size(), word) == 0) out.push_back(c);
  return out;
}

}  // namespace

const std::vector<std::string>& shellCommands() {
  static const std::vector<std::string> kCommands = {
      "load", "set",  "backend", "run",    "step",       "status", "hash", "check", "fit",
      "plot", "snap", "keys",    "record", "checkpoint", "save",   "view", "help",  "quit"};
  return kCommands;
}

std::vector<std::string> shellCompletions(const std::string& before, const std::string& word,
                                          bool& files) {
  files = false;
  const std::vector<std::string> w = words(before);
  if (w.empty()) return matching(shellCommands(), word);
  const std::string& cmd = w[0];
  if (cmd == "set" && w.size() == 1) {
    std::vector<std::string> keys;
    for (const auto& p : sim::sceneParams()) keys.push_back(std::string(p.key) + "=");
    return matching(keys, word);
  }
  if (cmd == "backend" && w.size() == 1) {
    std::vector<std::string> names;
    for (const auto& b : sim::backendTable()) names.push_back(b.name);
    return matching(names, word);
  }
  if (cmd == "record" && w.size() == 1) return matching({"start", "stop"}, word);
  if (cmd == "snap" && w.size() >= 2) return matching({"marks", "chains"}, word);
  files = cmd == "load" || cmd == "plot" || cmd == "snap" || cmd == "save" || cmd == "checkpoint" ||
          (cmd == "record" && w.size() == 2 && w[1] == "start");
  return {};
}

}  // namespace rubble::app
