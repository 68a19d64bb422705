#pragma once
// What one panel of the viewer shows: a recorded run (its trajectory and series, read from the
// run directory) or a live world (snapshots published as it steps). The server sees both through
// PanelSource, so scrubbing, colour modes, pictures and movies work the same on either.

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sim/analysis/series.h"
#include "sim/io/trajectory.h"
#include "sim/result.h"
#include "sim/snapshot.h"

namespace rubble::sim {
class World;
}

namespace rubble::app::view {

/// One entry of a panel's frame list (what the slider walks over).
struct FrameEntry {
  std::int64_t quake = 0;  ///< Snapshot::quake
  double time = 0.0;       ///< t [s]
  bool periodEnd = true;   ///< a period end (else a slow-motion frame within a quake)
  double bigPsi = 0.0;     ///< Ψ at that instant
};

/// A frame with what its colour modes need.
struct ShownFrame {
  sim::Snapshot now;                    ///< the frame
  std::optional<sim::Snapshot> before;  ///< the frame listed before it (rates by difference)
  std::vector<double> speed, spin;      ///< exact |v| [m/s] and ω [rad/s]: live worlds only
};

class PanelSource {
 public:
  virtual ~PanelSource() = default;
  /// Name shown over the panel: the run directory's name, or "live".
  virtual std::string label() const = 0;
  /// Directory whose files may be served ("" for none).
  virtual std::string dir() const = 0;
  /// The constants of every frame (a copy: a live feed's may be replaced by a new world).
  virtual sim::PileModel model() const = 0;
  /// The frames so far, in time order.
  virtual std::vector<FrameEntry> frames() const = 0;
  /// Frame `index` of frames(), with the one before it.
  virtual sim::Result<ShownFrame> frame(std::size_t index) const = 0;
  /// The period-end frame of `quake` (the displacement reference); the nearest with a note.
  virtual sim::Result<sim::Snapshot> periodEnd(std::int64_t quake, std::string& note) const = 0;
  /// The series rows so far (Ψ(n) and the rest).
  virtual std::vector<sim::SeriesRow> series() const = 0;
  /// Changes whenever frames are added (a live world): keys the frame cache.
  virtual std::uint64_t version() const = 0;
  /// Half-width of a window holding every grain of every frame so far [m] (a fixed view).
  virtual double extent() const = 0;
  /// Whether frames keep coming (a live world): the page then polls and follows them.
  virtual bool growing() const { return false; }
  /// The trajectory behind a recorded run (side-by-side matching), else nullptr.
  virtual const sim::TrajectoryReader* trajectory() const { return nullptr; }
};

/// Opens a run directory (or a trajectory file, without a series) as a panel.
sim::Result<std::unique_ptr<PanelSource>> openRecordedRun(const std::string& run);

/// A live world's frames: the stepping thread publishes, the server reads. Publishing copies a
/// snapshot (24 bytes per grain) under a lock held only for that copy, so a slow client never
/// holds up the simulation. Every published frame is kept, so the slider can go back in time.
class LiveFeed : public PanelSource {
 public:
  /// `label` names the panel; `dir` is the run directory it writes ("" for none).
  LiveFeed(std::string label, std::string dir);
  /// Adds the world as it is now (velocities included); `row` is its period end's series row,
  /// when it is one. The first call fixes the model.
  void publish(const sim::World& world, const sim::SeriesRow* row);
  /// Drops every frame and row (a new world: the shell's load).
  void reset();
  /// Frames published so far.
  std::size_t size() const;

  std::string label() const override { return label_; }
  std::string dir() const override { return dir_; }
  sim::PileModel model() const override;
  std::vector<FrameEntry> frames() const override;
  sim::Result<ShownFrame> frame(std::size_t index) const override;
  sim::Result<sim::Snapshot> periodEnd(std::int64_t quake, std::string& note) const override;
  std::vector<sim::SeriesRow> series() const override;
  std::uint64_t version() const override;
  double extent() const override;
  bool growing() const override { return true; }

 private:
  struct Published {
    std::shared_ptr<const sim::Snapshot> snapshot;
    std::shared_ptr<const std::vector<double>> speed, spin;
  };
  mutable std::mutex mutex_;
  std::string label_, dir_;
  sim::PileModel model_;
  std::vector<Published> frames_;
  std::vector<sim::SeriesRow> rows_;
  std::uint64_t version_ = 0;
  double extent_ = 0.0;
};

}  // namespace rubble::app::view
