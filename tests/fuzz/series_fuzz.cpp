// libFuzzer target: the series.csv reader (sim/io/series_csv.h) and the analysis of what it
// reads (sim/analysis/run_analysis.h: the fits, the mobility window, the lobes), in both row
// modes. A series read back must write out and read back as the same rows, bit for bit.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "sim/analysis/run_analysis.h"
#include "sim/io/series_csv.h"

namespace {

bool sameBits(const rubble::sim::SeriesRow& a, const rubble::sim::SeriesRow& b) {
  for (const rubble::sim::SeriesColumn& c : rubble::sim::seriesColumns()) {
    const double x = c.get(a), y = c.get(b);
    if (std::memcmp(&x, &y, sizeof x) != 0) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rubble::sim;
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (SeriesRows mode : {SeriesRows::OnePerQuake, SeriesRows::AsWritten}) {
    auto rows = parseSeriesCsv(text, "<fuzz>", mode);
    if (!rows) {
      if (rows.error().message.empty()) std::abort();
      continue;
    }
    std::string written = seriesHeader();
    for (const SeriesRow& r : *rows) written += formatSeriesRow(r);
    auto again = parseSeriesCsv(written, "<written>", mode);
    if (!again || again->size() != rows->size()) std::abort();
    for (std::size_t i = 0; i < rows->size(); ++i)
      if (!sameBits((*rows)[i], (*again)[i])) std::abort();
    if (mode == SeriesRows::OnePerQuake && !rows->empty()) {
      const RunAnalysis a = analyzeSeries(*rows);
      (void)describeFit(shownFit(a));
    }
  }
  return 0;
}
