#include "app/run_session.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>

#include "app/frame_recorder.h"
#include "app/progress.h"
#include "sim/io/atomic_file.h"
#include "sim/io/checkpoint.h"
#include "sim/io/json_writer.h"
#include "sim/observables.h"
#include "sim/analysis/run_analysis.h"
#include "sim/io/analysis_json.h"
#include "sim/io/scene_io.h"
#include "sim/stability.h"
#include "sim/world.h"
#include "sim/io/series_csv.h"

namespace rubble::app {
namespace {

volatile std::sig_atomic_t gStop = 0;

void onSignal(int) {
  if (gStop) std::_Exit(130);  // second Ctrl-C: leave now (files stay as last written)
  gStop = 1;
}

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

std::string seriesText(const std::vector<sim::SeriesRow>& rows) {
  std::string text = sim::seriesHeader();
  for (const auto& r : rows) text += sim::formatSeriesRow(r);
  return text;
}

std::string summaryJson(const sim::World& w, const RunOutcome& out, const std::string& status) {
  sim::JsonWriter j;
  const sim::SceneDef& s = w.scene();
  j.beginObject();
  j.value("format", "rubble-summary");
  j.value("format_version", 1);
  j.value("rubble_version", RUBBLE_VERSION);
  j.value("status", status);
  if (!out.failure.empty()) j.value("failure", out.failure);
  j.value("scene", s.name);
  j.value("backend", s.backend);
  j.beginObject("parameters");
  j.value("n_large", s.grains.nLarge).value("n_small", s.grains.nSmall);
  j.value("mu", s.contact.mu).value("kn", s.contact.kn).value("gamma", s.contact.gamma);
  j.value("kt", s.kt()).value("g", s.field.g);
  j.value("inertia_scale", s.grains.inertiaScale);  // inf is written as null
  j.value("inertia_frozen", std::isinf(s.grains.inertiaScale));
  j.value("quake_period", s.quake.period).value("quake_duration", s.quake.duration);
  j.value("ts_sqrt_g", s.quake.duration * std::sqrt(s.field.g));
  j.value("seed", static_cast<std::int64_t>(s.init.seed));
  j.value("attractive_dashpot", s.contact.attractiveDashpot);
  j.value("rest_detect", s.rest.detect);
  j.endObject();
  j.value("r_ast", w.rAst()).value("r_ast_rule", w.rAstRule());
  j.value("large_area_fraction", sim::largeAreaFraction(w.model()));
  j.value("psi_max", sim::psiMax(sim::largeAreaFraction(w.model())));
  j.value("dt", w.dt()).value("steps_per_period", w.stepsPerPeriod());
  j.value("quakes_done", out.series.empty() ? std::int64_t{0} : out.series.back().quake);
  j.value("steps_total", w.stepsTaken());
  j.beginObject("timing");
  j.value("wall_seconds", out.wallSeconds).value("steps", out.steps);
  j.value("us_per_step", out.usPerStep());
  j.value("note", "this invocation only (a resumed run reports its own part)");
  j.endObject();
  if (!out.series.empty()) {
    const sim::SeriesRow& last = out.series.back();
    j.beginObject("final");
    j.value("Psi", last.bigPsi).value("psi", last.psi).value("kinetic", last.kinetic);
    j.value("contacts", last.contacts).value("com_offset", last.comOffset);
    j.value("com_kinetic", last.comKinetic);
    j.endObject();
    double maxOffset = 0, maxComKe = 0, maxOverlap = 0;
    for (const auto& r : out.series) {
      maxOffset = std::max(maxOffset, r.comOffset);
      maxComKe = std::max(maxComKe, r.comKinetic);
      maxOverlap = std::max(maxOverlap, r.maxOverlap);
    }
    sim::writeAnalysis(j, sim::analyzeSeries(out.series));
    j.beginObject("health");
    j.value("max_com_offset", maxOffset).value("max_com_kinetic", maxComKe);
    j.value("max_overlap", maxOverlap);
    j.endObject();
  }
  j.endObject();
  return j.str();
}

}  // namespace

sim::Result<RunOutcome> executeRun(const RunRequest& req) {
  namespace fs = std::filesystem;
  RunFiles files(req.outDir);
  RunOutcome out;
  std::unique_ptr<sim::World> world;
  sim::RelaxReport relaxed;
  std::error_code ec;

  if (req.resume) {
    auto bytes = sim::readFile(files.checkpoint());
    if (!bytes)
      return sim::Error{"--resume: no checkpoint in '" + req.outDir + "' (" +
                        bytes.error().message + ")"};
    auto cp = sim::decodeCheckpoint(*bytes, files.checkpoint());
    if (!cp) return cp.error();
    auto text = sim::readFile(files.series());
    if (!text) return text.error();
    auto rows = sim::parseSeriesCsv(*text, files.series());
    if (!rows) return rows.error();
    if (static_cast<std::int64_t>(rows->size()) < cp->seriesRows)
      return sim::Error{files.series() + " has " + std::to_string(rows->size()) +
                        " rows but the checkpoint expects " + std::to_string(cp->seriesRows)};
    rows->resize(static_cast<std::size_t>(cp->seriesRows));
    out.series = std::move(*rows);
    world = std::move(cp->world);
  } else {
    if (fs::exists(files.series()) && !req.force)
      return sim::Error{"'" + req.outDir +
                        "' already holds a run (series.csv); use --resume to "
                        "continue it, --force to replace it, or another --out"};
    auto created = sim::World::create(req.scene);
    if (!created) return created.error();
    world = std::move(*created);
    relaxed = world->relaxInitialOverlaps();
  }
  // Every run checks its time step before it steps (docs/STABILITY.md).
  const sim::StabilityReport stability =
      sim::analyzeStability(world->scene(), world->model(), world->rAst());
  if (stability.pastLimit && !world->scene().allowUnstableDt)
    return sim::Error{"refusing to run: " + stability.verdict()};
  if (stability.pastLimit || stability.closeToLimit)
    std::fprintf(stderr, "rubble run: warning: %s\n", stability.verdict().c_str());
  if (!req.resume) {
    fs::create_directories(req.outDir, ec);
    if (ec) return sim::Error{"cannot create run directory '" + req.outDir + "': " + ec.message()};
    fs::remove(files.checkpoint(), ec);
    if (sim::Status s = sim::writeFileAtomic(files.scene(), sim::formatScene(req.scene)); !s)
      return s.error();
  }

  Log log(files.log());
  log.line("stability: " + stability.verdict());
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
  if (sim::Status s = recorder.open(*world, req.resume); !s) return s.error();
  log.line(recorder.note());

  sim::GrainState previous = world->state();  // positions at the last period end
  // The last period end, encoded (~0.1 ms a quake): a failed run's final checkpoint is the last
  // healthy state, not the broken one, and --resume continues from it.
  std::string lastGood;
  auto writeAll = [&](const std::string& status) -> sim::Status {
    if (sim::Status s = sim::writeFileAtomic(files.series(), seriesText(out.series)); !s) return s;
    if (sim::Status s = recorder.sync(); !s) return s;  // frames on disk before the checkpoint
    // Every write follows a period end (or a failure after one), so the checkpoint is the state
    // encoded there; a run that failed before its first period end has none.
    if (!lastGood.empty())
      if (sim::Status s = sim::writeFileAtomic(files.checkpoint(), lastGood); !s) return s;
    return sim::writeFileAtomic(files.summary(), summaryJson(*world, out, status));
  };

  gStop = 0;
  auto oldInt = std::signal(SIGINT, onSignal);
  auto oldTerm = std::signal(SIGTERM, onSignal);
  Progress bar(world->scene().name, static_cast<double>(req.quakes), "quakes");
  const auto start = std::chrono::steady_clock::now();
  auto lastCheckpoint = start;
  const std::int64_t stepsBefore = world->stepsTaken();
  sim::Status ioError = sim::okStatus();

  // Row 0 is the state after the collapse period; the loop ends with row `quakes`.
  bool done = !out.series.empty() && out.series.back().quake >= req.quakes;
  while (!done) {
    const sim::StepOutcome r = world->step();
    if (r == sim::StepOutcome::Failed) {
      out.failure = world->failure();
      break;
    }
    if (sim::Status s = recorder.afterStep(*world, r == sim::StepOutcome::PeriodEnd); !s) {
      ioError = s;
      break;
    }
    if (r != sim::StepOutcome::PeriodEnd) continue;
    out.series.push_back(sim::observePeriodEnd(*world, out.series.empty() ? nullptr : &previous));
    previous = world->state();
    lastGood = sim::encodeCheckpoint(*world, static_cast<std::int64_t>(out.series.size()));
    const sim::SeriesRow& row = out.series.back();
    done = row.quake >= req.quakes;
    char extra[64];
    std::snprintf(extra, sizeof extra, "Psi %.3f", row.bigPsi);
    if (req.progress) bar.update(static_cast<double>(row.quake), extra);
    const auto now = std::chrono::steady_clock::now();
    if (done || gStop ||
        now - lastCheckpoint > std::chrono::duration<double>(req.checkpointSeconds)) {
      out.wallSeconds = std::chrono::duration<double>(now - start).count();
      out.steps = world->stepsTaken() - stepsBefore;
      ioError = writeAll(done ? "completed" : "running");
      if (!ioError) break;
      lastCheckpoint = now;
    }
    if (gStop) {
      out.interrupted = true;
      break;
    }
  }
  bar.finish();
  std::signal(SIGINT, oldInt);
  std::signal(SIGTERM, oldTerm);
  out.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.steps = world->stepsTaken() - stepsBefore;
  out.completed = done && out.failure.empty();
  if (!ioError) return ioError.error();

  if (!out.failure.empty()) {
    log.line("FAILED: " + out.failure);
    // The series so far, a summary saying why, and the checkpoint of the last period end.
    if (sim::Status s = writeAll("failed"); !s) return s.error();
  } else if (out.interrupted) {
    log.line("interrupted at quake " + std::to_string(out.series.back().quake) +
             "; checkpoint written, continue with --resume");
  } else {
    log.line("completed " + std::to_string(req.quakes) + " quakes in " +
             std::to_string(out.wallSeconds) + " s, " + std::to_string(out.usPerStep()) +
             " us/step");
  }
  return out;
}

}  // namespace rubble::app
