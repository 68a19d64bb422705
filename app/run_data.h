#pragma once
// A finished (or running) run directory read back: its resolved scene, series and analysis.
// Used by plot, report and compare.

#include <string>
#include <vector>

#include "sim/result.h"
#include "sim/analysis/run_analysis.h"
#include "sim/scene.h"
#include "sim/analysis/series.h"

namespace rubble::app {

struct RunData {
  std::string dir;                     ///< run directory
  std::string label;                   ///< legend label: scene name, or the directory's name
  sim::SceneDef scene;                 ///< from scene.toml
  std::vector<sim::SeriesRow> series;  ///< from series.csv
  sim::RunAnalysis analysis;           ///< fit, mobility, α_S, lobes
};

/// The fit a figure shows: the form with a free Ψ0 when it holds and Ψ0 differs from 0 by more
/// than 3 standard errors (the initial mixture is not at Ψ = 0), else the paper's form. Check
/// ok() before using it.
const sim::ExponentialFit& shownFit(const RunData& run);

/// Reads DIR/scene.toml and DIR/series.csv and analyses the series.
sim::Result<RunData> loadRun(const std::string& dir);
/// Reads several; the first error wins. Labels are made unique (name, then directory).
sim::Result<std::vector<RunData>> loadRuns(const std::vector<std::string>& dirs);

}  // namespace rubble::app
