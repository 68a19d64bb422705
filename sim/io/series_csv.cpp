#include "sim/io/series_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace rubble::sim {
namespace {

constexpr double kMaxWhole = 9.0e15;  // below 2^53: every whole number up to it is exact

}  // namespace

std::optional<std::int64_t> lastSeriesQuake(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  const std::streamoff size = in.tellg();
  if (size <= 0) return std::nullopt;  // empty, or not a file (a directory reads as -1)
  constexpr std::streamoff kTail = 8192;  // a row is ~600 bytes
  const std::streamoff from = std::max<std::streamoff>(0, size - kTail);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.seekg(from);
  if (!in.read(tail.data(), static_cast<std::streamsize>(tail.size()))) return std::nullopt;
  // The last line that ends in a newline: a row being written may be cut short.
  const std::size_t end = tail.rfind('\n');
  if (end == std::string::npos || end == 0) return std::nullopt;
  const std::size_t start = tail.rfind('\n', end - 1);
  if (start == std::string::npos && from > 0) return std::nullopt;  // a line longer than kTail
  const std::size_t begin = start == std::string::npos ? 0 : start + 1;
  std::int64_t quake = 0;
  const char* first = tail.data() + begin;
  const char* last = tail.data() + end;
  const auto [ptr, ec] = std::from_chars(first, last, quake);
  if (ec != std::errc() || ptr == first || (ptr != last && *ptr != ',')) return std::nullopt;
  return quake;  // (the header's first cell is "quake": no number, so no row)
}

Result<std::vector<SeriesRow>> parseSeriesCsv(const std::string& text, const std::string& source,
                                              SeriesRows expected) {
  std::vector<SeriesRow> rows;
  std::istringstream in(text);
  std::string line;
  std::vector<const SeriesColumn*> order;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::istringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (order.empty()) {
      for (const std::string& name : cells) {
        const SeriesColumn* found = nullptr;
        for (const SeriesColumn& d : seriesColumns())
          if (name == d.name) found = &d;
        order.push_back(found);  // unknown columns (from a newer rubble) are skipped
      }
      if (order.empty() || !order[0] || std::string(order[0]->name) != "quake")
        return Error{source + ":1: not a rubble series (first column must be 'quake')"};
      continue;
    }
    if (cells.size() != order.size())
      return Error{source + ":" + std::to_string(lineNo) + ": has " + std::to_string(cells.size()) +
                   " cells, the header has " + std::to_string(order.size())};
    SeriesRow row;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (!order[c]) continue;
      double v = 0.0;
      const char* b = cells[c].data();
      auto res = std::from_chars(b, b + cells[c].size(), v);
      const std::string at = source + ":" + std::to_string(lineNo) + ": column '" + order[c]->name;
      if (res.ec != std::errc() || res.ptr != b + cells[c].size())
        return Error{at + "' holds '" + abbreviate(cells[c]) + "', not a number"};
      // Integer columns go into int64 fields: a fraction, NaN or 1e300 there is damage, and
      // converting it would be undefined behaviour.
      if (order[c]->integer && !(std::abs(v) <= kMaxWhole && v == std::trunc(v)))
        return Error{at + "' holds '" + abbreviate(cells[c]) + "', not a whole number"};
      order[c]->set(row, v);
    }
    // A series has one row per quake, in order from quake 0: a duplicated, missing or
    // reordered row is damage, not data.
    const auto next = static_cast<std::int64_t>(rows.size());
    if (expected == SeriesRows::OnePerQuake && row.quake != next)
      return Error{source + ":" + std::to_string(lineNo) + ": quake " + std::to_string(row.quake) +
                   " where quake " + std::to_string(next) +
                   " belongs (one row per quake, in order from 0)"};
    rows.push_back(row);
  }
  if (order.empty()) return Error{source + ": empty series"};
  return rows;
}

std::string seriesHeader() {
  std::string h;
  for (const SeriesColumn& d : seriesColumns()) h += (h.empty() ? "" : ",") + std::string(d.name);
  return h + "\n";
}

std::string formatSeriesRow(const SeriesRow& row) {
  std::string line;
  char buf[64];
  for (const SeriesColumn& d : seriesColumns()) {
    if (!line.empty()) line += ',';
    const double v = d.get(row);
    auto res = d.integer ? std::to_chars(buf, buf + sizeof buf, static_cast<long long>(v))
                         : std::to_chars(buf, buf + sizeof buf, v);
    line.append(buf, res.ptr);
  }
  return line + "\n";
}

std::string seriesColumnsMarkdown() {
  std::string md = "| column | unit | meaning |\n|---|---|---|\n";
  for (const SeriesColumn& c : seriesColumns())
    md += std::string("| `") + c.name + "` | " + c.unit + " | " + c.doc + " |\n";
  return md;
}

}  // namespace rubble::sim
