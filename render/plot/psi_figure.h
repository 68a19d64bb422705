#pragma once
// The paper's Fig. 3: Ψ against quakes with the exponential fit shown (sim::shownFit) and a
// semilogarithmic inset of Ψ∞ − Ψ; several runs overlaid with a legend.

#include <string>
#include <vector>

#include "render/plot/plot.h"
#include "sim/io/run_directory.h"

namespace rubble::render::plot {

/// Legend line of a run: its label and the fit shown ("Ψ∞ = … ± …, τ = … ± …"), or why none.
std::string fitLabel(const sim::RunRecord& run);
/// More runs than this put the legend under the axes instead of in their top left corner.
constexpr int kLegendInsideMax = 4;
/// Fig. 3 of the runs; `inset` adds the semilog panel of Ψ∞ − Ψ.
Figure psiFigure(const std::vector<sim::RunRecord>& runs, bool inset, int width, int height);

}  // namespace rubble::render::plot
