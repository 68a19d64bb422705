#include "app/run_trajectory.h"

#include <filesystem>

namespace rubble::app {

sim::Result<sim::TrajectoryReader> openTrajectory(const std::string& run) {
  namespace fs = std::filesystem;
  const bool isDir = fs::is_directory(run);
  const std::string path = isDir ? run + "/trajectory.bin" : run;
  if (!fs::exists(path)) {
    if (isDir && fs::exists(run + "/series.csv"))
      return sim::Error{"run '" + run +
                        "' has no trajectory.bin: it was run with --no-frames or "
                        "by an older rubble; run it again (frames are recorded by default)"};
    return sim::Error{"'" + run + "' is neither a run directory nor a trajectory file"};
  }
  auto reader = sim::TrajectoryReader::open(path);
  if (!reader) return reader.error();
  if (reader->frames().empty())
    return sim::Error{"trajectory '" + path + "' holds no complete frame yet"};
  return reader;
}

}  // namespace rubble::app
