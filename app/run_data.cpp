#include "app/run_data.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "app/run_session.h"
#include "sim/io/atomic_file.h"
#include "sim/io/scene_io.h"
#include "sim/io/series_csv.h"

namespace rubble::app {

const sim::ExponentialFit& shownFit(const RunData& r) {
  const sim::ExponentialFit& paper = r.analysis.fit;
  const sim::ExponentialFit& offset = r.analysis.offsetFit;
  // The free-Ψ0 form when the initial mixture is measurably not at Ψ = 0 (the paper's form then
  // bends its curve to pass through 0 and misplaces Ψ∞), or when the paper's form fails.
  if (offset.ok() && (!paper.ok() || std::abs(offset.psi0) > 3.0 * offset.psi0Error)) return offset;
  return paper;
}

sim::Result<RunData> loadRun(const std::string& dir) {
  RunFiles files(dir);
  if (!std::filesystem::is_directory(dir))
    return sim::Error{"'" + dir + "' is not a run directory"};
  auto scene = sim::loadScene(files.scene());
  if (!scene) return scene.error();
  auto text = sim::readFile(files.series());
  if (!text) return text.error();
  auto series = sim::parseSeriesCsv(*text, files.series());
  if (!series) return series.error();
  if (series->empty()) return sim::Error{files.series() + " has no rows yet"};
  RunData run;
  run.dir = dir;
  run.label = scene->name;
  run.scene = *scene;
  run.series = std::move(*series);
  run.analysis = sim::analyzeSeries(run.series);
  return run;
}

sim::Result<std::vector<RunData>> loadRuns(const std::vector<std::string>& dirs) {
  std::vector<RunData> runs;
  for (const std::string& d : dirs) {
    auto r = loadRun(d);
    if (!r) return r.error();
    runs.push_back(std::move(*r));
  }
  std::multiset<std::string> names;
  for (const RunData& r : runs) names.insert(r.label);
  for (RunData& r : runs)
    if (names.count(r.label) > 1) r.label = std::filesystem::path(r.dir).filename().string();
  return runs;
}

}  // namespace rubble::app
