// rubble sweep SPEC --out DIR [--jobs N] [--resume] [--force] [--dry-run]
//              [--slurm [--partition P] [--time T] [--cpus-per-task C] [--mem M] [--account A]
//              [--qos Q] [--wait]]
// rubble sweep status DIR
// rubble sweep --task K DIR   (one job; what the local pool and every Slurm array task run)

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "app/command.h"
#include "app/options.h"
#include "app/progress.h"
#include "sim/io/atomic_file.h"
#include "sim/io/path_status.h"
#include "sim/io/process_pool.h"
#include "sim/io/run_loop.h"
#include "sim/io/scene_io.h"
#include "sim/io/sweep_dir.h"
#include "sim/io/sweep_slurm.h"

namespace rubble::app {
namespace {

namespace fs = std::filesystem;

int fail(const std::string& message, int code) { return app::fail("sweep", message, code); }

std::string selfPath() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("rubble") : p.string();
}

std::string lastLines(const std::string& file, int n) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string out;
  for (std::size_t i = lines.size() > static_cast<std::size_t>(n) ? lines.size() - n : 0;
       i < lines.size(); ++i)
    out += "    " + lines[i] + "\n";
  return out;
}

// One job, in this process: the library run loop into the job's run directory, resumed from
// its checkpoint when it has one. Exit: 0 done, 1 failed, 130 interrupted, 2 bad input.
int runTask(std::size_t k, const std::string& dir) {
  auto sweep = sim::openSweepDir(dir);
  if (!sweep) return fail(sweep.error().message, kExitUsage);
  if (k >= sweep->jobs.size())
    return fail("--task " + std::to_string(k) + ": the sweep has jobs 0.." +
                    std::to_string(sweep->jobs.size() - 1),
                kExitUsage);
  const sim::SweepJob& job = sweep->jobs[k];
  if (sim::readJobState(*sweep, k).status == sim::JobStatus::Done) {
    std::printf("job %zu (%s): already done\n", k, job.id.c_str());
    return kExitOk;
  }
  char host[256] = "?";
  gethostname(host, sizeof host - 1);
  (void)sim::writeJobState(
      *sweep, k, {sim::JobStatus::Running, std::string(host) + " pid " + std::to_string(getpid())});
  auto scene = sim::jobScene(sweep->base, job);
  if (!scene) {
    (void)sim::writeJobState(*sweep, k, {sim::JobStatus::Failed, scene.error().message});
    return fail(scene.error().message, kExitUsage);
  }
  sim::RunRequest req;
  req.scene = *scene;
  req.sceneSource = dir + "/" + sim::kSweepSceneFile + " + job " + std::to_string(k);
  req.outDir = sweep->runDir(k);
  req.quakes = sweep->spec.quakes;
  auto checkpoint = sim::pathKind(req.outDir + "/checkpoint.bin");
  if (!checkpoint) {
    (void)sim::writeJobState(*sweep, k, {sim::JobStatus::Failed, checkpoint.error().message});
    return fail(checkpoint.error().message, kExitUsage);
  }
  req.resume = *checkpoint != sim::PathKind::Missing;
  req.force = !req.resume;  // a directory without a checkpoint holds nothing worth keeping
  req.frames.enabled = sweep->spec.frames;
  std::printf("job %zu (%s): %s %s\n", k, job.id.c_str(), req.resume ? "resuming" : "starting",
              req.outDir.c_str());
  std::fflush(stdout);
  InterruptGuard guard;  // SIGINT from the pool or the terminal: checkpoint and stop
  sim::RunHooks hooks;
  hooks.stop = &InterruptGuard::stop();
  hooks.onWarning = [](const std::string& m) { std::printf("warning: %s\n", m.c_str()); };
  auto out = sim::executeRun(req, hooks);
  if (!out) {
    (void)sim::writeJobState(*sweep, k, {sim::JobStatus::Failed, out.error().message});
    return fail("job " + std::to_string(k) + ": " + out.error().message, kExitFailure);
  }
  if (out->interrupted) {
    (void)sim::writeJobState(*sweep, k, {sim::JobStatus::Interrupted, "checkpointed"});
    return kExitInterrupted;
  }
  if (!out->failure.empty() || !out->completed) {
    const std::string why = out->failure.empty() ? "stopped before its last quake" : out->failure;
    (void)sim::writeJobState(*sweep, k, {sim::JobStatus::Failed, why});
    return fail("job " + std::to_string(k) + ": " + why, kExitFailure);
  }
  char wall[64];
  std::snprintf(wall, sizeof wall, "%.1f s", out->wallSeconds);
  (void)sim::writeJobState(*sweep, k, {sim::JobStatus::Done, wall});
  std::printf("job %zu (%s): done, %lld quakes in %s\n", k, job.id.c_str(),
              static_cast<long long>(sweep->spec.quakes), wall);
  return kExitOk;
}

// Counts, failures with their logs, and results.csv rewritten from the finished jobs.
int statusOf(const std::string& dir, bool quiet = false) {
  auto sweep = sim::openSweepDir(dir);
  if (!sweep) return fail(sweep.error().message, kExitUsage);
  std::size_t counts[5] = {};
  std::string failed, running;
  for (const sim::SweepJob& j : sweep->jobs) {
    const sim::JobState s = sim::readJobState(*sweep, j.index);
    ++counts[static_cast<int>(s.status)];
    if (s.status == sim::JobStatus::Failed)
      failed += "  job " + std::to_string(j.index) + " (" + j.id + "): " + s.detail + "\n    log " +
                sweep->logFile(j.index) + ":\n" + lastLines(sweep->logFile(j.index), 4);
    if (s.status == sim::JobStatus::Running || s.status == sim::JobStatus::Interrupted)
      running += "  job " + std::to_string(j.index) + " (" + j.id +
                 "): " + sim::jobStatusName(s.status) + " " + s.detail + "\n";
  }
  auto results = sim::sweepResultsCsv(*sweep);
  if (!results) return fail(results.error().message, kExitFailure);
  if (auto s = sim::writeFileAtomic(dir + "/" + sim::kSweepResultsFile, *results); !s)
    return fail(s.error().message, kExitFailure);
  if (!quiet) {
    std::printf(
        "sweep '%s' in %s: %zu jobs: %zu done, %zu pending, %zu running, %zu interrupted, "
        "%zu failed\n",
        sweep->spec.name.c_str(), dir.c_str(), sweep->jobs.size(), counts[2], counts[0], counts[1],
        counts[4], counts[3]);
    if (!running.empty())
      std::printf(
          "running or interrupted (a running job whose process is gone was killed: "
          "--resume continues it from its checkpoint):\n%s",
          running.c_str());
    if (!failed.empty()) std::printf("failed:\n%s", failed.c_str());
    std::printf("results of the %zu done jobs: %s/%s\n", counts[2], dir.c_str(),
                sim::kSweepResultsFile);
  }
  return counts[3] ? kExitFailure : kExitOk;
}

// The unfinished jobs on this machine, `slots` at a time, one progress view for all.
int runLocal(const sim::SweepDir& sweep, const std::vector<std::size_t>& todo, int slots) {
  const std::string self = selfPath();
  std::vector<sim::PoolTask> tasks;
  for (std::size_t k : todo)
    tasks.push_back({k, {self, "sweep", "--task", std::to_string(k), sweep.dir}, sweep.logFile(k)});
  // Ctrl-C reaches the jobs (same process group), a SIGTERM to the pool is passed on: each job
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
                         lastLines(sweep.logFile(e.id), 6).c_str());
        }
        draw();
      },
      &InterruptGuard::stop());
  bar.finish();
  if (!status) return fail(status.error().message, kExitFailure);
  statusOf(sweep.dir, true);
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
  const std::string dir = fs::absolute(sweep.dir).lexically_normal().string();
  std::error_code ec;
  fs::create_directories(dir + "/slurm", ec);
  const std::string script = dir + "/slurm/array.sh";
  if (auto s = sim::writeFileAtomic(
          script, sim::slurmArrayScript(sweep.spec.name, dir, selfPath(), todo, options));
      !s)
    return fail(s.error().message, kExitFailure);
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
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
    statusOf(sweep.dir, true);
    return fail("sbatch " + std::string(wait ? "reported failed tasks" : "failed") +
                    " (rubble sweep status " + sweep.dir + " lists them)",
                kExitFailure);
  }
  if (wait) return statusOf(sweep.dir);
  std::printf("submitted: rubble sweep status %s follows it\n", sweep.dir.c_str());
  return kExitOk;
}

struct SweepArgs {
  std::string spec, out, statusDir;  // spec: the SPEC file, or the sweep DIR with --task
  long long jobs = 1, task = -1, cpus = 1;
  bool resume = false, force = false, dryRun = false, slurm = false, wait = false;
  sim::SlurmOptions slurmOptions;
};

int execute(const SweepArgs& a, const CLI::App& status) {
  if (status.parsed()) return statusOf(a.statusDir);
  if (a.task >= 0) {
    if (a.spec.empty()) return fail("--task K takes the sweep DIR", kExitUsage);
    return runTask(static_cast<std::size_t>(a.task), a.spec);
  }
  if (a.out.empty()) return fail("--out DIR is required", kExitUsage);
  if (a.wait && !a.slurm) return fail("--wait needs --slurm", kExitUsage);
  if (a.spec.empty() && !a.resume)
    return fail("expected a SPEC file (or --resume --out DIR)", kExitUsage);
  const std::string& dir = a.out;
  if (!a.spec.empty()) {
    auto text = sim::readFile(a.spec);
    if (!text) return fail("cannot read sweep file '" + a.spec + "'", kExitUsage);
    auto spec = sim::parseSweepSpec(*text, a.spec);
    if (!spec) return fail(spec.error().message, kExitUsage);
    const std::size_t count = sim::sweepJobCount(*spec);
    if (count > sim::kMaxSweepJobs && !a.force)
      return fail(a.spec + " expands to " + std::to_string(count) + " jobs, more than " +
                      std::to_string(sim::kMaxSweepJobs) +
                      " (check the grid; --force runs it anyway)",
                  kExitUsage);
    auto base = sim::loadScene(spec->scenePath);
    if (!base) return fail(base.error().message, kExitUsage);
    auto jobs = sim::expandSweep(*spec, *base);
    if (!jobs) return fail(jobs.error().message, kExitUsage);
    const std::string baseText = sim::formatScene(*base);
    if (sim::isSweepDir(dir)) {
      if (!a.resume)
        return fail("'" + dir + "' already holds a sweep: --resume continues it", kExitUsage);
      auto oldSpec = sim::readFile(dir + "/" + sim::kSweepSpecFile);
      auto oldBase = sim::readFile(dir + "/" + sim::kSweepSceneFile);
      if (!oldSpec || !oldBase || *oldSpec != *text || *oldBase != baseText)
        return fail("'" + a.spec + "' or its scene differs from the sweep in '" + dir +
                        "': resume without SPEC (rubble sweep --resume --out " + dir +
                        "), or start a new --out",
                    kExitUsage);
    } else {
      if (auto s = sim::createSweepDir(dir, *text, baseText, *spec, *jobs); !s)
        return fail(s.error().message, kExitFailure);
      std::printf("sweep '%s': %zu jobs in %s (%s/%s)\n", spec->name.c_str(), jobs->size(),
                  dir.c_str(), dir.c_str(), sim::kSweepJobsFile);
    }
  } else if (!sim::isSweepDir(dir)) {
    return fail("'" + dir + "' holds no sweep to resume", kExitUsage);
  }

  auto sweep = sim::openSweepDir(dir);
  if (!sweep) return fail(sweep.error().message, kExitUsage);
  std::vector<std::size_t> todo;
  for (const sim::SweepJob& j : sweep->jobs)
    if (sim::readJobState(*sweep, j.index).status != sim::JobStatus::Done) todo.push_back(j.index);
  if (todo.empty()) {
    std::printf("every job of '%s' is done\n", dir.c_str());
    return statusOf(dir, true);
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
