#pragma once
// The paper's cross-run figures for runs that vary one parameter or a few, chosen from the
// parameters that differ between the runs: Fig. 4 (Ψ∞, τ against T_S√g), Figs. 5 and 8
// (mobility and α_S against μ), Figs. 6–7 (τ and Ψ∞ against mobility), Figs. 9–10 (against J*).
// Seeds of one parameter point are one point with error bars (± standard error over the seeds).

#include <string>
#include <utility>
#include <vector>

#include "render/plot/plot.h"
#include "sim/io/run_directory.h"

namespace rubble::render::plot {

/// The figures that apply to `runs`, each with its file name ("fig4_strength.png", …).
std::vector<std::pair<std::string, Figure>> paperFigures(const std::vector<sim::RunRecord>& runs);

}  // namespace rubble::render::plot
