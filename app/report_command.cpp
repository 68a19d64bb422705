// rubble report RUN... --out DIR: the paper's cross-run figures (Figs. 4-10) for runs that vary
// one parameter or a few, plus a markdown and JSON table of every run's analysis.

#include <cstdio>
#include <memory>

#include "app/command.h"
#include "render/plot/report.h"
#include "sim/io/run_directory.h"

namespace rubble::app {
namespace {

struct ReportArgs {
  std::vector<std::string> runs;
  std::string out = "report";
};

int execute(const ReportArgs& a) {
  auto runs = sim::loadRuns(a.runs);
  if (!runs) return fail("report", runs.error());
  auto r = render::plot::writeReport(*runs, a.out);
  if (!r) return fail("report", r.error().message, kExitFailure);
  for (const std::string& s : r->skipped) std::printf("skipped %s\n", s.c_str());
  for (const std::string& f : r->figures) std::printf("wrote %s/%s\n", a.out.c_str(), f.c_str());
  for (const std::string& e : r->failed) std::fprintf(stderr, "rubble report: %s\n", e.c_str());
  std::printf("wrote %s/report.md and report.json (%zu runs, %zu with a fit)\n", a.out.c_str(),
              runs->size(), r->fitted);
  return r->failed.empty() ? kExitOk : kExitFailure;
}

}  // namespace

Action defineReport(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  app.add_option("RUN", a->runs, "run directories")->required();
  app.add_option("--out", a->out, "output directory (default report)");
  return [a] { return execute(*a); };
}

}  // namespace rubble::app
