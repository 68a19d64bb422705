#include "sim/io/run_loop.h"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>

#include "sim/analysis/series_recorder.h"
#include "sim/backends/soft/soft_backend.h"
#include "sim/io/atomic_file.h"
#include "sim/io/checkpoint.h"
#include "sim/io/frame_recorder.h"
#include "sim/io/path_status.h"
#include "sim/io/run_directory.h"
#include "sim/io/run_lock.h"
#include "sim/io/scene_io.h"
#include "sim/io/series_csv.h"
#include "sim/io/summary.h"
#include "sim/stability.h"
#include "sim/world.h"

namespace rubble::sim {
namespace {

// log.txt: one time-stamped line per event, appended and flushed at once.
class Log {
 public:
  explicit Log(const std::string& path) : out_(path, std::ios::app) {}
  void line(const std::string& text) {
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    out_ << stamp << " " << text << "\n";
    out_.flush();
  }

 private:
  std::ofstream out_;
};

std::string seriesText(const std::vector<SeriesRow>& rows) {
  std::string text = seriesHeader();
  for (const auto& r : rows) text += formatSeriesRow(r);
  return text;
}

// The world and series a run starts from: a checkpoint and its series (resume), or the scene.
struct Start {
  std::unique_ptr<World> world;
  std::vector<SeriesRow> series;
  RelaxReport relaxed;
  bool rewriteScene = false;  // scene.toml is missing on resume: write the checkpoint's
};

// On resume, scene.toml (what plot and report read) must describe the checkpoint's physics
// (what the run continues): an edit would label the run with a scene it never ran.
Status checkSceneFile(const RunFiles& files, const SceneDef& checkpointScene, Start& s) {
  auto kind = pathKind(files.scene());
  if (!kind) return kind.error();
  if (*kind == PathKind::Missing) {
    s.rewriteScene = true;
    return okStatus();
  }
  auto onDisk = loadScene(files.scene());
  if (!onDisk)
    return Error{"--resume: " + onDisk.error().message + "; " + files.scene() +
                 " must describe the checkpoint's scene (delete it to have it written again)"};
  const auto diff = sceneDifferences(checkpointScene, *onDisk);
  if (diff.empty()) return okStatus();
  return Error{"--resume: " + files.scene() + " was edited after the run began (" +
               describeDifferences(diff, "the checkpoint", "scene.toml") +
               "); --resume continues the checkpoint's physics, so restore those values, or run "
               "the edited scene as a new run (rubble run " +
               files.scene() + " --out NEW_DIR)"};
}

Result<Start> resumeRun(const RunRequest& req, const RunFiles& files) {
  Start s;
  auto bytes = readFile(files.checkpoint());
  if (!bytes)
    return Error{"--resume: no checkpoint in '" + req.outDir + "' (" + bytes.error().message + ")"};
  auto cp = decodeCheckpoint(*bytes, files.checkpoint());
  if (!cp) return cp.error();
  bytes->clear();
  bytes->shrink_to_fit();
  auto text = readFile(files.series());
  if (!text) return text.error();
  auto rows = parseSeriesCsv(*text, files.series());
  if (!rows) return rows.error();
  const std::int64_t kept = cp->seriesRows;
  if (kept < 1 || static_cast<std::int64_t>(rows->size()) < kept)
    return Error{files.series() + " has " + std::to_string(rows->size()) +
                 " rows but the checkpoint expects " + std::to_string(kept)};
  // parseSeriesCsv checked that the rows count quakes 0, 1, 2, …: the last one kept must be the
  // period end the checkpoint holds.
  const SeriesRow& last = (*rows)[static_cast<std::size_t>(kept - 1)];
  if (last.quake != cp->world->period())
    return Error{files.series() + " row " + std::to_string(kept) + " is quake " +
                 std::to_string(last.quake) + ", but checkpoint.bin holds the end of quake " +
                 std::to_string(cp->world->period())};
  rows->resize(static_cast<std::size_t>(kept));
  if (Status st = checkSceneFile(files, cp->world->scene(), s); !st) return st.error();
  if (req.sceneMustMatch) {
    const auto diff = sceneDifferences(cp->world->scene(), req.scene);
    if (!diff.empty())
      return Error{"--resume: the run in '" + req.outDir + "' was made with " +
                   describeDifferences(diff, "that run", "this command") +
                   "; a resumed run keeps the physics it began with, so start a new one "
                   "(--force, or another --out)"};
  }
  s.series = std::move(*rows);
  s.world = std::move(cp->world);
  return s;
}

Result<Start> startRun(const RunRequest& req, const RunFiles& files) {
  if (req.resume) return resumeRun(req, files);
  Start s;
  auto present = presentRunFiles(files);
  if (!present) return present.error();
  if (!present->empty() && !req.force) {
    std::string names;
    for (const std::string& p : *present)
      names += (names.empty() ? "" : ", ") + p.substr(files.dir.size() + 1);
    return Error{"'" + req.outDir + "' already holds a run (" + names +
                 "); use --resume to continue it, --force to replace it, or another --out"};
  }
  auto created = World::create(req.scene);
  if (!created) return created.error();
  s.world = std::move(*created);
  s.relaxed = s.world->relaxInitialOverlaps();
  return s;
}

// The run directory, made if need be (a new run) and locked for this writer.
Result<RunLock> openRunDirectory(const RunRequest& req) {
  auto kind = pathKind(req.outDir);
  if (!kind) return kind.error();
  if (req.resume && *kind != PathKind::Directory)
    return Error{"--resume: no checkpoint in '" + req.outDir + "' (" +
                 (*kind == PathKind::Missing ? "no such directory" : "it is not a directory") +
                 ")"};
  if (!req.resume && *kind != PathKind::Directory) {
    if (*kind != PathKind::Missing)
      return Error{"--out '" + req.outDir + "' exists and is not a directory"};
    std::error_code ec;
    std::filesystem::create_directories(req.outDir, ec);
    if (ec) return ioError("cannot create run directory '" + req.outDir + "': " + ec.message());
  }
  return RunLock::acquire(req.outDir);
}

}  // namespace

Result<RunOutcome> executeRun(const RunRequest& req, const RunHooks& hooks) {
  RunFiles files(req.outDir);
  RunOutcome out;
  auto stopAsked = [&] { return hooks.stop && hooks.stop->load(std::memory_order_relaxed); };
  // What it will cost, before anything is made: a new run from its scene alone.
  auto judge = [&](const SceneDef& scene, const FramePlan& plan, std::int64_t rowsDone) -> Status {
    const RunEstimate estimate = estimateRun(scene, req.quakes, plan, rowsDone);
    if (hooks.onEstimate) hooks.onEstimate(estimate);
    const std::string why = whyItDoesNotFit(estimate, probeMachine(req.outDir));
    if (!why.empty() && !req.ignoreEstimate) return Error{"refusing to run: " + why};
    if (!why.empty() && hooks.onWarning) hooks.onWarning("--force: " + why);
    return okStatus();
  };
  if (!req.resume)
    if (Status s = judge(req.scene, req.frames, 0); !s) return s.error();
  // One writer per directory (sim/io/run_lock.h), held until this function returns.
  auto lock = openRunDirectory(req);
  if (!lock) return lock.error();
  auto start = startRun(req, files);
  if (!start) return start.error();
  std::unique_ptr<World> world = std::move(start->world);
  world->setProfiling(req.profile);
  if (req.threads >= 0)
    if (auto* soft = dynamic_cast<soft::SoftBackend*>(&world->backend()))
      soft->useThreads(req.threads);  // no bit changes (contact_forces.h)
  out.resumedRows = static_cast<std::int64_t>(start->series.size());

  // Every run checks its time step before it steps (docs/STABILITY.md).
  const StabilityReport stability = analyzeStability(world->scene(), world->model(), world->rAst());
  if (stability.pastLimit && !world->scene().allowUnstableDt)
    return Error{"refusing to run: " + stability.verdict()};
  if ((stability.pastLimit || stability.closeToLimit) && hooks.onWarning)
    hooks.onWarning(stability.verdict());
  // ... and the centre-of-mass mode of its field (a warning: the run is the model as asked).
  const CentreOfMassMode& com = stability.centreOfMass;
  if (com.unstable() && hooks.onWarning) hooks.onWarning(com.verdict());
  if (!req.resume) {
    // A replaced run's checkpoint must not outlive it: a new run that fails before its first
    // period end would otherwise leave the old run's state beside its own series.
    if (::unlink(files.checkpoint().c_str()) != 0 && errno != ENOENT)
      return ioError("cannot remove the old '" + files.checkpoint() + "': " + std::strerror(errno));
  }
  if (!req.resume || start->rewriteScene)
    if (Status s = writeFileAtomic(files.scene(), formatScene(world->scene())); !s)
      return s.error();

  Log log(files.log());
  log.line("stability: " + stability.verdict());
  log.line(com.verdict());
  const RelaxReport& relaxed = start->relaxed;
  if (relaxed.iterations > 0)
    log.line("relaxed initial overlaps from " + std::to_string(relaxed.initialOverlap) + " to " +
             std::to_string(relaxed.finalOverlap) + " of the smaller radius in " +
             std::to_string(relaxed.iterations) + " iterations");
  log.line(std::string(req.resume ? "resume" : "start") + " scene '" + world->scene().name +
           "' from " + (req.resume ? files.checkpoint() : req.sceneSource) + ", backend " +
           world->scene().backend + ", dt " + std::to_string(world->dt()) + " s, R_ast " +
           std::to_string(world->rAst()) + " (" + world->rAstRule() + "), target " +
           std::to_string(req.quakes) + " quakes");
  if (start->rewriteScene) log.line("scene.toml was missing: written from the checkpoint");

  // Trajectory frames for pictures and movies: open, afterStep each step, sync before checkpoints.
  FrameRecorder recorder(req.frames, files.trajectory());
  if (Status s = recorder.open(*world, req.resume); !s) return s.error();
  // A resume is judged with the recording plan its trajectory holds.
  if (req.resume)
    if (Status s = judge(world->scene(), recorder.plan(), out.resumedRows); !s) return s.error();
  log.line(recorder.note());
  if (!recorder.warning().empty()) {
    log.line("warning: " + recorder.warning());
    if (hooks.onWarning) hooks.onWarning(recorder.warning());
  }

  SeriesRecorder series;
  series.resume(std::move(start->series), world->state());  // a resume starts at a period end
  // The last period end, encoded (~0.1 ms a quake): a failed or interrupted run's final
  // checkpoint is the last period end, not the state it stopped in, and --resume continues
  // from it. `lastGoodOnDisk` says checkpoint.bin holds it already, so a stop asked in the
  // middle of a long period writes nothing big (a period longer than checkpointSeconds always
  // ends with its checkpoint written).
  std::string lastGood;
  bool lastGoodOnDisk = false;
  const auto began = std::chrono::steady_clock::now();
  const std::int64_t stepsBefore = world->stepsTaken();
  auto timing = [&] {
    return RunTiming{
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count(),
        world->stepsTaken() - stepsBefore};
  };
  auto writeAll = [&](const std::string& status) -> Status {
    if (Status s = writeFileAtomic(files.series(), seriesText(series.rows())); !s) return s;
    if (Status s = recorder.sync(); !s) return s;  // frames on disk before the checkpoint
    if (!lastGood.empty() && !lastGoodOnDisk) {
      if (Status s = writeFileAtomic(files.checkpoint(), lastGood); !s) return s;
      lastGoodOnDisk = true;
    }
    out.checkpointed = out.checkpointed || lastGoodOnDisk;
    return writeFileAtomic(files.summary(), dumpJson(summaryJson(*world, series.rows(), timing(),
                                                                 status, out.failure)));
  };

  auto lastCheckpoint = began;
  Status ioError = okStatus();
  // Row 0 is the state after the collapse period; the loop ends with row `quakes`.
  bool done = !series.empty() && series.rows().back().quake >= req.quakes;
  if (hooks.onStepping) hooks.onStepping();
  while (!done) {
    // One relaxed load per step: a signal stops a run of any size within one step.
    if (stopAsked()) {
      out.interrupted = true;
      break;
    }
    const StepOutcome r = world->step();
    if (r == StepOutcome::Failed) {
      out.failure = world->failure();
      break;
    }
    if (Status s = recorder.afterStep(*world, r == StepOutcome::PeriodEnd); !s) {
      ioError = s;
      break;
    }
    if (r != StepOutcome::PeriodEnd) continue;
    double observing = 0.0;  // the row, the encoded checkpoint and any writes, for the profile
    {
      StageTimer timer(req.profile ? &observing : nullptr);
      const SeriesRow& row = series.observe(*world);
      lastGood = encodeCheckpoint(*world, static_cast<std::int64_t>(series.rows().size()));
      lastGoodOnDisk = false;
      done = row.quake >= req.quakes;
      if (hooks.onPeriodEnd) hooks.onPeriodEnd(row, *world);
      const auto now = std::chrono::steady_clock::now();
      if (done || now - lastCheckpoint > std::chrono::duration<double>(req.checkpointSeconds)) {
        ioError = writeAll(done ? "completed" : "running");
        lastCheckpoint = now;
      }
    }
    world->addObserveTime(observing);
    if (!ioError) break;
  }
  if (ioError && out.interrupted) ioError = writeAll("interrupted");
  const RunTiming t = timing();
  out.wallSeconds = t.wallSeconds;
  out.steps = t.steps;
  out.completed = done && out.failure.empty() && !out.interrupted;
  out.series = series.rows();
  out.profile = world->profile();
  if (req.resume) out.checkpointed = true;  // it started from one, still in place
  if (!ioError) return ioError.error();

  if (!out.failure.empty()) {
    log.line("FAILED: " + out.failure);
    // The series so far, a summary saying why, and the checkpoint of the last period end.
    if (Status s = writeAll("failed"); !s) return s.error();
  } else if (out.interrupted) {
    log.line("interrupted in period " + std::to_string(world->period()) + " at step " +
             std::to_string(world->stepInPeriod()) + "; " +
             (out.series.empty()
                  ? std::string("no period has ended yet, so there is no checkpoint")
                  : "checkpoint.bin holds the end of quake " +
                        std::to_string(out.series.back().quake) + "; continue with --resume"));
  } else {
    log.line("completed " + std::to_string(req.quakes) + " quakes in " +
             std::to_string(out.wallSeconds) + " s, " + std::to_string(out.usPerStep()) +
             " us/step");
  }
  return out;
}

}  // namespace rubble::sim
