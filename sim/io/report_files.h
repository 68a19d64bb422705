#pragma once
// The tables of `rubble report` (docs/FORMATS.md): report.md (one row per run: parameters, the
// fit shown, mobility, α_S, lobes; links to the figures written) and report.json.

#include <string>
#include <vector>

#include "sim/io/run_directory.h"

namespace rubble::sim {

/// report.md; `figures` are the file names of the figures written beside it.
std::string reportMarkdown(const std::vector<RunRecord>& runs,
                           const std::vector<std::string>& figures);
/// report.json.
std::string reportJson(const std::vector<RunRecord>& runs);

}  // namespace rubble::sim
