// rubble report RUN|SWEEP... --out DIR: the paper's cross-run figures (Figs. 4-10) for runs that
// vary one parameter or a few (seeds of one point as mean ± standard error), a markdown and JSON
// table of every run's analysis, and the table per parameter point.

#include <cstdio>
#include <memory>

#include "app/command.h"
#include "render/plot/report.h"
#include "sim/io/run_directory.h"
#include "sim/io/sweep_dir.h"

namespace rubble::app {
namespace {

struct ReportArgs {
  std::vector<std::string> runs;
  std::string out = "report";
};

// A sweep directory stands for the run directories of its done jobs.
sim::Result<std::vector<std::string>> runDirs(const std::vector<std::string>& args) {
  std::vector<std::string> dirs;
  for (const std::string& arg : args) {
    if (!sim::isSweepDir(arg)) {
      dirs.push_back(arg);
      continue;
    }
    auto sweep = sim::openSweepDir(arg);
    if (!sweep) return sweep.error();
    std::size_t done = 0;
    for (const sim::SweepJob& j : sweep->jobs)
      if (sim::readJobState(*sweep, j.index).status == sim::JobStatus::Done) {
        dirs.push_back(sweep->runDir(j.index));
        ++done;
      }
    std::printf("sweep %s: %zu of %zu jobs done\n", arg.c_str(), done, sweep->jobs.size());
    if (!done) return sim::Error{"sweep '" + arg + "' has no finished job yet"};
  }
  return dirs;
}

int execute(const ReportArgs& a) {
  auto dirs = runDirs(a.runs);
  if (!dirs) return fail("report", dirs.error());
  auto runs = sim::loadRuns(*dirs);
  if (!runs) return fail("report", runs.error());
  auto r = render::plot::writeReport(*runs, a.out);
  if (!r) return fail("report", r.error().message, kExitFailure);
  for (const std::string& s : r->skipped) std::printf("skipped %s\n", s.c_str());
  for (const std::string& f : r->figures) std::printf("wrote %s/%s\n", a.out.c_str(), f.c_str());
  for (const std::string& e : r->failed) std::fprintf(stderr, "rubble report: %s\n", e.c_str());
  std::printf(
      "wrote %s/report.md and report.json (%zu runs, %zu with a fit), points.md/csv/json (per "
      "parameter point over its seeds)\n",
      a.out.c_str(), runs->size(), r->fitted);
  return r->failed.empty() ? kExitOk : kExitFailure;
}

}  // namespace

Action defineReport(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  app.add_option("RUN", a->runs, "run directories, or sweep directories (their done jobs)")
      ->required();
  app.add_option("--out", a->out, "output directory (default report)");
  return [a] { return execute(*a); };
}

}  // namespace rubble::app
