#include "sim/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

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
  if (!f.fd_.valid()) return Error{"cannot write '" + f.tmp_ + "': " + std::strerror(errno)};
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
    return Error{"cannot write '" + tmp_ + "': " + std::strerror(errno)};
  return okStatus();
}

Status AtomicFile::commit() {
  if (::fsync(fd_.get()) != 0 || ::close(fd_.get()) != 0) {
    const std::string why = std::strerror(errno);
    fd_.release();
    ::unlink(tmp_.c_str());
    return Error{"cannot flush '" + tmp_ + "': " + why};
  }
  fd_.release();
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp_.c_str());
    return Error{"cannot replace '" + path_ + "': " + why};
  }
  return okStatus();
}

Status writeFileAtomic(const std::string& path, std::string_view bytes) {
  auto file = AtomicFile::open(path);
  if (!file) return file.error();
  if (Status s = file->write(bytes); !s) return s;
  return file->commit();
}

Result<std::string> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot read '" + path + "': " + std::strerror(errno)};
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace rubble::sim
