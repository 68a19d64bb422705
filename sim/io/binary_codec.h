#pragma once
// The one binary codec of rubble's files (checkpoint.bin, trajectory.bin; docs/FORMATS.md):
// little-endian fixed-size values appended to a byte string, read back through a bounds-checked
// cursor that never trusts a length before checking it against the bytes left, and the POSIX
// plumbing both files need (an owned descriptor, whole writes, whole positioned reads).

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace rubble::sim {

static_assert(std::endian::native == std::endian::little,
              "rubble's file formats are little-endian");

/// Appends values to a byte string.
class ByteWriter {
 public:
  /// A trivially copyable value, as its bytes.
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  /// Raw bytes, no length.
  void putRaw(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  /// A u64 byte count, then the bytes.
  void putBlob(const void* p, std::size_t n) {
    put<std::uint64_t>(n);
    putRaw(p, n);
  }
  void putBlob(const std::string& s) { putBlob(s.data(), s.size()); }
  /// An array as a blob of its elements' bytes.
  template <class T>
  void putArray(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    putBlob(v.data(), v.size() * sizeof(T));
  }
  /// A u32 byte count, then the bytes (short strings in headers).
  void putString32(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    out_.append(s);
  }
  /// The FNV-1a 64 of everything written so far (sim/state_hash.h), appended.
  void putChecksum();

  std::string& bytes() { return out_; }
  const std::string& bytes() const { return out_; }
  std::size_t size() const { return out_.size(); }
  void clear() { out_.clear(); }
  void reserve(std::size_t n) { out_.reserve(n); }

 private:
  std::string out_;
};

/// Reads values back from a byte range. Every read checks the bytes left first; a failed read
/// consumes nothing and returns false.
class ByteReader {
 public:
  ByteReader(const char* p, std::size_t n) : p_(p), n_(n) {}
  explicit ByteReader(const std::string& s) : ByteReader(s.data(), s.size()) {}

  template <class T>
  bool get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (sizeof v > remaining()) return false;
    std::memcpy(&v, p_ + pos_, sizeof v);
    pos_ += sizeof v;
    return true;
  }
  /// The next `n` bytes, or nullptr when fewer are left.
  const char* take(std::size_t n) {
    if (n > remaining()) return nullptr;
    const char* at = p_ + pos_;
    pos_ += n;
    return at;
  }
  /// A blob (u64 count + bytes); false if the count exceeds `maxBytes` or the bytes left.
  bool getBlob(std::string& out, std::size_t maxBytes = SIZE_MAX);
  /// An array blob of exactly `count` elements (the count is the caller's, from a header).
  template <class T>
  bool getArray(std::vector<T>& v, std::size_t count) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t start = pos_;
    std::uint64_t bytes = 0;
    if (!get(bytes) || count > remaining() / sizeof(T) || bytes != count * sizeof(T)) {
      pos_ = start;
      return false;
    }
    v.resize(count);
    if (count) std::memcpy(v.data(), p_ + pos_, bytes);
    pos_ += bytes;
    return true;
  }
  /// A u32-counted string.
  bool getString32(std::string& s);
  std::size_t remaining() const { return n_ - pos_; }
  std::size_t position() const { return pos_; }

 private:
  const char* p_;
  std::size_t n_;
  std::size_t pos_ = 0;
};

/// Owns a POSIX file descriptor: closed on destruction, move-only.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  UniqueFd(UniqueFd&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
  UniqueFd& operator=(UniqueFd&& o) noexcept {
    if (this != &o) reset(std::exchange(o.fd_, -1));
    return *this;
  }
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  ~UniqueFd() { reset(); }
  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  /// Closes the descriptor held (if any) and takes `fd`.
  void reset(int fd = -1);
  /// Gives up ownership without closing (the caller closed it).
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_ = -1;
};

/// Writes all `n` bytes (retrying short writes and EINTR); false with errno set on failure.
bool writeAll(int fd, const void* p, std::size_t n);
/// Reads exactly `n` bytes at `offset`; false on an error or end of file first.
bool preadAll(int fd, void* p, std::size_t n, std::uint64_t offset);
/// Size of the open file [bytes], 0 if it cannot be told.
std::uint64_t fileSizeOf(int fd);

}  // namespace rubble::sim
