#pragma once
// The paper's Fig. 3 layout: Ψ against quakes with the exponential fit and a semilog inset of
// Ψ∞ - Ψ, several runs overlaid. Used by `rubble plot` and `rubble shell`.

#include <vector>

#include "app/run_data.h"
#include "render/plot/plot.h"

namespace rubble::app {

/// Builds the figure; `inset` adds the semilog panel. Sizes in pixels.
render::plot::Figure psiFigure(const std::vector<RunData>& runs, bool inset, int width, int height);

}  // namespace rubble::app
