// rubble columns: every series.csv column with its unit and meaning (markdown).

#include <cstdio>

#include "app/command.h"
#include "sim/io/series_csv.h"

namespace rubble::app {

Action defineColumns(CLI::App&) {
  return [] {
    std::fputs(sim::seriesColumnsMarkdown().c_str(), stdout);
    return kExitOk;
  };
}

}  // namespace rubble::app
