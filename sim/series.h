#pragma once
// The per-quake series (series.csv): one row at the end of every period, just before the next
// quake (DESIGN.md §3). Columns are one table (kSeriesColumns in series.cpp), documented in
// docs/FORMATS.md; the CSV header line is generated from it.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/grains.h"
#include "sim/result.h"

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
  double modes[8] = {};           ///< A_1..A_8: angular Fourier amplitudes of the surface-shell
                                  ///< large grains (sim/angular_modes.h)
  std::int64_t lobes = 0;         ///< significant dominant mode (0 = none): number of lobes
  double lobeSignificance = 0.0;  ///< A_dominant / random-placement noise
  std::int64_t steps = 0;         ///< steps integrated in the period (fewer after a rest skip)
  std::int64_t restSkipped = 0;   ///< 1 if rest detection ended the period early
};

/// Observes the world at a period end; `previous` holds the positions at the previous period
/// end (empty for the first row) for the displacement columns.
SeriesRow observePeriodEnd(const World& world, const GrainState* previous);

/// The CSV header line (with trailing newline).
std::string seriesHeader();
/// One CSV line (with trailing newline).
std::string formatSeriesRow(const SeriesRow& row);
/// Column names in order, and each one's unit and meaning, for docs and readers.
struct SeriesColumn {
  const char* name;
  const char* unit;
  const char* doc;
};
const std::vector<SeriesColumn>& seriesColumns();

}  // namespace rubble::sim

namespace rubble::sim {
/// Parses a series.csv written by formatSeriesRow (columns matched by header name, so older
/// files with fewer columns still read); errors name the file and line.
Result<std::vector<SeriesRow>> parseSeriesCsv(const std::string& text, const std::string& source);
}  // namespace rubble::sim
