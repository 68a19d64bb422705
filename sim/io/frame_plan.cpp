#include "sim/io/frame_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace rubble::sim {

std::string FramePlan::format() const {
  if (!enabled) return "none";
  std::ostringstream os;
  os << "every=" << everySeconds << " quakes=";
  for (std::size_t k = 0; k < quakes.size(); ++k) os << (k ? "," : "") << quakes[k];
  os << " contacts=" << (contacts ? 1 : 0);
  return os.str();
}

Result<FramePlan> FramePlan::parse(const std::string& text) {
  FramePlan plan;
  if (text == "none") {
    plan.enabled = false;
    return plan;
  }
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    const auto eq = word.find('=');
    const std::string key = word.substr(0, eq),
                      value = eq == std::string::npos ? "" : word.substr(eq + 1);
    if (key == "every") {
      char* end = nullptr;
      plan.everySeconds = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !(plan.everySeconds >= 0.0))
        return Error{"frame plan '" + abbreviate(text) + "': bad every=" + abbreviate(value)};
    } else if (key == "quakes") {
      if (!value.empty()) {
        auto list = parseQuakeList(value, "frame plan quakes");
        if (!list) return list.error();
        plan.quakes = *list;
      }
    } else if (key == "contacts" && (value == "0" || value == "1")) {
      plan.contacts = value == "1";
    } else {
      return Error{"frame plan '" + abbreviate(text) + "': unknown item '" + abbreviate(word) +
                   "'"};
    }
  }
  return plan;
}

Result<std::vector<std::int64_t>> parseQuakeList(const std::string& text,
                                                 const std::string& option) {
  std::vector<std::int64_t> quakes;
  auto bad = [&](const std::string& why) {
    return Error{option + " " + abbreviate(text) + ": " + why + " (expected e.g. 10,11 or 20-25)"};
  };
  if (!text.empty() && text.back() == ',') return bad("empty item after the last comma");
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto dash = item.find('-', 1);
    char* end = nullptr;
    const long long first = std::strtoll(item.c_str(), &end, 10);
    if (item.empty() || end == item.c_str() || (dash == std::string::npos && *end != '\0') ||
        first < 0)
      return bad("'" + abbreviate(item) + "' is not a quake number >= 0");
    long long last = first;
    if (dash != std::string::npos) {
      const std::string tail = item.substr(dash + 1);
      last = std::strtoll(tail.c_str(), &end, 10);
      if (tail.empty() || *end != '\0' || last < first || end != tail.c_str() + tail.size())
        return bad("'" + abbreviate(item) + "' is not a range FIRST-LAST");
    }
    // Slow-motion frames of a million quakes would fill any disk: a longer list is a mistake
    // (and a trajectory header claiming one is damage).
    constexpr long long kMaxQuakes = 1000000;
    if (last - first >= kMaxQuakes - static_cast<long long>(quakes.size()))
      return bad("more than " + std::to_string(kMaxQuakes) + " quakes");
    for (long long q = first; q <= last; ++q) quakes.push_back(q);
  }
  if (quakes.empty()) return bad("no quakes");
  std::sort(quakes.begin(), quakes.end());
  quakes.erase(std::unique(quakes.begin(), quakes.end()), quakes.end());
  return quakes;
}

Result<double> parseSeconds(const std::string& text, const std::string& option) {
  std::string number = text;
  if (!number.empty() && number.back() == 's') number.pop_back();
  char* end = nullptr;
  const double v = std::strtod(number.c_str(), &end);
  if (number.empty() || *end != '\0' || !(v > 0.0) || !std::isfinite(v))
    return Error{option + " " + abbreviate(text) + ": expected a positive duration such as 0.05s"};
  return v;
}

}  // namespace rubble::sim
