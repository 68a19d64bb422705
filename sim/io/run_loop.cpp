#include "sim/io/run_loop.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>

#include "sim/analysis/series_recorder.h"
#include "sim/backends/soft/soft_backend.h"
#include "sim/io/atomic_file.h"
#include "sim/io/checkpoint.h"
#include "sim/io/frame_recorder.h"
#include "sim/io/run_directory.h"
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
};

Result<Start> startRun(const RunRequest& req, const RunFiles& files) {
  Start s;
  if (req.resume) {
    auto bytes = readFile(files.checkpoint());
    if (!bytes)
      return Error{"--resume: no checkpoint in '" + req.outDir + "' (" + bytes.error().message +
                   ")"};
    auto cp = decodeCheckpoint(*bytes, files.checkpoint());
    if (!cp) return cp.error();
    auto text = readFile(files.series());
    if (!text) return text.error();
    auto rows = parseSeriesCsv(*text, files.series());
    if (!rows) return rows.error();
    if (static_cast<std::int64_t>(rows->size()) < cp->seriesRows)
      return Error{files.series() + " has " + std::to_string(rows->size()) +
                   " rows but the checkpoint expects " + std::to_string(cp->seriesRows)};
    rows->resize(static_cast<std::size_t>(cp->seriesRows));
    s.series = std::move(*rows);
    s.world = std::move(cp->world);
    return s;
  }
  std::error_code ec;
  if (std::filesystem::exists(files.series(), ec) && !req.force)
    return Error{"'" + req.outDir +
                 "' already holds a run (series.csv); use --resume to continue it, --force to "
                 "replace it, or another --out"};
  auto created = World::create(req.scene);
  if (!created) return created.error();
  s.world = std::move(*created);
  s.relaxed = s.world->relaxInitialOverlaps();
  return s;
}

}  // namespace

Result<RunOutcome> executeRun(const RunRequest& req, const RunHooks& hooks) {
  namespace fs = std::filesystem;
  RunFiles files(req.outDir);
  RunOutcome out;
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
  if (!req.resume) {
    std::error_code ec;
    fs::create_directories(req.outDir, ec);
    if (ec) return Error{"cannot create run directory '" + req.outDir + "': " + ec.message()};
    fs::remove(files.checkpoint(), ec);
    if (Status s = writeFileAtomic(files.scene(), formatScene(req.scene)); !s) return s.error();
  }

  Log log(files.log());
  log.line("stability: " + stability.verdict());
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

  // Trajectory frames for pictures and movies: open, afterStep each step, sync before checkpoints.
  FrameRecorder recorder(req.frames, files.trajectory());
  if (Status s = recorder.open(*world, req.resume); !s) return s.error();
  log.line(recorder.note());

  SeriesRecorder series;
  series.resume(std::move(start->series), world->state());  // a resume starts at a period end
  // The last period end, encoded (~0.1 ms a quake): a failed run's final checkpoint is the last
  // healthy state, not the broken one, and --resume continues from it.
  std::string lastGood;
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
    // Every write follows a period end (or a failure after one), so the checkpoint is the state
    // encoded there; a run that failed before its first period end has none.
    if (!lastGood.empty()) {
      if (Status s = writeFileAtomic(files.checkpoint(), lastGood); !s) return s;
      out.checkpointed = true;
    }
    return writeFileAtomic(files.summary(), dumpJson(summaryJson(*world, series.rows(), timing(),
                                                                 status, out.failure)));
  };
  auto stopAsked = [&] { return hooks.stop && hooks.stop->load(std::memory_order_relaxed); };

  auto lastCheckpoint = began;
  Status ioError = okStatus();
  // Row 0 is the state after the collapse period; the loop ends with row `quakes`.
  bool done = !series.empty() && series.rows().back().quake >= req.quakes;
  while (!done) {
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
    bool stop = false;
    {
      StageTimer timer(req.profile ? &observing : nullptr);
      const SeriesRow& row = series.observe(*world);
      lastGood = encodeCheckpoint(*world, static_cast<std::int64_t>(series.rows().size()));
      done = row.quake >= req.quakes;
      if (hooks.onPeriodEnd) hooks.onPeriodEnd(row, *world);
      stop = stopAsked();
      const auto now = std::chrono::steady_clock::now();
      if (done || stop ||
          now - lastCheckpoint > std::chrono::duration<double>(req.checkpointSeconds)) {
        ioError = writeAll(done ? "completed" : stop ? "interrupted" : "running");
        lastCheckpoint = now;
      }
    }
    world->addObserveTime(observing);
    if (!ioError) break;
    if (stop) {
      out.interrupted = true;
      break;
    }
  }
  const RunTiming t = timing();
  out.wallSeconds = t.wallSeconds;
  out.steps = t.steps;
  out.completed = done && out.failure.empty();
  out.series = series.rows();
  out.profile = world->profile();
  if (!ioError) return ioError.error();

  if (!out.failure.empty()) {
    log.line("FAILED: " + out.failure);
    // The series so far, a summary saying why, and the checkpoint of the last period end.
    if (Status s = writeAll("failed"); !s) return s.error();
  } else if (out.interrupted) {
    log.line("interrupted at quake " + std::to_string(out.series.back().quake) +
             "; checkpoint written, continue with --resume");
  } else {
    log.line("completed " + std::to_string(req.quakes) + " quakes in " +
             std::to_string(out.wallSeconds) + " s, " + std::to_string(out.usPerStep()) +
             " us/step");
  }
  if (req.resume) out.checkpointed = true;  // it started from one, still in place
  return out;
}

}  // namespace rubble::sim
