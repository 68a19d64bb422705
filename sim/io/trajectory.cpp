#include "sim/io/trajectory.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <sstream>
#include <utility>

#include "sim/io/atomic_file.h"
#include "sim/io/binary_codec.h"
#include "sim/state_hash.h"
#include "sim/world.h"

namespace rubble::sim {
namespace {

constexpr char kMagic[8] = {'R', 'U', 'B', 'B', 'L', 'E', 'T', 'J'};
constexpr std::uint32_t kFrameTag = 0x314D5246;  // "FRM1" in file byte order
constexpr double kTurn = 6.283185307179586476925;

enum FrameFlags : std::uint8_t { kPeriodEnd = 1, kHasContacts = 2 };

// The fixed start of every frame record, as it lies in the file (docs/FORMATS.md): framing (tag,
// length), the clock, Ψ, flags, the contact count and the square the positions are quantised on.
// The grains (3 × u16 each), the contacts (u32, u32, f32 each) and the checksum follow.
struct FrameRecordHead {
  std::uint32_t tag;
  std::uint32_t length;  // payload bytes: after tag and length, before the checksum
  std::int64_t quake;
  std::int64_t stepInPeriod;
  double time;
  double bigPsi;
  std::uint8_t flags;
  std::uint8_t reserved[3];
  std::uint32_t contacts;
  double x0, y0, scale;
};
static_assert(std::is_trivially_copyable_v<FrameRecordHead>);
static_assert(offsetof(FrameRecordHead, quake) == 8 && offsetof(FrameRecordHead, flags) == 40 &&
              offsetof(FrameRecordHead, contacts) == 44 && offsetof(FrameRecordHead, x0) == 48 &&
              sizeof(FrameRecordHead) == 72);
constexpr std::uint64_t kRecordFraming = 16;                       // tag + length + checksum
constexpr std::uint64_t kFrameHead = sizeof(FrameRecordHead) - 8;  // fixed part of the payload

std::string sysError(const std::string& what, const std::string& path) {
  return "cannot " + what + " '" + path + "': " + std::strerror(errno);
}

std::string encodeHeader(const TrajectoryHeader& h) {
  const PileModel& m = h.pile;
  ByteWriter body;
  body.put<std::uint32_t>(static_cast<std::uint32_t>(h.size()));
  body.put<std::uint32_t>(0);  // reserved
  body.put(m.rAst);
  body.put(m.quakePeriod);
  body.put(m.quakeDuration);
  body.put(h.dt);
  body.put(h.stepsPerPeriod);
  body.putString32(m.scene);
  body.putString32(m.backend);
  body.putString32(h.plan.format());
  for (double r : m.radius) body.put(static_cast<float>(r));
  body.putRaw(m.large.data(), m.large.size());
  ByteWriter out;
  out.putRaw(kMagic, sizeof kMagic);
  out.put(kTrajectoryVersion);
  out.put<std::uint32_t>(static_cast<std::uint32_t>(body.size()));
  out.putRaw(body.bytes().data(), body.size());
  out.putChecksum();
  return std::move(out.bytes());
}

// Reads and checks the header; returns the offset of the first frame record.
Result<std::uint64_t> decodeHeader(int fd, const std::string& path, TrajectoryHeader& h) {
  auto bad = [&](const std::string& why) { return Error{"trajectory '" + path + "' " + why}; };
  char head[16];
  if (!preadAll(fd, head, sizeof head, 0) || std::memcmp(head, kMagic, sizeof kMagic) != 0)
    return bad("is not a rubble trajectory (bad magic)");
  std::uint32_t version = 0, bodyLen = 0;
  std::memcpy(&version, head + 8, 4);
  std::memcpy(&bodyLen, head + 12, 4);
  if (version != kTrajectoryVersion)
    return bad("has format version " + std::to_string(version) + ", this rubble reads " +
               std::to_string(kTrajectoryVersion));
  // The length is the file's word: check it against the file before allocating for it.
  if (sizeof head + std::uint64_t{bodyLen} + 8 > fileSizeOf(fd))
    return bad("has a truncated header");
  std::string all(sizeof head + bodyLen + 8, '\0');
  if (!preadAll(fd, all.data(), all.size(), 0)) return bad("has a truncated header");
  std::uint64_t stored = 0;
  std::memcpy(&stored, all.data() + all.size() - 8, 8);
  if (fnv1a(all.data(), all.size() - 8) != stored)
    return bad("has a damaged header (checksum mismatch)");
  ByteReader c(all.data() + sizeof head, bodyLen);
  PileModel& m = h.pile;
  std::uint32_t n = 0, reserved = 0;
  std::string plan;
  if (!c.get(n) || !c.get(reserved) || !c.get(m.rAst) || !c.get(m.quakePeriod) ||
      !c.get(m.quakeDuration) || !c.get(h.dt) || !c.get(h.stepsPerPeriod) ||
      !c.getString32(m.scene) || !c.getString32(m.backend) || !c.getString32(plan))
    return bad("has a truncated header");
  const char* radii = c.take(std::size_t{n} * 4);
  const char* large = c.take(n);
  if (!radii || !large) return bad("has a truncated header");
  // What pictures divide by or index with must make sense, whatever the checksum says.
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (n == 0) return bad("holds no grains");
  if (!positive(m.rAst) || !positive(m.quakePeriod) || !positive(h.dt) ||
      !(std::isfinite(m.quakeDuration) && m.quakeDuration >= 0.0) || h.stepsPerPeriod < 1)
    return bad("has a damaged header (R_ast, T, T_S, dt or steps per period out of range)");
  auto parsed = FramePlan::parse(plan);
  if (!parsed) return bad("has a bad recording plan: " + parsed.error().message);
  h.plan = *parsed;
  m.radius.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    float r;
    std::memcpy(&r, radii + 4 * i, 4);
    if (!positive(r))
      return bad("has a damaged header (grain " + std::to_string(i) + " has radius " +
                 std::to_string(r) + ")");
    m.radius[i] = r;
  }
  m.large.assign(large, large + n);
  return static_cast<std::uint64_t>(all.size());
}

// Scans records from `offset`; lists complete ones, stops at the first torn or foreign one.
void scanFrames(int fd, std::uint64_t offset, std::uint64_t fileSize, std::uint64_t n,
                std::int64_t stepsPerPeriod,
                std::vector<FrameInfo>& frames, std::uint64_t& validEnd) {
  validEnd = offset;
  FrameRecordHead head;
  while (offset + sizeof head <= fileSize && preadAll(fd, &head, sizeof head, offset)) {
    const std::uint64_t recordBytes = head.length + kRecordFraming;
    if (head.tag != kFrameTag || recordBytes != trajectoryFrameBytes(n, head.contacts) ||
        offset + recordBytes > fileSize)
      break;
    // A record whose clock or grid is not finite came from no writer (append() refuses
    // non-finite positions): treat it as the end of the readable frames.
    if (!std::isfinite(head.time) || !std::isfinite(head.bigPsi) || !std::isfinite(head.x0) ||
        !std::isfinite(head.y0) || !std::isfinite(head.scale) || head.scale < 0.0 ||
        !std::isfinite(head.x0 + 65535.0 * head.scale) ||
        !std::isfinite(head.y0 + 65535.0 * head.scale))
      break;
    // Nor is a clock outside its period, or one whose absolute step, quake * steps per period
    // + step (export_formats.h), is past int64 (a fuzzed quake of -3.5e18 overflowed it).
    if (head.quake < 0 || head.stepInPeriod < 0 || head.stepInPeriod > stepsPerPeriod ||
        head.quake > (std::numeric_limits<std::int64_t>::max() - stepsPerPeriod) / stepsPerPeriod)
      break;
    FrameInfo f;
    f.quake = head.quake;
    f.stepInPeriod = head.stepInPeriod;
    f.time = head.time;
    f.bigPsi = head.bigPsi;
    f.periodEnd = (head.flags & kPeriodEnd) != 0;
    f.hasContacts = (head.flags & kHasContacts) != 0;
    f.contacts = head.contacts;
    f.offset = offset;
    f.recordBytes = static_cast<std::uint32_t>(recordBytes);
    f.x0 = head.x0;
    f.y0 = head.y0;
    f.side = 65535.0 * head.scale;
    frames.push_back(f);
    offset += recordBytes;
    validEnd = offset;
  }
}

// Reads one record and checks its checksum.
Status readRecord(int fd, const FrameInfo& f, std::string& bytes, const std::string& what) {
  bytes.resize(f.recordBytes);
  if (!preadAll(fd, bytes.data(), bytes.size(), f.offset))
    return Error{"cannot read " + what + ": " + std::strerror(errno)};
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (fnv1a(bytes.data(), bytes.size() - 8) != stored)
    return Error{what + " is damaged (checksum mismatch)"};
  return okStatus();
}

std::string frameName(const std::string& path, std::size_t index, const FrameInfo& f) {
  return "frame " + std::to_string(index) + " (quake " + std::to_string(f.quake) +
         ", t = " + std::to_string(f.time) + " s) of trajectory '" + path + "'";
}

}  // namespace

std::string trajectoryMismatch(const TrajectoryHeader& file, const TrajectoryHeader& run) {
  const PileModel &f = file.pile, &r = run.pile;
  auto pair = [](const char* what, double a, double b, const char* unit) {
    std::ostringstream os;
    os << what << " " << a << unit << " in the file, " << b << unit << " in the run";
    return os.str();
  };
  if (f.size() != r.size())
    return pair("grain count", static_cast<double>(f.size()), static_cast<double>(r.size()), "");
  if (f.backend != r.backend)
    return "backend '" + f.backend + "' in the file, '" + r.backend + "' in the run";
  for (std::size_t i = 0; i < f.size(); ++i) {
    // The file stores radii as float32 (encodeHeader): compare at that precision.
    if (static_cast<float>(f.radius[i]) != static_cast<float>(r.radius[i]))
      return pair(("grain " + std::to_string(i) + " has radius").c_str(), f.radius[i], r.radius[i],
                  " m") +
             " (another seed or scene)";
    if (f.large[i] != r.large[i])
      return "grain " + std::to_string(i) + " is in another population in the file";
  }
  if (f.rAst != r.rAst) return pair("R_ast", f.rAst, r.rAst, " m");
  if (f.quakePeriod != r.quakePeriod)
    return pair("quake period", f.quakePeriod, r.quakePeriod, " s");
  if (f.quakeDuration != r.quakeDuration)
    return pair("quake duration", f.quakeDuration, r.quakeDuration, " s");
  if (file.dt != run.dt || file.stepsPerPeriod != run.stepsPerPeriod)
    return pair("time step", file.dt, run.dt, " s");
  return "";
}

std::uint64_t trajectoryFrameBytes(std::uint64_t n, std::uint64_t c) {
  return kRecordFraming + kFrameHead + 6 * n + 12 * c;
}

double FrameInfo::extent() const {
  return std::max({std::abs(x0), std::abs(x0 + side), std::abs(y0), std::abs(y0 + side)});
}

TrajectoryHeader trajectoryHeaderFor(const World& world, const FramePlan& plan) {
  TrajectoryHeader h;
  h.pile = pileModelOf(world);
  h.plan = plan;
  h.dt = world.dt();
  h.stepsPerPeriod = world.stepsPerPeriod();
  return h;
}

// ---- writer ----

TrajectoryWriter::TrajectoryWriter(std::string path, UniqueFd fd, TrajectoryHeader header,
                                   std::int64_t frames)
    : path_(std::move(path)), fd_(std::move(fd)), header_(std::move(header)), frames_(frames) {}

Result<TrajectoryWriter> TrajectoryWriter::create(const std::string& path,
                                                  const TrajectoryHeader& header) {
  if (header.size() == 0 || header.pile.large.size() != header.size())
    return Error{"trajectory '" + path + "': the header needs radii and flags for every grain"};
  if (Status s = writeFileAtomic(path, encodeHeader(header)); !s) return s.error();
  UniqueFd fd(::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC));
  if (!fd.valid()) return ioError(sysError("append to", path));
  return TrajectoryWriter(path, std::move(fd), header, 0);
}

Result<TrajectoryWriter> TrajectoryWriter::resume(const std::string& path, std::int64_t quake,
                                                  std::int64_t stepInPeriod) {
  auto reader = TrajectoryReader::open(path);
  if (!reader) return reader.error();
  const auto& frames = reader->frames();
  std::size_t keep = 0;
  while (keep < frames.size() &&
         (frames[keep].quake < quake ||
          (frames[keep].quake == quake && frames[keep].stepInPeriod <= stepInPeriod)))
    ++keep;
  for (std::size_t i = 0; i < keep; ++i)
    if (Status s = reader->verify(i); !s)
      return Error{s.error().message + "; cannot resume its recording", s.error().kind};
  const std::uint64_t end =
      keep == 0 ? reader->headerBytes() : frames[keep - 1].offset + frames[keep - 1].recordBytes;
  UniqueFd fd(::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC));
  if (!fd.valid()) return ioError(sysError("append to", path));
  if (::ftruncate(fd.get(), static_cast<off_t>(end)) != 0)
    return ioError(sysError("truncate", path));
  TrajectoryWriter writer(path, std::move(fd), reader->header(), static_cast<std::int64_t>(keep));
  writer.kept_.assign(frames.begin(), frames.begin() + static_cast<std::ptrdiff_t>(keep));
  return writer;
}

Status TrajectoryWriter::append(const Snapshot& s) {
  const std::size_t n = header_.size();
  if (s.size() != n || s.x.size() != n || s.y.size() != n || s.angle.size() != n)
    return Error{"trajectory '" + path_ + "': a frame of " + std::to_string(s.x.size()) +
                 " grains does not match the header's " + std::to_string(n)};
  double x0 = s.x[0], y0 = s.y[0], x1 = s.x[0], y1 = s.y[0];
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.angle[i]))
      return Error{"trajectory '" + path_ + "': grain " + std::to_string(i) +
                   " has a non-finite position or angle at t = " + std::to_string(s.time) + " s"};
    x0 = std::min(x0, s.x[i]);
    x1 = std::max(x1, s.x[i]);
    y0 = std::min(y0, s.y[i]);
    y1 = std::max(y1, s.y[i]);
  }
  // One square grid for both axes: q = round((x - x0) / scale), error <= scale / 2.
  const double scale = std::max(x1 - x0, y1 - y0) / 65535.0;
  const double inv = scale > 0.0 ? 1.0 / scale : 0.0;
  const std::uint32_t contacts = s.hasContacts ? static_cast<std::uint32_t>(s.contacts.size()) : 0;
  const std::uint64_t bytes = trajectoryFrameBytes(n, contacts);
  FrameRecordHead head{};
  head.tag = kFrameTag;
  head.length = static_cast<std::uint32_t>(bytes - kRecordFraming);
  head.quake = s.quake;
  head.stepInPeriod = s.stepInPeriod;
  head.time = s.time;
  head.bigPsi = s.bigPsi;
  head.flags = (s.periodEnd ? kPeriodEnd : 0) | (s.hasContacts ? kHasContacts : 0);
  head.contacts = contacts;
  head.x0 = x0;
  head.y0 = y0;
  head.scale = scale;
  buffer_.clear();
  buffer_.reserve(bytes);
  buffer_.put(head);
  auto quantise = [](double v) {
    return static_cast<std::uint16_t>(std::clamp(std::lround(v), 0L, 65535L));
  };
  for (std::size_t i = 0; i < n; ++i) buffer_.put(quantise((s.x[i] - x0) * inv));
  for (std::size_t i = 0; i < n; ++i) buffer_.put(quantise((s.y[i] - y0) * inv));
  for (std::size_t i = 0; i < n; ++i) {
    const double turns = s.angle[i] / kTurn - std::floor(s.angle[i] / kTurn);
    buffer_.put(static_cast<std::uint16_t>(std::lround(turns * 65536.0) & 0xFFFF));
  }
  for (std::uint32_t k = 0; k < contacts; ++k) {
    const SnapshotContact& c = s.contacts[k];
    if (c.i >= n || c.j >= n)
      return Error{"trajectory '" + path_ + "': contact " + std::to_string(k) +
                   " names a grain past " + std::to_string(n)};
    buffer_.put(c.i);
    buffer_.put(c.j);
    buffer_.put(static_cast<float>(c.fn));
  }
  buffer_.putChecksum();
  if (!writeAll(fd_.get(), buffer_.bytes().data(), buffer_.size()))
    return ioError(sysError("append to", path_));
  ++frames_;
  return okStatus();
}

Status TrajectoryWriter::sync() {
  if (::fsync(fd_.get()) != 0) return ioError(sysError("flush", path_));
  return okStatus();
}

// ---- reader ----

Result<TrajectoryReader> TrajectoryReader::open(const std::string& path) {
  TrajectoryReader r;
  r.path_ = path;
  r.fd_.reset(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (!r.fd_.valid()) return Error{sysError("read trajectory", path)};
  auto first = decodeHeader(r.fd_.get(), path, r.header_);
  if (!first) return first.error();
  r.headerBytes_ = *first;
  const std::uint64_t size = fileSizeOf(r.fd_.get());
  scanFrames(r.fd_.get(), r.headerBytes_, size, r.header_.size(), r.header_.stepsPerPeriod,
             r.frames_, r.validBytes_);
  // A kill leaves at worst one torn record; one whose bytes never reached the disk whole
  // fails its checksum and is dropped the same way.
  std::string bytes;
  if (!r.frames_.empty() && !readRecord(r.fd_.get(), r.frames_.back(), bytes, "last frame")) {
    r.validBytes_ = r.frames_.back().offset;
    r.frames_.pop_back();
  }
  r.droppedTail_ = size - r.validBytes_;
  return r;
}

Result<Snapshot> TrajectoryReader::read(std::size_t index) const {
  if (index >= frames_.size())
    return Error{"trajectory '" + path_ + "' has " + std::to_string(frames_.size()) +
                 " frames; no frame " + std::to_string(index)};
  const FrameInfo& f = frames_[index];
  std::string bytes;
  if (Status s = readRecord(fd_.get(), f, bytes, frameName(path_, index, f)); !s) return s.error();
  const std::size_t n = header_.size();
  FrameRecordHead head;
  std::memcpy(&head, bytes.data(), sizeof head);  // scanFrames checked the length for n grains
  const double x0 = head.x0, y0 = head.y0, scale = head.scale;
  ByteReader c(bytes.data() + sizeof head, bytes.size() - sizeof head - 8);
  const char* qx = c.take(2 * n);
  const char* qy = c.take(2 * n);
  const char* qa = c.take(2 * n);
  Snapshot s;
  s.quake = f.quake;
  s.stepInPeriod = f.stepInPeriod;
  s.periodEnd = f.periodEnd;
  s.time = f.time;
  s.bigPsi = f.bigPsi;
  s.x.resize(n);
  s.y.resize(n);
  s.angle.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint16_t a, b, t;
    std::memcpy(&a, qx + 2 * i, 2);
    std::memcpy(&b, qy + 2 * i, 2);
    std::memcpy(&t, qa + 2 * i, 2);
    s.x[i] = x0 + a * scale;
    s.y[i] = y0 + b * scale;
    s.angle[i] = t * (kTurn / 65536.0);
  }
  s.hasContacts = f.hasContacts;
  s.contacts.resize(f.contacts);
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    SnapshotContact& ct = s.contacts[k];
    float fn = 0;
    // scanFrames matched the record length to n grains and f.contacts contacts.
    if (!c.get(ct.i) || !c.get(ct.j) || !c.get(fn))
      return Error{frameName(path_, index, f) + " is truncated"};
    if (ct.i >= n || ct.j >= n || !std::isfinite(fn))
      return Error{frameName(path_, index, f) + " is damaged (contact " + std::to_string(k) +
                   " names grains " + std::to_string(ct.i) + " and " + std::to_string(ct.j) +
                   " of " + std::to_string(n) + ")"};
    ct.fn = fn;
  }
  return s;
}

Status TrajectoryReader::verify(std::size_t index) const {
  std::string bytes;
  return readRecord(fd_.get(), frames_.at(index), bytes, frameName(path_, index, frames_[index]));
}

std::int64_t TrajectoryReader::findPeriodEnd(std::int64_t quake) const {
  for (std::size_t i = 0; i < frames_.size(); ++i)
    if (frames_[i].periodEnd && frames_[i].quake == quake) return static_cast<std::int64_t>(i);
  return -1;
}

}  // namespace rubble::sim
