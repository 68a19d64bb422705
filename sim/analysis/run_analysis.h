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
  double psiStart = 0.0;     ///< Ψ of row 0 (the collapsed pile)
  double psiScatter = 0.0;   ///< the series' own scatter: rms of Ψ's quake-to-quake steps / √2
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
/// the form with a free Ψ0, whatever its verdict, when the series starts away from 0 — Ψ of
/// row 0 more than 3 times the series' own scatter from 0 (the collapsed pile is not at Ψ = 0:
/// the paper's form would jump from 0 to the data in the first quake and pass that jump for a
/// fast rise) — or when it finds a rise (ok or unresolved) where the paper's form finds none;
/// else the paper's form.
/// Check ok() before using its numbers; unresolved() has only tauLow (describeFit words both).
const ExponentialFit& shownFit(const RunAnalysis& analysis);

}  // namespace rubble::sim
