#pragma once
// Figures of `rubble compare`: Ψ against quakes for every backend and seed, with each
// backend's mean and spread, and the difference of the means (docs/BACKENDS.md).

#include <string>
#include <vector>

#include "render/plot/plot.h"
#include "sim/analysis/compare_table.h"

namespace rubble::render::plot {

/// Top: every seed's Ψ(n) (thin), each backend's mean (thick) and mean ± sd band, one colour per
/// backend. Bottom: mean Ψ of each other backend minus the first's, with a ±2 standard-error
/// band from the seed spread, and the zero line.
Figure comparePsiFigure(const std::vector<sim::CompareRun>& runs,
                        const std::vector<std::string>& backends, std::int64_t quakes,
                        const std::string& title);

}  // namespace rubble::render::plot
