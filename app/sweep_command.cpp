// rubble sweep SPEC --out DIR [--jobs N] [--resume] [--force] [--dry-run]
//              [--slurm [--partition P] [--time T] [--cpus-per-task C] [--mem M] [--account A]
//              [--qos Q] [--wait]]
// rubble sweep status DIR
// rubble sweep --task K DIR   (one job; what the local pool and every Slurm array task run)

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/command.h"
#include "app/options.h"
#include "app/sweep_modes.h"
#include "sim/io/atomic_file.h"
#include "sim/io/series_csv.h"
#include "sim/io/sweep_run.h"

namespace rubble::app {
namespace {

namespace fs = std::filesystem;

int fail(const std::string& message, int code) { return app::fail("sweep", message, code); }

// One job in this process. Exit: 0 done, 1 failed, 130 interrupted, 2 bad input.
int runTask(std::size_t k, const std::string& dir) {
  auto sweep = sim::openSweepDir(dir);
  if (!sweep) return fail(sweep.error().message, kExitUsage);
  InterruptGuard guard;  // SIGINT from the pool (or Slurm's SIGTERM): checkpoint, exit 130
  sim::RunHooks hooks;
  hooks.stop = &InterruptGuard::stop();
  hooks.onWarning = [](const std::string& m) { std::printf("warning: %s\n", m.c_str()); };
  auto out = sim::runSweepTask(*sweep, k, hooks, [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  });
  if (!out) return fail(out.error().message, kExitUsage);
  const std::string job = "job " + std::to_string(k) + " (" + sweep->jobs[k].id + ")";
  if (out->status == sim::JobStatus::Interrupted) return kExitInterrupted;
  if (out->status == sim::JobStatus::Failed) return fail(job + ": " + out->detail, kExitFailure);
  std::printf("%s: done, %lld quakes in %s\n", job.c_str(),
              static_cast<long long>(sweep->spec.quakes), out->detail.c_str());
  return kExitOk;
}

// Counts, failures with their logs; results.csv rewritten from the finished jobs.
}  // namespace

int sweepStatus(const std::string& dir, bool quiet) {
  auto sweep = sim::openSweepDir(dir);
  if (!sweep) return fail(sweep.error().message, kExitUsage);
  auto p = sim::sweepProgress(*sweep);
  if (!p) return fail(p.error().message, kExitFailure);
  using S = sim::JobStatus;
  if (quiet) return p->count(S::Failed) ? kExitFailure : kExitOk;
  std::printf(
      "sweep '%s' in %s: %zu jobs: %zu done, %zu pending, %zu running, %zu interrupted, "
      "%zu failed\n",
      sweep->spec.name.c_str(), dir.c_str(), sweep->jobs.size(), p->count(S::Done),
      p->count(S::Pending), p->count(S::Running), p->count(S::Interrupted), p->count(S::Failed));
  if (!p->unfinished.empty())
    std::printf(
        "running or interrupted (a running job whose process is gone was killed: "
        "--resume continues it from its checkpoint):\n");
  for (std::size_t k : p->unfinished) {
    const sim::JobState st = sim::readJobState(*sweep, k);
    const auto quake = sim::lastSeriesQuake(sweep->runDir(k) + "/series.csv");
    const std::string at = quake ? ", series at quake " + std::to_string(*quake) + " of " +
                                       std::to_string(sweep->spec.quakes)
                                 : ", no series row yet";
    std::printf("  job %zu (%s): %s %s%s\n", k, sweep->jobs[k].id.c_str(),
                sim::jobStatusName(st.status), st.detail.c_str(), at.c_str());
  }
  if (!p->failed.empty()) std::printf("failed:\n");
  for (std::size_t k : p->failed)
    std::printf("  job %zu (%s): %s\n    log %s:\n%s", k, sweep->jobs[k].id.c_str(),
                sim::readJobState(*sweep, k).detail.c_str(), sweep->logFile(k).c_str(),
                sim::lastLines(sweep->logFile(k), 4).c_str());
  std::printf("results of the %zu done jobs: %s/%s\n", p->count(S::Done), dir.c_str(),
              sim::kSweepResultsFile);
  return p->count(S::Failed) ? kExitFailure : kExitOk;
}

namespace {

struct SweepArgs {
  std::string spec, out, statusDir;  // spec: the SPEC file, or the sweep DIR with --task
  long long jobs = 1, task = -1, cpus = 1;
  bool resume = false, force = false, dryRun = false, slurm = false, wait = false;
  sim::SlurmOptions slurmOptions;
};

int execute(const SweepArgs& a, const CLI::App& status) {
  if (status.parsed()) return sweepStatus(a.statusDir, false);
  if (a.task >= 0) {
    if (a.spec.empty()) return fail("--task K takes the sweep DIR", kExitUsage);
    return runTask(static_cast<std::size_t>(a.task), a.spec);
  }
  if (a.out.empty()) return fail("--out DIR is required", kExitUsage);
  if (a.wait && !a.slurm) return fail("--wait needs --slurm", kExitUsage);
  if (a.spec.empty() && !a.resume)
    return fail("expected a SPEC file (or --resume --out DIR)", kExitUsage);
  const std::string& dir = a.out;
  std::string note;
  auto sweep = sim::prepareSweep(a.spec, dir, a.resume, a.force, note);
  if (!sweep) return fail(sweep.error().message, kExitUsage);
  if (!note.empty()) std::printf("%s\n", note.c_str());
  const std::vector<std::size_t> todo = sim::unfinishedJobs(*sweep);
  if (todo.empty()) {
    std::printf("every job of '%s' is done\n", dir.c_str());
    return sweepStatus(dir, true);
  }
  if (a.slurm) {
    sim::SlurmOptions o = a.slurmOptions;
    o.cpusPerTask = static_cast<int>(a.cpus);
    return submitSlurm(*sweep, todo, o, a.dryRun, a.wait);
  }
  if (a.dryRun) {
    for (std::size_t k : todo) std::printf("  job %zu: %s\n", k, sweep->jobs[k].id.c_str());
    std::printf("dry run: %zu jobs to run\n", todo.size());
    return kExitOk;
  }
  return runLocal(*sweep, todo, static_cast<int>(a.jobs));
}

}  // namespace

Action defineSweep(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  app.add_option("SPEC", a->spec, "sweep file (TOML; docs/CAMPAIGNS.md), or with --task the DIR");
  app.add_option("--out", a->out, "sweep directory");
  app.add_option("--jobs", a->jobs, "jobs at once on this machine (default 1)")
      ->check(wholeIn(1, 4096));
  app.add_flag("--resume", a->resume, "continue the sweep in --out: only unfinished jobs run");
  app.add_flag("--force", a->force, "accept a sweep of more than 10000 jobs");
  app.add_flag("--dry-run", a->dryRun, "write the sweep directory (and Slurm script), run nothing");
  app.add_flag("--slurm", a->slurm, "write an sbatch job array of the unfinished jobs, submit it");
  app.add_option("--partition", a->slurmOptions.partition, "Slurm partition");
  app.add_option("--time", a->slurmOptions.time, "Slurm time limit per job, e.g. 02:00:00");
  app.add_option("--cpus-per-task", a->cpus, "Slurm CPUs per job (default 1)")
      ->check(wholeIn(1, 4096));
  app.add_option("--mem", a->slurmOptions.mem, "Slurm memory per job, e.g. 1G");
  app.add_option("--account", a->slurmOptions.account, "Slurm account");
  app.add_option("--qos", a->slurmOptions.qos, "Slurm QOS");
  app.add_flag("--wait", a->wait, "with --slurm: wait for the array to end (sbatch --wait)");
  app.add_option("--task", a->task,
                 "run job K of the sweep DIR in this process (what the pool "
                 "and each Slurm array task run)")
      ->check(wholeIn(0, 1LL << 40));
  CLI::App* status = app.add_subcommand("status",
                                        "what is done, failures with their logs; "
                                        "rewrites results.csv");
  status->add_option("DIR", a->statusDir, "sweep directory")->required();
  return [a, status] { return execute(*a, *status); };
}

}  // namespace rubble::app
