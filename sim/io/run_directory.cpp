#include "sim/io/run_directory.h"

#include <filesystem>
#include <set>

#include "sim/io/atomic_file.h"
#include "sim/io/path_status.h"
#include "sim/io/scene_io.h"
#include "sim/io/series_csv.h"

namespace rubble::sim {

std::string defaultRunDir(const std::string& sceneName, const std::string& prefix) {
  constexpr std::size_t kMaxName = 80;
  std::string safe;
  for (char c : sceneName) {
    if (safe.size() == kMaxName) break;
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-';
    safe += keep ? c : '_';
  }
  if (!safe.empty() && safe[0] == '.') safe[0] = '_';  // no ".", "..", or hidden directory
  if (safe.empty()) safe = "unnamed";
  return "runs/" + prefix + safe;
}

Result<std::vector<std::string>> presentRunFiles(const RunFiles& files) {
  std::vector<std::string> present;
  for (const std::string& path : files.all()) {
    auto kind = pathKind(path, false);  // files are renamed over: a symlink would be replaced
    if (!kind) return kind.error();
    if (*kind == PathKind::Missing) continue;
    if (*kind != PathKind::File)
      return Error{"'" + path + "' is " +
                   (*kind == PathKind::Link ? "a symbolic link" : "not a regular file") +
                   "; a run writes only regular files there"};
    present.push_back(path);
  }
  return present;
}

Result<RunRecord> loadRun(const std::string& dir) {
  RunFiles files(dir);
  auto kind = pathKind(dir);
  if (!kind) return kind.error();
  if (*kind != PathKind::Directory) return Error{"'" + dir + "' is not a run directory"};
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
  auto runKind = pathKind(run);
  if (!runKind) return runKind.error();
  const bool isDir = *runKind == PathKind::Directory;
  const std::string path = isDir ? RunFiles(run).trajectory() : run;
  auto kind = pathKind(path);
  if (!kind) return kind.error();
  if (*kind == PathKind::Missing) {
    auto series = pathKind(RunFiles(run).series());
    if (isDir && series && *series == PathKind::File)
      return Error{"run '" + run +
                   "' has no trajectory.bin: it was run with --no-frames or "
                   "by an older rubble; run it again (frames are recorded by default)"};
    return Error{"'" + run + "' is neither a run directory nor a trajectory file"};
  }
  if (*kind != PathKind::File) return Error{"'" + path + "' is not a trajectory file"};
  auto reader = TrajectoryReader::open(path);
  if (!reader) return reader.error();
  if (reader->frames().empty())
    return Error{"trajectory '" + path + "' holds no complete frame yet"};
  return reader;
}

}  // namespace rubble::sim
