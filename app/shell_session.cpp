#include "app/shell_session.h"

#include <filesystem>
#include "app/options.h"
#include "app/world_change.h"

#include "sim/io/atomic_file.h"
#include "sim/io/checkpoint.h"
#include "sim/io/run_directory.h"
#include "sim/io/scene_io.h"
#include "sim/io/series_csv.h"

namespace rubble::app {

sim::Status ShellSession::load(const std::string& path) {
  auto scene = loadScene(SceneArgs{path, {}, ""});
  if (!scene) return scene.error();
  auto w = sim::World::create(*scene);
  if (!w) return w.error();
  world_ = std::move(*w);
  series_.clear();
  return sim::okStatus();
}

sim::Status ShellSession::set(const std::string& assignment) {
  if (!world_) return sim::Error{"no world: load a scene first"};
  auto w = changedWorld(*world_, assignment);
  if (!w) return w.error();
  world_ = std::move(*w);
  return sim::okStatus();
}

sim::Status ShellSession::runQuakes(long n, const std::atomic<bool>* stop,
                                    const std::function<void(const sim::SeriesRow&)>& onRow) {
  if (!world_) return sim::Error{"no world: load a scene first"};
  for (long q = 0; q < n;) {
    if (stop && stop->load()) return sim::Error{"interrupted; the pile is as it was then"};
    const sim::StepOutcome r = world_->step();
    if (r == sim::StepOutcome::Failed) return sim::Error{world_->failure()};
    if (r != sim::StepOutcome::PeriodEnd) continue;
    const sim::SeriesRow& row = series_.observe(*world_);
    ++q;
    if (onRow) onRow(row);
  }
  return sim::okStatus();
}

sim::Status ShellSession::steps(long n, const std::atomic<bool>* stop) {
  if (!world_) return sim::Error{"no world: load a scene first"};
  for (long k = 0; k < n; ++k) {
    if (stop && stop->load()) return sim::Error{"interrupted; the pile is as it was then"};
    const sim::StepOutcome r = world_->step();
    if (r == sim::StepOutcome::Failed) return sim::Error{world_->failure()};
    if (r == sim::StepOutcome::PeriodEnd) series_.observe(*world_);
  }
  return sim::okStatus();
}

sim::Status ShellSession::checkpoint(const std::string& path) const {
  if (!world_) return sim::Error{"no world: load a scene first"};
  return sim::writeFileAtomic(path, sim::encodeCheckpoint(*world_, series_.rows().size()));
}

sim::Status ShellSession::save(const std::string& dir) const {
  if (!world_) return sim::Error{"no world: load a scene first"};
  if (world_->stepInPeriod() != world_->stepsPerPeriod())
    return sim::Error{
        "save writes a run that --resume continues, which starts at a period end: "
        "run to one first (run 1), or use checkpoint FILE for the state now"};
  const sim::RunFiles files(dir);
  std::error_code ec;
  if (std::filesystem::exists(files.series(), ec))
    return sim::Error{"'" + dir + "' already holds a run (series.csv): choose another directory"};
  std::filesystem::create_directories(dir, ec);
  if (ec) return sim::Error{"cannot create '" + dir + "': " + ec.message()};
  std::string csv = sim::seriesHeader();
  for (const sim::SeriesRow& row : series_.rows()) csv += sim::formatSeriesRow(row);
  if (sim::Status s = sim::writeFileAtomic(files.scene(), sim::formatScene(world_->scene())); !s)
    return s;
  if (sim::Status s = sim::writeFileAtomic(files.series(), csv); !s) return s;
  return checkpoint(files.checkpoint());
}

}  // namespace rubble::app
