#include "sim/io/binary_codec.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "sim/state_hash.h"

namespace rubble::sim {

void ByteWriter::putChecksum() { put(fnv1a(out_.data(), out_.size())); }

bool ByteReader::getBlob(std::string& out, std::size_t maxBytes) {
  const std::size_t start = pos_;
  std::uint64_t n = 0;
  if (!get(n) || n > remaining() || n > maxBytes) {
    pos_ = start;
    return false;
  }
  out.assign(p_ + pos_, n);
  pos_ += n;
  return true;
}

bool ByteReader::getString32(std::string& s) {
  const std::size_t start = pos_;
  std::uint32_t n = 0;
  if (!get(n) || n > remaining()) {
    pos_ = start;
    return false;
  }
  s.assign(p_ + pos_, n);
  pos_ += n;
  return true;
}

void UniqueFd::reset(int fd) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
}

bool writeAll(int fd, const void* data, std::size_t n) {
  const auto* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t put = ::write(fd, p, n);
    if (put < 0 && errno == EINTR) continue;
    if (put <= 0) return false;
    p += put;
    n -= static_cast<std::size_t>(put);
  }
  return true;
}

bool preadAll(int fd, void* data, std::size_t n, std::uint64_t offset) {
  auto* p = static_cast<char*>(data);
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

std::uint64_t fileSizeOf(int fd) {
  struct stat st {};
  return ::fstat(fd, &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
}

}  // namespace rubble::sim
