#pragma once
// Trajectory files (trajectory.bin in a run directory; format in docs/FORMATS.md, "Trajectory"):
// the frames a run's pictures and movies need. The PileModel (radii, populations, names, R_ast,
// T, T_S) is written once in the header;
// each frame holds its clock, Ψ, positions quantised to 16 bits on the frame's own bounding
// square, angles quantised to 16 bits of a turn and, when asked, the contact list (i, j, f_n).
// 80 + 6 n bytes per frame (+ 12 per contact): 6 080 B for the paper's 1000 grains.
//
// Written append-only, one checksummed record per frame, so a killed run leaves a readable
// prefix (a torn last record is ignored on reading) and a resumed run cuts the file back to
// the checkpoint's clock before it appends. Pictures only: exact state lives in checkpoints.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/io/binary_codec.h"
#include "sim/io/frame_plan.h"
#include "sim/result.h"
#include "sim/snapshot.h"

namespace rubble::sim {

class World;

/// Current trajectory format version.
inline constexpr std::uint32_t kTrajectoryVersion = 1;

/// What a trajectory holds once, ahead of its frames.
struct TrajectoryHeader {
  PileModel pile;    ///< names, radii (stored as float32), populations, R_ast, T, T_S
  FramePlan plan;    ///< what the run records
  double dt = 5e-4;  ///< step [s]
  std::int64_t stepsPerPeriod = 0;  ///< steps per period, T / dt

  std::size_t size() const { return pile.size(); }
};

/// The header for a run of this world, with its recording plan.
TrajectoryHeader trajectoryHeaderFor(const World& world, const FramePlan& plan);

/// One frame as listed by a reader (from its record head, without decoding the grains).
struct FrameInfo {
  std::int64_t quake = 0;         ///< period index (Snapshot::quake)
  std::int64_t stepInPeriod = 0;  ///< steps into the period
  double time = 0.0;              ///< t [s]
  double bigPsi = 0.0;            ///< Ψ
  bool periodEnd = true;          ///< recorded at a period end
  std::uint32_t contacts = 0;     ///< contacts stored with the frame
  bool hasContacts = false;       ///< whether the frame stores a contact list
  std::uint64_t offset = 0;       ///< byte offset of the record in the file
  std::uint32_t recordBytes = 0;  ///< record length, framing included
  double x0 = 0.0, y0 = 0.0;      ///< lower-left corner of the square holding every centre [m]
  double side = 0.0;              ///< its side [m] (the positions' 16-bit grid spans it)
  /// Largest |x| or |y| of a grain centre in this frame [m] (within the 16-bit grid).
  double extent() const;
};

/// "" when `file` (a trajectory's header) belongs to the run `run` describes; otherwise what
/// differs, e.g. "grain 0 has radius 0.53 m in the file, 0.61 m in the run" (another seed).
std::string trajectoryMismatch(const TrajectoryHeader& file, const TrajectoryHeader& run);

/// Bytes one frame record takes for n grains and c contacts: 80 + 6 n + 12 c.
std::uint64_t trajectoryFrameBytes(std::uint64_t n, std::uint64_t c);

/// Appends frames to a trajectory file. Move-only; the file is closed on destruction.
class TrajectoryWriter {
 public:
  /// Creates (or replaces) `path` holding only the header; written atomically.
  static Result<TrajectoryWriter> create(const std::string& path, const TrajectoryHeader& header);
  /// Reopens `path` to continue a resumed run: keeps the frames at or before the clock
  /// (quake, stepInPeriod), checks them, and cuts off everything after.
  static Result<TrajectoryWriter> resume(const std::string& path, std::int64_t quake,
                                         std::int64_t stepInPeriod);

  /// Appends one frame (one write call); its grain count must match the header's.
  Status append(const Snapshot& snapshot);
  /// Flushes written frames to disk (called before each checkpoint).
  Status sync();
  /// The header the file starts with.
  const TrajectoryHeader& header() const { return header_; }
  /// Frames in the file, those kept on resume included.
  std::int64_t frames() const { return frames_; }
  /// The frames resume() kept, as listed from the file (empty after create()).
  const std::vector<FrameInfo>& kept() const { return kept_; }
  /// Path written.
  const std::string& path() const { return path_; }

 private:
  TrajectoryWriter(std::string path, UniqueFd fd, TrajectoryHeader header, std::int64_t frames);
  std::string path_;
  UniqueFd fd_;
  TrajectoryHeader header_;
  std::int64_t frames_ = 0;
  std::vector<FrameInfo> kept_;
  ByteWriter buffer_;  // one record, reused
};

/// Reads a trajectory file: lists its frames on open, decodes one on request.
class TrajectoryReader {
 public:
  /// Opens `path` and lists its frames. A torn or damaged last record (a killed run) is left
  /// out and reported by droppedTail(); a damaged header is an error.
  static Result<TrajectoryReader> open(const std::string& path);

  const TrajectoryHeader& header() const { return header_; }
  /// Every complete frame, in the order written (time order).
  const std::vector<FrameInfo>& frames() const { return frames_; }
  /// Bytes after the last complete frame that were ignored (0 for a cleanly closed file).
  std::uint64_t droppedTail() const { return droppedTail_; }
  /// Bytes up to the end of the last complete frame.
  std::uint64_t validBytes() const { return validBytes_; }
  /// Bytes of the header, where the first frame starts.
  std::uint64_t headerBytes() const { return headerBytes_; }
  /// Decodes frame `index`; a checksum mismatch is an error naming the frame.
  Result<Snapshot> read(std::size_t index) const;
  /// Checks frame `index`'s checksum without decoding it.
  Status verify(std::size_t index) const;
  /// Index of the period-end frame of `quake`, or -1. (Nearest-frame queries: frame_select.h.)
  std::int64_t findPeriodEnd(std::int64_t quake) const;
  /// Path read.
  const std::string& path() const { return path_; }

 private:
  TrajectoryReader() = default;
  std::string path_;
  UniqueFd fd_;
  TrajectoryHeader header_;
  std::vector<FrameInfo> frames_;
  std::uint64_t droppedTail_ = 0;
  std::uint64_t validBytes_ = 0;
  std::uint64_t headerBytes_ = 0;
};

}  // namespace rubble::sim
