#include "app/view/panel_source.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sim/io/frame_select.h"
#include "sim/io/run_directory.h"
#include "sim/world.h"

namespace rubble::app::view {
namespace {

double frameExtent(const sim::Snapshot& s, const sim::PileModel& m) {
  double e = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    e = std::max(e, std::max(std::abs(s.x[i]), std::abs(s.y[i])) + m.radius[i]);
  return e;
}

class RecordedRun : public PanelSource {
 public:
  RecordedRun(std::string dir, sim::TrajectoryReader reader, std::vector<sim::SeriesRow> rows)
      : dir_(std::move(dir)), reader_(std::move(reader)), rows_(std::move(rows)) {
    const double rMax = reader_.header().pile.radius.empty()
                            ? 0.0
                            : *std::max_element(reader_.header().pile.radius.begin(),
                                                reader_.header().pile.radius.end());
    // Every record's bounding square is in its head: a view fitted to all frames without
    // decoding one (as planRunMovie fits a movie's).
    for (const sim::FrameInfo& f : reader_.frames()) extent_ = std::max(extent_, f.extent() + rMax);
    for (const sim::FrameInfo& f : reader_.frames())
      entries_.push_back({f.quake, f.time, f.periodEnd, f.bigPsi});
  }

  std::string label() const override { return std::filesystem::path(dir_).filename().string(); }
  std::string dir() const override {
    return std::filesystem::is_directory(dir_) ? dir_ : std::string();
  }
  sim::PileModel model() const override { return reader_.header().pile; }
  std::vector<FrameEntry> frames() const override { return entries_; }
  sim::Result<ShownFrame> frame(std::size_t index) const override {
    if (index >= entries_.size())
      return sim::Error{"frame " + std::to_string(index) + " is not in " + label() + " (0.." +
                        std::to_string(entries_.size() - 1) + ")"};
    ShownFrame out;
    auto now = reader_.read(index);
    if (!now) return now.error();
    out.now = std::move(*now);
    // The rate modes need an earlier frame; the first frame takes the one after it instead.
    const std::size_t other = index > 0 ? index - 1 : index + 1;
    if (other < entries_.size()) {
      auto b = reader_.read(other);
      if (!b) return b.error();
      out.before = std::move(*b);
    }
    return out;
  }
  sim::Result<sim::Snapshot> periodEnd(std::int64_t quake, std::string& note) const override {
    auto index = sim::periodEndFrame(reader_, quake, note);
    if (!index) return index.error();
    return reader_.read(*index);
  }
  std::vector<sim::SeriesRow> series() const override { return rows_; }
  std::uint64_t version() const override { return 0; }
  double extent() const override { return extent_; }
  const sim::TrajectoryReader* trajectory() const override { return &reader_; }

 private:
  std::string dir_;
  sim::TrajectoryReader reader_;
  std::vector<sim::SeriesRow> rows_;
  std::vector<FrameEntry> entries_;
  double extent_ = 0.0;
};

}  // namespace

sim::Result<std::unique_ptr<PanelSource>> openRecordedRun(const std::string& run) {
  auto reader = sim::openTrajectory(run);
  if (!reader) return reader.error();
  if (reader->frames().empty()) return sim::Error{"'" + run + "' holds no recorded frame yet"};
  std::vector<sim::SeriesRow> rows;
  if (std::filesystem::is_directory(run)) {
    auto record = sim::loadRun(run);
    if (!record) return record.error();
    rows = std::move(record->series);
  }
  std::string dir = run;
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return std::unique_ptr<PanelSource>(
      std::make_unique<RecordedRun>(dir, std::move(*reader), std::move(rows)));
}

LiveFeed::LiveFeed(std::string label, std::string dir)
    : label_(std::move(label)), dir_(std::move(dir)) {}

void LiveFeed::publish(const sim::World& world, const sim::SeriesRow* row) {
  // Everything is copied out of the world before the lock is taken: the server never waits on
  // the stepping thread, and the stepping thread waits only for a push_back.
  auto snapshot = std::make_shared<sim::Snapshot>(sim::takeSnapshot(world, true));
  const sim::GrainState& g = world.state();
  auto speed = std::make_shared<std::vector<double>>(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) (*speed)[i] = std::hypot(g.vx[i], g.vy[i]);
  auto spin = std::make_shared<std::vector<double>>(g.omega);
  sim::PileModel model = sim::pileModelOf(world);  // cheap next to the snapshot; no lock needed
  const double e = frameExtent(*snapshot, model);
  std::lock_guard<std::mutex> lock(mutex_);
  model_ = std::move(model);  // the shell may have changed the backend or T_S since
  extent_ = std::max(extent_, e);
  frames_.push_back({std::move(snapshot), std::move(speed), std::move(spin)});
  if (row) rows_.push_back(*row);
  ++version_;
}

void LiveFeed::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  frames_.clear();
  rows_.clear();
  extent_ = 0.0;
  ++version_;
}

std::size_t LiveFeed::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return frames_.size();
}

sim::PileModel LiveFeed::model() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return model_;
}

std::vector<FrameEntry> LiveFeed::frames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<FrameEntry> out;
  out.reserve(frames_.size());
  for (const Published& p : frames_)
    out.push_back({p.snapshot->quake, p.snapshot->time, p.snapshot->periodEnd, p.snapshot->bigPsi});
  return out;
}

sim::Result<ShownFrame> LiveFeed::frame(std::size_t index) const {
  Published now, before;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (index >= frames_.size())
      return sim::Error{"frame " + std::to_string(index) + " is not published yet (" +
                        std::to_string(frames_.size()) + " so far)"};
    now = frames_[index];
    if (index > 0) before = frames_[index - 1];
  }
  ShownFrame out;
  out.now = *now.snapshot;
  if (before.snapshot) out.before = *before.snapshot;
  out.speed = *now.speed;
  out.spin = *now.spin;
  return out;
}

sim::Result<sim::Snapshot> LiveFeed::periodEnd(std::int64_t quake, std::string& note) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Published* best = nullptr;
  for (const Published& p : frames_)
    if (p.snapshot->periodEnd && (!best || std::llabs(p.snapshot->quake - quake) <
                                               std::llabs(best->snapshot->quake - quake)))
      best = &p;
  if (!best) return sim::Error{"no period end published yet"};
  if (best->snapshot->quake != quake)
    note += "quake " + std::to_string(quake) + " not published; using quake " +
            std::to_string(best->snapshot->quake) + "\n";
  return *best->snapshot;
}

std::vector<sim::SeriesRow> LiveFeed::series() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rows_;
}

std::uint64_t LiveFeed::version() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return version_;
}

double LiveFeed::extent() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return extent_;
}

}  // namespace rubble::app::view
