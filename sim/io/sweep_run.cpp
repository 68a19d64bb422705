#include "sim/io/sweep_run.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "sim/io/atomic_file.h"
#include "sim/io/path_status.h"
#include "sim/io/scene_io.h"

namespace rubble::sim {


Result<SweepDir> prepareSweep(const std::string& specPath, const std::string& dir, bool resume,
                              bool force, std::string& note) {
  if (!specPath.empty()) {
    auto text = readFile(specPath);
    if (!text) return Error{"cannot read sweep file '" + specPath + "'"};
    auto spec = parseSweepSpec(*text, specPath);
    if (!spec) return spec.error();
    const std::size_t count = sweepJobCount(*spec);
    if (count > kMaxSweepJobs && !force)
      return Error{specPath + " expands to " + std::to_string(count) + " jobs, more than " +
                   std::to_string(kMaxSweepJobs) + " (check the grid; --force runs it anyway)"};
    auto base = loadScene(spec->scenePath);
    if (!base) return base.error();
    auto jobs = expandSweep(*spec, *base);
    if (!jobs) return jobs.error();
    const std::string baseText = formatScene(*base);
    if (isSweepDir(dir)) {
      if (!resume) return Error{"'" + dir + "' already holds a sweep: --resume continues it"};
      auto oldSpec = readFile(dir + "/" + kSweepSpecFile);
      auto oldBase = readFile(dir + "/" + kSweepSceneFile);
      if (!oldSpec || !oldBase || *oldSpec != *text || *oldBase != baseText)
        return Error{"'" + specPath + "' or its scene differs from the sweep in '" + dir +
                     "': resume without SPEC (rubble sweep --resume --out " + dir +
                     "), or start a new --out"};
    } else {
      if (Status s = createSweepDir(dir, *text, baseText, *spec, *jobs); !s) return s.error();
      note = "sweep '" + spec->name + "': " + std::to_string(jobs->size()) + " jobs in " + dir +
             " (" + dir + "/" + kSweepJobsFile + ")";
    }
  } else if (!isSweepDir(dir)) {
    return Error{"'" + dir + "' holds no sweep to resume"};
  }
  return openSweepDir(dir);
}

std::vector<std::size_t> unfinishedJobs(const SweepDir& sweep) {
  std::vector<std::size_t> todo;
  for (const SweepJob& j : sweep.jobs)
    if (readJobState(sweep, j.index).status != JobStatus::Done) todo.push_back(j.index);
  return todo;
}

Result<TaskOutcome> runSweepTask(const SweepDir& sweep, std::size_t k, const RunHooks& hooks,
                                 const std::function<void(const std::string&)>& say) {
  if (k >= sweep.jobs.size())
    return Error{"--task " + std::to_string(k) + ": the sweep has jobs 0.." +
                 std::to_string(sweep.jobs.size() - 1)};
  const SweepJob& job = sweep.jobs[k];
  const JobState was = readJobState(sweep, k);
  if (was.status == JobStatus::Done) {
    if (say) say("job " + std::to_string(k) + " (" + job.id + "): already done");
    return TaskOutcome{JobStatus::Done, was.detail};
  }
  char host[256] = "?";
  gethostname(host, sizeof host - 1);
  (void)writeJobState(sweep, k,
                      {JobStatus::Running, std::string(host) + " pid " + std::to_string(getpid())});
  auto finish = [&](JobStatus status, const std::string& detail) {
    (void)writeJobState(sweep, k, {status, detail});
    return TaskOutcome{status, detail};
  };
  auto scene = jobScene(sweep.base, job);
  if (!scene) return finish(JobStatus::Failed, scene.error().message);
  RunRequest req;
  req.scene = *scene;
  req.sceneSource = sweep.dir + "/" + kSweepSceneFile + " + job " + std::to_string(k);
  req.outDir = sweep.runDir(k);
  req.quakes = sweep.spec.quakes;
  auto checkpoint = pathKind(req.outDir + "/checkpoint.bin");  // never throws
  if (!checkpoint) return finish(JobStatus::Failed, checkpoint.error().message);
  req.resume = *checkpoint != PathKind::Missing;
  req.force = !req.resume;  // a directory without a checkpoint holds nothing worth keeping
  req.frames.enabled = sweep.spec.frames;
  if (say)
    say("job " + std::to_string(k) + " (" + job.id +
        "): " + (req.resume ? "resuming " : "starting ") + req.outDir);
  auto out = executeRun(req, hooks);
  if (!out) return finish(JobStatus::Failed, out.error().message);
  if (out->interrupted) return finish(JobStatus::Interrupted, "checkpointed");
  if (!out->failure.empty() || !out->completed)
    return finish(JobStatus::Failed,
                  out->failure.empty() ? "stopped before its last quake" : out->failure);
  char wall[64];
  std::snprintf(wall, sizeof wall, "%.1f s", out->wallSeconds);
  return finish(JobStatus::Done, wall);
}

Result<SweepProgress> sweepProgress(const SweepDir& sweep) {
  SweepProgress p;
  for (const SweepJob& j : sweep.jobs) {
    const JobStatus s = readJobState(sweep, j.index).status;
    ++p.counts[static_cast<int>(s)];
    if (s == JobStatus::Failed) p.failed.push_back(j.index);
    if (s == JobStatus::Running || s == JobStatus::Interrupted) p.unfinished.push_back(j.index);
  }
  auto results = sweepResultsCsv(sweep);
  if (!results) return results.error();
  if (Status s = writeFileAtomic(sweep.dir + "/" + kSweepResultsFile, *results); !s)
    return s.error();
  return p;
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

}  // namespace rubble::sim
