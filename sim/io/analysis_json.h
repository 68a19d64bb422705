#pragma once
// A run's analysis (sim/analysis/run_analysis.h) as the "analysis" object of summary.json
// (docs/FORMATS.md).

#include "sim/analysis/run_analysis.h"
#include "sim/io/json_writer.h"

namespace rubble::sim {

/// Writes the analysis as the "analysis" object of a summary.
void writeAnalysis(JsonWriter& json, const RunAnalysis& a);

}  // namespace rubble::sim
