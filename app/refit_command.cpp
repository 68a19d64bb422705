// rubble refit RUN...: each run's summary.json analysis recomputed from its series.csv with this
// build's fit rule (docs/OBSERVABLES.md), for runs an older binary analysed.

#include <cstdio>
#include <memory>

#include "app/command.h"
#include "sim/io/run_directory.h"
#include "sim/io/summary.h"

namespace rubble::app {

Action defineRefit(CLI::App& app) {
  auto runs = std::make_shared<std::vector<std::string>>();
  app.add_option("RUN", *runs, "run directories")->required();
  return [runs] {
    int code = kExitOk;
    for (const std::string& dir : *runs) {
      if (sim::Status s = sim::refitSummary(dir); !s) {
        code = fail("refit", s.error());  // the others are still refitted
        continue;
      }
      auto run = sim::loadRun(dir);
      std::printf("%s: %s\n", dir.c_str(),
                  run ? sim::describeFit(sim::shownFit(run->analysis)).c_str() : "refitted");
    }
    return code;
  };
}

}  // namespace rubble::app
