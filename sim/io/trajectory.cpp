#include "sim/io/trajectory.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <utility>

#include "sim/io/atomic_file.h"
#include "sim/state_hash.h"
#include "sim/world.h"

namespace rubble::sim {
namespace {

static_assert(std::endian::native == std::endian::little, "the trajectory format is little-endian");

constexpr char kMagic[8] = {'R', 'U', 'B', 'B', 'L', 'E', 'T', 'J'};
constexpr std::uint32_t kFrameTag = 0x314D5246;  // "FRM1" in file byte order
constexpr std::uint64_t kFrameHead = 64;         // fixed part of a frame payload
constexpr std::uint64_t kRecordFraming = 16;     // tag + length + checksum
constexpr double kTurn = 6.283185307179586476925;

enum FrameFlags : std::uint8_t { kPeriodEnd = 1, kHasContacts = 2 };

template <class T>
void put(std::string& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

void putString(std::string& out, const std::string& s) {
  put<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}

// Bounds-checked little reader over a byte range.
class Cursor {
 public:
  Cursor(const char* p, std::size_t n) : p_(p), n_(n) {}
  template <class T>
  bool get(T& v) {
    if (pos_ + sizeof v > n_) return false;
    std::memcpy(&v, p_ + pos_, sizeof v);
    pos_ += sizeof v;
    return true;
  }
  bool getString(std::string& s) {
    std::uint32_t len = 0;
    if (!get(len) || len > n_ - pos_) return false;
    s.assign(p_ + pos_, len);
    pos_ += len;
    return true;
  }
  const char* take(std::size_t len) {
    if (len > n_ - pos_) return nullptr;
    const char* at = p_ + pos_;
    pos_ += len;
    return at;
  }
  std::size_t remaining() const { return n_ - pos_; }

 private:
  const char* p_;
  std::size_t n_;
  std::size_t pos_ = 0;
};

std::string sysError(const std::string& what, const std::string& path) {
  return "cannot " + what + " '" + path + "': " + std::strerror(errno);
}

bool preadAll(int fd, void* buf, std::size_t n, std::uint64_t offset) {
  auto* p = static_cast<char*>(buf);
  while (n > 0) {
    const ssize_t got = ::pread(fd, p, n, static_cast<off_t>(offset));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    p += got;
    n -= static_cast<std::size_t>(got);
    offset += static_cast<std::uint64_t>(got);
  }
  return true;
}

bool writeAll(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t put = ::write(fd, p, n);
    if (put < 0 && errno == EINTR) continue;
    if (put <= 0) return false;
    p += put;
    n -= static_cast<std::size_t>(put);
  }
  return true;
}

std::string encodeHeader(const TrajectoryHeader& h) {
  std::string body;
  put<std::uint32_t>(body, static_cast<std::uint32_t>(h.size()));
  put<std::uint32_t>(body, 0);  // reserved
  put(body, h.rAst);
  put(body, h.quakePeriod);
  put(body, h.quakeDuration);
  put(body, h.dt);
  put(body, h.stepsPerPeriod);
  putString(body, h.scene);
  putString(body, h.backend);
  putString(body, h.plan);
  for (double r : h.radius) put(body, static_cast<float>(r));
  body.append(reinterpret_cast<const char*>(h.large.data()), h.large.size());
  std::string out(kMagic, sizeof kMagic);
  put(out, kTrajectoryVersion);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(body.size()));
  out += body;
  put(out, fnv1a(out.data(), out.size()));
  return out;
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
  std::string all(sizeof head + bodyLen + 8, '\0');
  if (!preadAll(fd, all.data(), all.size(), 0)) return bad("has a truncated header");
  std::uint64_t stored = 0;
  std::memcpy(&stored, all.data() + all.size() - 8, 8);
  if (fnv1a(all.data(), all.size() - 8) != stored)
    return bad("has a damaged header (checksum mismatch)");
  Cursor c(all.data() + sizeof head, bodyLen);
  std::uint32_t n = 0, reserved = 0;
  if (!c.get(n) || !c.get(reserved) || !c.get(h.rAst) || !c.get(h.quakePeriod) ||
      !c.get(h.quakeDuration) || !c.get(h.dt) || !c.get(h.stepsPerPeriod) ||
      !c.getString(h.scene) || !c.getString(h.backend) || !c.getString(h.plan))
    return bad("has a truncated header");
  const char* radii = c.take(std::size_t{n} * 4);
  const char* large = c.take(n);
  if (!radii || !large) return bad("has a truncated header");
  h.radius.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    float r;
    std::memcpy(&r, radii + 4 * i, 4);
    h.radius[i] = r;
  }
  h.large.assign(large, large + n);
  return static_cast<std::uint64_t>(all.size());
}

// Scans records from `offset`; lists complete ones, stops at the first torn or foreign one.
void scanFrames(int fd, std::uint64_t offset, std::uint64_t fileSize, std::uint64_t n,
                std::vector<FrameInfo>& frames, std::uint64_t& validEnd) {
  validEnd = offset;
  char head[8 + kFrameHead];
  while (offset + sizeof head <= fileSize && preadAll(fd, head, sizeof head, offset)) {
    std::uint32_t tag = 0, length = 0, contacts = 0;
    std::memcpy(&tag, head, 4);
    std::memcpy(&length, head + 4, 4);
    std::memcpy(&contacts, head + 8 + 36, 4);
    const std::uint64_t recordBytes = length + kRecordFraming;
    if (tag != kFrameTag || recordBytes != trajectoryFrameBytes(n, contacts) ||
        offset + recordBytes > fileSize)
      break;
    FrameInfo f;
    std::uint8_t flags = 0;
    std::memcpy(&f.quake, head + 8, 8);
    std::memcpy(&f.stepInPeriod, head + 16, 8);
    std::memcpy(&f.time, head + 24, 8);
    std::memcpy(&f.bigPsi, head + 32, 8);
    std::memcpy(&flags, head + 40, 1);
    f.periodEnd = (flags & kPeriodEnd) != 0;
    f.hasContacts = (flags & kHasContacts) != 0;
    f.contacts = contacts;
    f.offset = offset;
    f.recordBytes = static_cast<std::uint32_t>(recordBytes);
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

std::uint64_t fileSizeOf(int fd) {
  struct stat st {};
  return ::fstat(fd, &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
}

}  // namespace

std::uint64_t trajectoryFrameBytes(std::uint64_t n, std::uint64_t c) {
  return kRecordFraming + kFrameHead + 6 * n + 12 * c;
}

TrajectoryHeader trajectoryHeaderFor(const World& world, const std::string& plan) {
  TrajectoryHeader h;
  h.scene = world.scene().name;
  h.backend = world.scene().backend;
  h.plan = plan;
  h.rAst = world.rAst();
  h.quakePeriod = world.scene().quake.period;
  h.quakeDuration = world.scene().quake.duration;
  h.dt = world.dt();
  h.stepsPerPeriod = world.stepsPerPeriod();
  h.radius = world.model().radius;
  h.large = world.model().large;
  return h;
}

// ---- writer ----

TrajectoryWriter::TrajectoryWriter(std::string path, int fd, TrajectoryHeader header,
                                   std::int64_t frames)
    : path_(std::move(path)), fd_(fd), header_(std::move(header)), frames_(frames) {}

TrajectoryWriter::TrajectoryWriter(TrajectoryWriter&& o) noexcept
    : path_(std::move(o.path_)),
      fd_(std::exchange(o.fd_, -1)),
      header_(std::move(o.header_)),
      frames_(o.frames_),
      buffer_(std::move(o.buffer_)) {}

TrajectoryWriter& TrajectoryWriter::operator=(TrajectoryWriter&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(o.path_);
    fd_ = std::exchange(o.fd_, -1);
    header_ = std::move(o.header_);
    frames_ = o.frames_;
    buffer_ = std::move(o.buffer_);
  }
  return *this;
}

TrajectoryWriter::~TrajectoryWriter() {
  if (fd_ >= 0) ::close(fd_);
}

Result<TrajectoryWriter> TrajectoryWriter::create(const std::string& path,
                                                  const TrajectoryHeader& header) {
  if (header.size() == 0 || header.large.size() != header.size())
    return Error{"trajectory '" + path + "': the header needs radii and flags for every grain"};
  if (Status s = writeFileAtomic(path, encodeHeader(header)); !s) return s.error();
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) return Error{sysError("append to", path)};
  return TrajectoryWriter(path, fd, header, 0);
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
      return Error{s.error().message + "; cannot resume its recording"};
  const std::uint64_t end =
      keep == 0 ? reader->headerBytes() : frames[keep - 1].offset + frames[keep - 1].recordBytes;
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) return Error{sysError("append to", path)};
  if (::ftruncate(fd, static_cast<off_t>(end)) != 0) {
    const std::string why = sysError("truncate", path);
    ::close(fd);
    return Error{why};
  }
  return TrajectoryWriter(path, fd, reader->header(), static_cast<std::int64_t>(keep));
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
  buffer_.clear();
  buffer_.reserve(bytes);
  put(buffer_, kFrameTag);
  put<std::uint32_t>(buffer_, static_cast<std::uint32_t>(bytes - kRecordFraming));
  put(buffer_, s.quake);
  put(buffer_, s.stepInPeriod);
  put(buffer_, s.time);
  put(buffer_, s.bigPsi);
  const std::uint8_t flags = (s.periodEnd ? kPeriodEnd : 0) | (s.hasContacts ? kHasContacts : 0);
  put(buffer_, flags);
  buffer_.append(3, '\0');
  put(buffer_, contacts);
  put(buffer_, x0);
  put(buffer_, y0);
  put(buffer_, scale);
  auto quantise = [](double v) {
    return static_cast<std::uint16_t>(std::clamp(std::lround(v), 0L, 65535L));
  };
  for (std::size_t i = 0; i < n; ++i) put(buffer_, quantise((s.x[i] - x0) * inv));
  for (std::size_t i = 0; i < n; ++i) put(buffer_, quantise((s.y[i] - y0) * inv));
  for (std::size_t i = 0; i < n; ++i) {
    const double turns = s.angle[i] / kTurn - std::floor(s.angle[i] / kTurn);
    put(buffer_, static_cast<std::uint16_t>(std::lround(turns * 65536.0) & 0xFFFF));
  }
  for (std::uint32_t k = 0; k < contacts; ++k) {
    const SnapshotContact& c = s.contacts[k];
    if (c.i >= n || c.j >= n)
      return Error{"trajectory '" + path_ + "': contact " + std::to_string(k) +
                   " names a grain past " + std::to_string(n)};
    put(buffer_, c.i);
    put(buffer_, c.j);
    put(buffer_, static_cast<float>(c.fn));
  }
  put(buffer_, fnv1a(buffer_.data(), buffer_.size()));
  if (!writeAll(fd_, buffer_.data(), buffer_.size())) return Error{sysError("append to", path_)};
  ++frames_;
  return okStatus();
}

Status TrajectoryWriter::sync() {
  if (::fsync(fd_) != 0) return Error{sysError("flush", path_)};
  return okStatus();
}

// ---- reader ----

TrajectoryReader::TrajectoryReader(TrajectoryReader&& o) noexcept
    : path_(std::move(o.path_)),
      fd_(std::exchange(o.fd_, -1)),
      header_(std::move(o.header_)),
      frames_(std::move(o.frames_)),
      droppedTail_(o.droppedTail_),
      validBytes_(o.validBytes_),
      headerBytes_(o.headerBytes_) {}

TrajectoryReader& TrajectoryReader::operator=(TrajectoryReader&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(o.path_);
    fd_ = std::exchange(o.fd_, -1);
    header_ = std::move(o.header_);
    frames_ = std::move(o.frames_);
    droppedTail_ = o.droppedTail_;
    validBytes_ = o.validBytes_;
    headerBytes_ = o.headerBytes_;
  }
  return *this;
}

TrajectoryReader::~TrajectoryReader() {
  if (fd_ >= 0) ::close(fd_);
}

Result<TrajectoryReader> TrajectoryReader::open(const std::string& path) {
  TrajectoryReader r;
  r.path_ = path;
  r.fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (r.fd_ < 0) return Error{sysError("read trajectory", path)};
  auto first = decodeHeader(r.fd_, path, r.header_);
  if (!first) return first.error();
  r.headerBytes_ = *first;
  const std::uint64_t size = fileSizeOf(r.fd_);
  scanFrames(r.fd_, r.headerBytes_, size, r.header_.size(), r.frames_, r.validBytes_);
  // A kill leaves at worst one torn record; one whose bytes never reached the disk whole
  // fails its checksum and is dropped the same way.
  std::string bytes;
  if (!r.frames_.empty() && !readRecord(r.fd_, r.frames_.back(), bytes, "last frame")) {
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
  if (Status s = readRecord(fd_, f, bytes, frameName(path_, index, f)); !s) return s.error();
  const std::size_t n = header_.size();
  Cursor c(bytes.data() + 48, bytes.size() - 48 - 8);  // after the clock, Ψ, flags, count
  double x0 = 0, y0 = 0, scale = 0;
  c.get(x0);
  c.get(y0);
  c.get(scale);
  const char* qx = c.take(2 * n);
  const char* qy = c.take(2 * n);
  const char* qa = c.take(2 * n);
  Snapshot s;
  s.scene = header_.scene;
  s.backend = header_.backend;
  s.quake = f.quake;
  s.stepInPeriod = f.stepInPeriod;
  s.periodEnd = f.periodEnd;
  s.time = f.time;
  s.bigPsi = f.bigPsi;
  s.rAst = header_.rAst;
  s.quakePeriod = header_.quakePeriod;
  s.quakeDuration = header_.quakeDuration;
  s.radius = header_.radius;
  s.large = header_.large;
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
  for (auto& ct : s.contacts) {
    float fn = 0;
    c.get(ct.i);
    c.get(ct.j);
    c.get(fn);
    ct.fn = fn;
  }
  return s;
}

Status TrajectoryReader::verify(std::size_t index) const {
  std::string bytes;
  return readRecord(fd_, frames_.at(index), bytes, frameName(path_, index, frames_[index]));
}

std::int64_t TrajectoryReader::findPeriodEnd(std::int64_t quake) const {
  for (std::size_t i = 0; i < frames_.size(); ++i)
    if (frames_[i].periodEnd && frames_[i].quake == quake) return static_cast<std::int64_t>(i);
  return -1;
}

}  // namespace rubble::sim
