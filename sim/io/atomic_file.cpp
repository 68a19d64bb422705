#include "sim/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace rubble::sim {

std::string temporaryPathFor(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

Result<AtomicFile> AtomicFile::open(const std::string& path) {
  // The rename would replace whatever `path` is: never let it replace a device, FIFO or
  // directory (writing to /dev/null must not turn /dev/null into a file).
  struct stat st;
  if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    return Error{"refusing to replace '" + path + "': it exists and is not a regular file"};
  AtomicFile f;
  f.path_ = path;
  f.tmp_ = temporaryPathFor(path);
  f.fd_.reset(::open(f.tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
  if (!f.fd_.valid()) return ioError("cannot write '" + f.tmp_ + "': " + std::strerror(errno));
  return f;
}

AtomicFile::~AtomicFile() {
  if (fd_.valid()) {
    fd_.reset();
    ::unlink(tmp_.c_str());
  }
}

Status AtomicFile::write(std::string_view bytes) {
  if (!writeAll(fd_.get(), bytes.data(), bytes.size()))
    return ioError("cannot write '" + tmp_ + "': " + std::strerror(errno));
  return okStatus();
}

Status AtomicFile::commit() {
  if (::fsync(fd_.get()) != 0 || ::close(fd_.get()) != 0) {
    const std::string why = std::strerror(errno);
    fd_.release();
    ::unlink(tmp_.c_str());
    return ioError("cannot flush '" + tmp_ + "': " + why);
  }
  fd_.release();
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp_.c_str());
    return ioError("cannot replace '" + path_ + "': " + why);
  }
  return okStatus();
}

Status writeFileAtomic(const std::string& path, std::string_view bytes) {
  auto file = AtomicFile::open(path);
  if (!file) return file.error();
  if (Status s = file->write(bytes); !s) return s;
  return file->commit();
}

Result<std::string> readFile(const std::string& path, std::size_t maxBytes) {
  UniqueFd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (!fd.valid()) return Error{"cannot read '" + path + "': " + std::strerror(errno)};
  // A directory opens for reading on Linux and then reads as nothing: say what it is instead.
  struct stat st;
  if (::fstat(fd.get(), &st) != 0)
    return Error{"cannot read '" + path + "': " + std::strerror(errno)};
  if (S_ISDIR(st.st_mode))
    return Error{"cannot read '" + path + "': it is a directory, not a file"};
  std::string out;
  auto tooLong = [&] {
    return Error{"cannot read '" + path + "': it is longer than " + std::to_string(maxBytes) +
                 " bytes, far more than a file of this kind holds"};
  };
  if (S_ISREG(st.st_mode)) {
    if (static_cast<std::uint64_t>(st.st_size) > maxBytes) return tooLong();
    out.reserve(static_cast<std::size_t>(st.st_size));
  }
  char buf[65536];
  while (true) {
    const ssize_t got = ::read(fd.get(), buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return Error{"cannot read '" + path + "': " + std::strerror(errno)};
    if (got == 0) break;
    if (out.size() + static_cast<std::size_t>(got) > maxBytes) return tooLong();
    out.append(buf, static_cast<std::size_t>(got));
  }
  return out;
}

}  // namespace rubble::sim
