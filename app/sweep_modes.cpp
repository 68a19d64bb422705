// The two ways `rubble sweep` runs its unfinished jobs: a pool of processes on this machine with
// one progress view, or an sbatch job array. Both run `rubble sweep --task K DIR` per job.

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/command.h"
#include "app/options.h"
#include "app/progress.h"
#include "app/sweep_modes.h"
#include "sim/io/process_pool.h"
#include "sim/io/sweep_run.h"
#include "sim/io/sweep_slurm.h"

namespace rubble::app {
namespace {

int fail(const std::string& message, int code) { return app::fail("sweep", message, code); }

}  // namespace

std::string selfPath() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("rubble") : p.string();
}

// The unfinished jobs on this machine, `slots` at a time, one progress view for all.
int runLocal(const sim::SweepDir& sweep, const std::vector<std::size_t>& todo, int slots) {
  const std::string self = selfPath();
  std::vector<sim::PoolTask> tasks;
  for (std::size_t k : todo)
    tasks.push_back({k, {self, "sweep", "--task", std::to_string(k), sweep.dir}, sweep.logFile(k)});
  // Ctrl-C or SIGTERM to the pool is passed on to the jobs once (sim/io/process_pool.h): each job
  // checkpoints and exits 130; the pool starts no more and waits for them.
  InterruptGuard guard;
  Progress bar("sweep", static_cast<double>(todo.size()), "jobs");
  std::size_t done = 0, failed = 0, interrupted = 0, active = 0;
  auto draw = [&] {
    bar.update(static_cast<double>(done + failed + interrupted),
               std::to_string(active) + " running, " + std::to_string(failed) + " failed");
  };
  auto status = sim::runProcessPool(
      tasks, slots,
      [&](const sim::PoolEvent& e) {
        if (!e.finished) {
          ++active;
        } else {
          --active;
          const char* what = e.exitCode == 0                  ? "done"
                             : e.exitCode == kExitInterrupted ? "interrupted"
                                                              : "FAILED";
          (e.exitCode == 0 ? done : e.exitCode == kExitInterrupted ? interrupted : failed)++;
          if (!bar.enabled() || e.exitCode != 0)
            std::fprintf(stderr, "%sjob %zu (%s) %s [%zu/%zu finished, %zu running, %zu failed]\n",
                         bar.enabled() ? "\n" : "", e.id, sweep.jobs[e.id].id.c_str(), what,
                         done + failed + interrupted, todo.size(), active, failed);
          if (e.exitCode != 0 && e.exitCode != kExitInterrupted)
            std::fprintf(stderr, "  log %s:\n%s", sweep.logFile(e.id).c_str(),
                         sim::lastLines(sweep.logFile(e.id), 6).c_str());
        }
        draw();
      },
      &InterruptGuard::stop());
  bar.finish();
  if (!status) return fail(status.error().message, kExitFailure);
  sweepStatus(sweep.dir, true);
  std::printf(
      "sweep '%s': %zu done, %zu failed, %zu interrupted of %zu run now; results in "
      "%s/%s\n",
      sweep.spec.name.c_str(), done, failed, interrupted, todo.size(), sweep.dir.c_str(),
      sim::kSweepResultsFile);
  if (interrupted || InterruptGuard::stop() || done + failed + interrupted < todo.size()) {
    std::printf("interrupted: rubble sweep --resume --out %s continues it\n", sweep.dir.c_str());
    return kExitInterrupted;
  }
  return failed ? kExitFailure : kExitOk;
}

int submitSlurm(const sim::SweepDir& sweep, const std::vector<std::size_t>& todo,
                const sim::SlurmOptions& options, bool dryRun, bool wait) {
  auto written = sim::writeSlurmArray(sweep.spec.name, sweep.dir, selfPath(), todo, options);
  if (!written) return fail(written.error().message, kExitFailure);
  const std::string& script = *written;
  std::printf("wrote %s: array %s (%zu unfinished jobs)\n", script.c_str(),
              sim::arrayRanges(todo).c_str(), todo.size());
  if (dryRun) {
    std::printf("dry run: submit it with  sbatch %s\n", script.c_str());
    return kExitOk;
  }
  if (std::system("command -v sbatch > /dev/null 2>&1") != 0) {
    std::printf("sbatch is not on this machine: submit %s where it is\n", script.c_str());
    return kExitOk;
  }
  const std::string cmd = std::string("sbatch ") + (wait ? "--wait " : "") + "'" + script + "'";
  std::printf("%s\n", cmd.c_str());
  std::fflush(stdout);
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    sweepStatus(sweep.dir, true);
    return fail("sbatch " + std::string(wait ? "reported failed tasks" : "failed") +
                    " (rubble sweep status " + sweep.dir + " lists them)",
                kExitFailure);
  }
  if (wait) return sweepStatus(sweep.dir, false);
  std::printf("submitted: rubble sweep status %s follows it\n", sweep.dir.c_str());
  return kExitOk;
}

}  // namespace rubble::app
