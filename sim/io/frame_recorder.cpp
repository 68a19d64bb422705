#include "sim/io/frame_recorder.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/snapshot.h"
#include "sim/world.h"

namespace rubble::sim {

FrameRecorder::FrameRecorder(FramePlan plan, std::string path)
    : plan_(std::move(plan)), path_(std::move(path)) {}

Status FrameRecorder::open(const World& world, bool resume) {
  namespace fs = std::filesystem;
  if (resume) {
    if (!fs::exists(path_)) {
      plan_.enabled = false;
      note_ = "trajectory: none in the run directory, so none is recorded on resume";
      return okStatus();
    }
    auto writer = TrajectoryWriter::resume(path_, world.period(), world.stepInPeriod());
    if (!writer) return writer.error();
    if (writer->header().size() != world.model().size())
      return Error{"trajectory '" + path_ + "' holds " + std::to_string(writer->header().size()) +
                   " grains, the checkpoint " + std::to_string(world.model().size())};
    plan_ = writer->header().plan;
    writer_.emplace(std::move(*writer));
  } else if (!plan_.enabled) {
    std::error_code ec;
    fs::remove(path_, ec);
    note_ = "trajectory: off (--no-frames)";
    return okStatus();
  } else {
    auto writer = TrajectoryWriter::create(path_, trajectoryHeaderFor(world, plan_));
    if (!writer) return writer.error();
    writer_.emplace(std::move(*writer));
  }
  stride_ = plan_.everySeconds > 0.0 && !plan_.quakes.empty()
                ? std::max<std::int64_t>(1, std::llround(plan_.everySeconds / world.dt()))
                : 0;
  const std::uint64_t perFrame = trajectoryFrameBytes(world.model().size(), 0);
  std::ostringstream os;
  os << "trajectory: " << path_ << " (" << plan_.format() << "; " << perFrame << " bytes per frame"
     << (plan_.contacts ? " + 12 per contact" : "") << ")";
  if (resume) os << ", " << writer_->frames() << " frames kept up to the checkpoint";
  if (stride_ > 0) os << ", slow-motion frames every " << stride_ << " steps";
  note_ = os.str();
  return okStatus();
}

bool FrameRecorder::slowMotion(std::int64_t quake) const {
  return stride_ > 0 && std::binary_search(plan_.quakes.begin(), plan_.quakes.end(), quake);
}

Status FrameRecorder::afterStep(const World& world, bool periodEnd) {
  if (!writer_) return okStatus();
  const bool extra =
      !periodEnd && slowMotion(world.period()) && world.stepInPeriod() % stride_ == 0;
  if (!periodEnd && !extra) return okStatus();
  return writer_->append(takeSnapshot(world, plan_.contacts));
}

Status FrameRecorder::sync() { return writer_ ? writer_->sync() : okStatus(); }

}  // namespace rubble::sim
