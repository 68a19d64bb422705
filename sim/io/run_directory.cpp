#include "sim/io/run_directory.h"

#include <filesystem>
#include <set>

#include "sim/io/atomic_file.h"
#include "sim/io/scene_io.h"
#include "sim/io/series_csv.h"

namespace rubble::sim {

Result<RunRecord> loadRun(const std::string& dir) {
  RunFiles files(dir);
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return Error{"'" + dir + "' is not a run directory"};
  auto scene = loadScene(files.scene());
  if (!scene) return scene.error();
  auto text = readFile(files.series());
  if (!text) return text.error();
  auto series = parseSeriesCsv(*text, files.series());
  if (!series) return series.error();
  if (series->empty()) return Error{files.series() + " has no rows yet"};
  RunRecord run;
  run.dir = dir;
  run.label = scene->name;
  run.scene = *scene;
  run.series = std::move(*series);
  run.analysis = analyzeSeries(run.series);
  return run;
}

Result<std::vector<RunRecord>> loadRuns(const std::vector<std::string>& dirs) {
  std::vector<RunRecord> runs;
  for (const std::string& d : dirs) {
    auto r = loadRun(d);
    if (!r) return r.error();
    runs.push_back(std::move(*r));
  }
  std::multiset<std::string> names;
  for (const RunRecord& r : runs) names.insert(r.label);
  for (RunRecord& r : runs)
    if (names.count(r.label) > 1) r.label = std::filesystem::path(r.dir).filename().string();
  return runs;
}

Result<TrajectoryReader> openTrajectory(const std::string& run) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool isDir = fs::is_directory(run, ec);
  const std::string path = isDir ? RunFiles(run).trajectory() : run;
  if (!fs::exists(path, ec)) {
    if (isDir && fs::exists(RunFiles(run).series(), ec))
      return Error{"run '" + run +
                   "' has no trajectory.bin: it was run with --no-frames or "
                   "by an older rubble; run it again (frames are recorded by default)"};
    return Error{"'" + run + "' is neither a run directory nor a trajectory file"};
  }
  auto reader = TrajectoryReader::open(path);
  if (!reader) return reader.error();
  if (reader->frames().empty())
    return Error{"trajectory '" + path + "' holds no complete frame yet"};
  return reader;
}

}  // namespace rubble::sim
