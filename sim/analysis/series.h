#pragma once
// The per-quake series: one row of observables at the end of every period, just before the next
// quake (docs/OBSERVABLES.md). The columns are one table, seriesColumns(), which the CSV file
// (sim/io/series_csv.h), `rubble columns` and docs/FORMATS.md all follow.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/analysis/angular_modes.h"
#include "sim/grains.h"

namespace rubble::sim {

class World;

/// One row: observables of the pile at a period end.
struct SeriesRow {
  std::int64_t quake = 0;         ///< quakes so far (0 = after the initial collapse)
  double time = 0.0;              ///< t [s]
  double psi = 1.0;               ///< ψ, paper eq. 3
  double bigPsi = 0.0;            ///< Ψ, paper eq. 4
  double kinetic = 0.0;           ///< kinetic energy, translation + rotation [J]
  double rotational = 0.0;        ///< of which rotation [J] (J* = 1e4 grains keep spinning)
  double maxSpeed = 0.0;          ///< largest grain speed [m/s]
  std::int64_t contacts = 0;      ///< touching grain pairs
  double coordination = 0.0;      ///< mean contacts per grain, 2 contacts / n
  double maxOverlap = 0.0;        ///< max δ / min(R_i, R_j) over the period's steps
  double slidingFraction = 0.0;   ///< α_S: sliding / touching contact-steps over the period
  double restSliding = 0.0;       ///< α_S at rest: sliding / touching contacts at the period end
  double comOffset = 0.0;         ///< |r_cm| [m]
  double comKinetic = 0.0;        ///< kinetic energy of the centre-of-mass motion [J]
  double dAll = 0.0;              ///< d̄: mean |Δr| since the previous period end [m]
  double dSmall = 0.0;            ///< d̄_s: the same over small grains [m]
  double dLarge = 0.0;            ///< d̄_l: the same over large grains [m]
  std::array<double, kAngularModes> modes{};  ///< A_1..A_8: angular Fourier amplitudes of the surface-shell
                                  ///< large grains (sim/angular_modes.h)
  std::int64_t lobes = 0;         ///< significant dominant mode (0 = none): number of lobes
  double lobeSignificance = 0.0;  ///< A_dominant / random-placement noise
  std::int64_t steps = 0;         ///< steps integrated in the period (fewer after a rest skip)
  std::int64_t restSkipped = 0;   ///< 1 if rest detection ended the period early
};

/// Observes the world at a period end; `previous` holds the positions at the previous period
/// end (empty for the first row) for the displacement columns.
SeriesRow observePeriodEnd(const World& world, const GrainState* previous);

/// One column of the series: name, unit, meaning, and how to read and write it in a row.
struct SeriesColumn {
  const char* name;                    ///< CSV header name, e.g. "Psi"
  const char* unit;                    ///< "" when dimensionless
  const char* doc;                     ///< one-line meaning
  double (*get)(const SeriesRow&);     ///< the row's value as a double
  void (*set)(SeriesRow&, double);     ///< stores a value read back
  bool integer;                        ///< written without a fractional part
};
/// Every column, in file order.
const std::vector<SeriesColumn>& seriesColumns();

}  // namespace rubble::sim
