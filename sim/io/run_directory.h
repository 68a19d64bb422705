#pragma once
// A run directory (docs/FORMATS.md): its file names, and a run read back from them (the resolved
// scene, the series and its analysis) for plot, report, compare, sweeps and the viewer.

#include <string>
#include <vector>

#include "sim/analysis/run_analysis.h"
#include "sim/analysis/series.h"
#include "sim/io/trajectory.h"
#include "sim/result.h"
#include "sim/scene.h"

namespace rubble::sim {

/// Standard file names inside a run directory.
struct RunFiles {
  explicit RunFiles(std::string dir) : dir(std::move(dir)) {}
  std::string dir;
  std::string scene() const { return dir + "/scene.toml"; }
  std::string series() const { return dir + "/series.csv"; }
  std::string summary() const { return dir + "/summary.json"; }
  std::string checkpoint() const { return dir + "/checkpoint.bin"; }
  std::string log() const { return dir + "/log.txt"; }
  std::string trajectory() const { return dir + "/trajectory.bin"; }
  /// Every file a run writes, in the order above (the lock file, run.lock, aside).
  std::vector<std::string> all() const {
    return {scene(), series(), summary(), checkpoint(), log(), trajectory()};
  }
};

/// The run files `files.dir` holds now (paths). Any of them marks the directory as a run's, so
/// a new run without --force is refused even when series.csv was deleted. An error when one
/// cannot be looked at (a symlink loop, no permission) or is not a regular file: a run replaces
/// files only, never a directory, FIFO or device put in one's place.
Result<std::vector<std::string>> presentRunFiles(const RunFiles& files);

/// A run read back from its directory.
struct RunRecord {
  std::string dir;                ///< run directory
  std::string label;              ///< legend label: scene name, or the directory's name
  SceneDef scene;                 ///< from scene.toml
  std::vector<SeriesRow> series;  ///< from series.csv
  RunAnalysis analysis;           ///< of the series: fits, mobility, α_S, lobes
};

/// The run directory a scene gets when no --out is given: "runs/" + prefix + the scene's name
/// made a safe file name (letters, digits, '.', '_', '-'; others as '_'; at most 80 bytes; never
/// "." or ".."), so no name writes outside runs/, into runs/ itself, or past NAME_MAX.
std::string defaultRunDir(const std::string& sceneName, const std::string& prefix = "");

/// Reads DIR/scene.toml and DIR/series.csv and analyses the series.
Result<RunRecord> loadRun(const std::string& dir);
/// Reads several; the first error wins. Labels are made unique (name, then directory).
Result<std::vector<RunRecord>> loadRuns(const std::vector<std::string>& dirs);
/// Opens RUN's frames: a run directory (its trajectory.bin) or a trajectory file. Errors say why
/// there are none (recording off, not a run) and what to do.
Result<TrajectoryReader> openTrajectory(const std::string& run);

}  // namespace rubble::sim
