#include "sim/io/frame_recorder.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/io/path_status.h"
#include "sim/snapshot.h"
#include "sim/world.h"

namespace rubble::sim {

FrameRecorder::FrameRecorder(FramePlan plan, std::string path)
    : plan_(std::move(plan)), path_(std::move(path)) {}

Status FrameRecorder::open(const World& world, bool resume) {
  namespace fs = std::filesystem;
  if (resume) {
    auto kind = pathKind(path_);
    if (!kind) return kind.error();
    if (*kind == PathKind::Missing) {
      plan_.enabled = false;
      note_ = "trajectory: none in the run directory, so none is recorded on resume";
      return okStatus();
    }
    auto writer = TrajectoryWriter::resume(path_, world.period(), world.stepInPeriod());
    if (!writer) return writer.error();
    const std::string mismatch =
        trajectoryMismatch(writer->header(), trajectoryHeaderFor(world, writer->header().plan));
    if (!mismatch.empty())
      return Error{"trajectory '" + path_ + "' is not this run's (" + mismatch +
                   "); move it away to resume without frames"};
    plan_ = writer->header().plan;
    writer_.emplace(std::move(*writer));
    if (Status s = restoreCheckpointFrame(world); !s) return s;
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
  if (resume) os << ", " << writer_->kept().size() << " frames kept up to the checkpoint";
  if (restored_) os << ", the checkpoint's own frame written again (it was lost)";
  if (stride_ > 0) os << ", slow-motion frames every " << stride_ << " steps";
  note_ = os.str();
  return okStatus();
}

Status FrameRecorder::restoreCheckpointFrame(const World& world) {
  // A resume starts at a period end, whose frame the plan always records. If the file lost it
  // (a torn last record, a disk that did not keep what was synced), the restored world is that
  // very instant, so the frame written again is the one that was lost, byte for byte.
  const std::vector<FrameInfo>& kept = writer_->kept();
  const bool atPeriodEnd = world.stepInPeriod() == world.stepsPerPeriod();
  const bool present = !kept.empty() && kept.back().quake == world.period() &&
                       kept.back().stepInPeriod == world.stepInPeriod();
  if (atPeriodEnd && !present) {
    if (Status s = writer_->append(takeSnapshot(world, plan_.contacts)); !s) return s;
    restored_ = true;
  }
  // Older frames cannot be made again: say which period ends are missing.
  std::vector<bool> seen(static_cast<std::size_t>(std::max<std::int64_t>(0, world.period())),
                         false);
  for (const FrameInfo& f : kept)
    if (f.periodEnd && f.quake >= 0 && f.quake < world.period())
      seen[static_cast<std::size_t>(f.quake)] = true;
  const auto missing = std::count(seen.begin(), seen.end(), false);
  if (missing > 0) {
    const auto first = std::find(seen.begin(), seen.end(), false) - seen.begin();
    warning_ = "trajectory '" + path_ + "' lacks the period-end frames of " +
               std::to_string(missing) + " quake(s), the first " + std::to_string(first) +
               " (cut off or damaged): pictures of them cannot be made; the run goes on";
  }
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
