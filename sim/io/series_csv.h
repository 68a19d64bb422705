#pragma once
// series.csv (docs/FORMATS.md): one line per SeriesRow, the columns of seriesColumns() in order
// under a header line of their names.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/analysis/series.h"
#include "sim/result.h"

namespace rubble::sim {

/// The CSV header line (with trailing newline).
std::string seriesHeader();
/// One CSV line (with trailing newline); integers without a fraction, doubles round-trip exact.
std::string formatSeriesRow(const SeriesRow& row);
/// Which rows a series file may hold.
enum class SeriesRows {
  OnePerQuake,  ///< a run's series.csv: quakes 0, 1, 2, … in order (anything else is damage)
  AsWritten,    ///< another program's table in the same columns (LAMMPS): any quakes
};
/// Parses a series.csv written by formatSeriesRow (columns matched by header name, so older
/// files with fewer columns still read); errors name the file and line.
Result<std::vector<SeriesRow>> parseSeriesCsv(const std::string& text, const std::string& source,
                                              SeriesRows rows = SeriesRows::OnePerQuake);
/// The quake of the last complete row of the series file at `path`, read from the file's tail
/// (so cheap on a long run being written); nullopt when the file is missing or holds no row.
std::optional<std::int64_t> lastSeriesQuake(const std::string& path);
/// The columns as markdown (column, unit, meaning): docs/FORMATS.md.
std::string seriesColumnsMarkdown();

}  // namespace rubble::sim
