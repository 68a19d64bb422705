#pragma once
// `rubble report` as one call: the paper's cross-run figures that apply to the runs
// (render/plot/paper_figures.h) and the tables (sim/io/report_files.h), written into a directory.

#include <string>
#include <vector>

#include "sim/io/run_directory.h"
#include "sim/result.h"

namespace rubble::render::plot {

/// What writeReport wrote.
struct ReportOutcome {
  std::vector<std::string> figures;  ///< figure files written (names inside the directory)
  std::vector<std::string> skipped;  ///< figures with nothing to draw (no run has a fit), with why
  std::vector<std::string> failed;   ///< figures that could not be written, with the error
  std::size_t fitted = 0;            ///< runs whose shown fit holds
};
/// Writes the figures, report.md and report.json (one row per run) and points.md, points.csv and
/// points.json (per parameter point, over its seeds) into `dir` (created). Errors: the directory or
/// the tables cannot be written; a figure that fails is listed in `failed`.
sim::Result<ReportOutcome> writeReport(const std::vector<sim::RunRecord>& runs,
                                       const std::string& dir);

}  // namespace rubble::render::plot
