#pragma once
// What a run's series says about the paper's questions (docs/OBSERVABLES.md): the Ψ fit, the
// mobility over the first τ quakes, the sliding fraction and the lobes.

#include <vector>

#include "sim/analysis/segregation_fit.h"
#include "sim/analysis/series.h"

namespace rubble::sim {

/// Mean displacements between consecutive quakes over the first τ quakes (paper §IV B).
struct Mobility {
  double dAll = 0.0;       ///< d̄ [m]
  double dSmall = 0.0;     ///< d̄_s [m]
  double dLarge = 0.0;     ///< d̄_l [m]
  int quakes = 0;          ///< quakes averaged (rows 1..quakes)
  bool coversTau = false;  ///< false when the run is shorter than τ (or τ unknown): all rows used
};

struct RunAnalysis {
  ExponentialFit fit;        ///< Ψ(n) = Ψ∞ (1 - e^{-n/τ}), rows n >= 0 (the paper's form)
  ExponentialFit offsetFit;  ///< Ψ0 + (Ψ∞ - Ψ0)(1 - e^{-n/τ}): the initial mixture's Ψ free
  Mobility mobility;
  double alphaS = 0.0;        ///< mean of alpha_s over the rows of the mobility window
  double alphaSRest = 0.0;    ///< mean of alpha_s_rest over the same rows
  double coordination = 0.0;  ///< mean coordination at period ends, same rows
  int finalLobes = 0;         ///< lobes of the last row
  double meanLobes = 0.0;     ///< mean lobes over the last quarter of the rows
};

/// Analyses a series (rows in quake order, row 0 first).
RunAnalysis analyzeSeries(const std::vector<SeriesRow>& rows);

/// The fit a plot, summary, report or comparison shows (the one policy; docs/OBSERVABLES.md):
/// the form with a free Ψ0 when it finds a rise (ok or unresolved) and Ψ0 differs from 0 by
/// more than 3 standard errors (the collapsed pile is not at Ψ = 0: the paper's form would bend
/// through 0 and misplace Ψ∞), or when the paper's form finds none; else the paper's form.
/// Check ok() before using its numbers; unresolved() has only tauLow (describeFit words both).
const ExponentialFit& shownFit(const RunAnalysis& analysis);

}  // namespace rubble::sim
