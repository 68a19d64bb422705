#include "app/frame_recorder.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/snapshot.h"
#include "sim/world.h"

namespace rubble::app {

std::string FramePlan::format() const {
  if (!enabled) return "none";
  std::ostringstream os;
  os << "every=" << everySeconds << " quakes=";
  for (std::size_t k = 0; k < quakes.size(); ++k) os << (k ? "," : "") << quakes[k];
  os << " contacts=" << (contacts ? 1 : 0);
  return os.str();
}

sim::Result<FramePlan> FramePlan::parse(const std::string& text) {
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
        return sim::Error{"frame plan '" + text + "': bad every=" + value};
    } else if (key == "quakes") {
      if (!value.empty()) {
        auto list = parseQuakeList(value, "frame plan quakes");
        if (!list) return list.error();
        plan.quakes = *list;
      }
    } else if (key == "contacts" && (value == "0" || value == "1")) {
      plan.contacts = value == "1";
    } else {
      return sim::Error{"frame plan '" + text + "': unknown item '" + word + "'"};
    }
  }
  return plan;
}

sim::Result<std::vector<std::int64_t>> parseQuakeList(const std::string& text,
                                                      const std::string& option) {
  std::vector<std::int64_t> quakes;
  auto bad = [&](const std::string& why) {
    return sim::Error{option + " " + text + ": " + why + " (expected e.g. 10,11 or 20-25)"};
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
      return bad("'" + item + "' is not a quake number >= 0");
    long long last = first;
    if (dash != std::string::npos) {
      const std::string tail = item.substr(dash + 1);
      last = std::strtoll(tail.c_str(), &end, 10);
      if (tail.empty() || *end != '\0' || last < first || end != tail.c_str() + tail.size())
        return bad("'" + item + "' is not a range FIRST-LAST");
      if (last - first > 1000000) return bad("range '" + item + "' is too long");
    }
    for (long long q = first; q <= last; ++q) quakes.push_back(q);
  }
  if (quakes.empty()) return bad("no quakes");
  std::sort(quakes.begin(), quakes.end());
  quakes.erase(std::unique(quakes.begin(), quakes.end()), quakes.end());
  return quakes;
}

sim::Result<double> parseSeconds(const std::string& text, const std::string& option) {
  std::string number = text;
  if (!number.empty() && number.back() == 's') number.pop_back();
  char* end = nullptr;
  const double v = std::strtod(number.c_str(), &end);
  if (number.empty() || *end != '\0' || !(v > 0.0) || !std::isfinite(v))
    return sim::Error{option + " " + text + ": expected a positive duration such as 0.05s"};
  return v;
}

FrameRecorder::FrameRecorder(FramePlan plan, std::string path)
    : plan_(std::move(plan)), path_(std::move(path)) {}

sim::Status FrameRecorder::open(const sim::World& world, bool resume) {
  namespace fs = std::filesystem;
  if (resume) {
    if (!fs::exists(path_)) {
      plan_.enabled = false;
      note_ = "trajectory: none in the run directory, so none is recorded on resume";
      return sim::okStatus();
    }
    auto writer = sim::TrajectoryWriter::resume(path_, world.period(), world.stepInPeriod());
    if (!writer) return writer.error();
    auto stored = FramePlan::parse(writer->header().plan);
    if (!stored) return stored.error();
    if (writer->header().size() != world.model().size())
      return sim::Error{"trajectory '" + path_ + "' holds " +
                        std::to_string(writer->header().size()) + " grains, the checkpoint " +
                        std::to_string(world.model().size())};
    plan_ = *stored;
    writer_.emplace(std::move(*writer));
  } else if (!plan_.enabled) {
    std::error_code ec;
    fs::remove(path_, ec);
    note_ = "trajectory: off (--no-frames)";
    return sim::okStatus();
  } else {
    auto writer =
        sim::TrajectoryWriter::create(path_, sim::trajectoryHeaderFor(world, plan_.format()));
    if (!writer) return writer.error();
    writer_.emplace(std::move(*writer));
  }
  stride_ = plan_.everySeconds > 0.0 && !plan_.quakes.empty()
                ? std::max<std::int64_t>(1, std::llround(plan_.everySeconds / world.dt()))
                : 0;
  const std::uint64_t perFrame = sim::trajectoryFrameBytes(world.model().size(), 0);
  std::ostringstream os;
  os << "trajectory: " << path_ << " (" << plan_.format() << "; " << perFrame << " bytes per frame"
     << (plan_.contacts ? " + 12 per contact" : "") << ")";
  if (resume) os << ", " << writer_->frames() << " frames kept up to the checkpoint";
  if (stride_ > 0) os << ", slow-motion frames every " << stride_ << " steps";
  note_ = os.str();
  return sim::okStatus();
}

bool FrameRecorder::slowMotion(std::int64_t quake) const {
  return stride_ > 0 && std::binary_search(plan_.quakes.begin(), plan_.quakes.end(), quake);
}

sim::Status FrameRecorder::afterStep(const sim::World& world, bool periodEnd) {
  if (!writer_) return sim::okStatus();
  const bool extra =
      !periodEnd && slowMotion(world.period()) && world.stepInPeriod() % stride_ == 0;
  if (!periodEnd && !extra) return sim::okStatus();
  return writer_->append(sim::takeSnapshot(world, plan_.contacts));
}

sim::Status FrameRecorder::sync() { return writer_ ? writer_->sync() : sim::okStatus(); }

}  // namespace rubble::app
