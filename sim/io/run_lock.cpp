#include "sim/io/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

namespace rubble::sim {
namespace {

// "pid 4242 on host, since 2024-05-01T10:00:00Z": who holds the lock, written into the file.
std::string holderText() {
  char host[256] = "unknown host";
  if (::gethostname(host, sizeof host) != 0) std::strcpy(host, "unknown host");
  host[sizeof host - 1] = '\0';
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return "pid " + std::to_string(::getpid()) + " on " + host + ", since " + stamp;
}

// The holder named in the file, one line, at most 300 bytes (the file is anybody's to edit).
std::string readHolder(int fd) {
  char buf[301] = {};
  const ssize_t got = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string text(buf, got > 0 ? static_cast<std::size_t>(got) : 0);
  if (const auto nl = text.find('\n'); nl != std::string::npos) text.resize(nl);
  return text.empty() ? "another process (it has not written its name yet)" : text;
}

}  // namespace

std::string RunLock::pathFor(const std::string& dir) { return dir + "/run.lock"; }

Result<RunLock> RunLock::acquire(const std::string& dir) {
  const std::string path = pathFor(dir);
  RunLock lock;
  lock.fd_.reset(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644));
  if (!lock.fd_.valid())
    return ioError("cannot open the lock file '" + path + "': " + std::strerror(errno));
  if (::flock(lock.fd_.get(), LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK)
      return ioError("run directory '" + dir +
                     "' is in use by another rubble: " + readHolder(lock.fd_.get()) + " (" + path +
                     "); wait for it to finish, or use another --out");
    return ioError("cannot lock '" + path + "': " + std::strerror(errno));
  }
  const std::string holder = holderText() + "\n";
  if (::ftruncate(lock.fd_.get(), 0) != 0 ||
      !writeAll(lock.fd_.get(), holder.data(), holder.size()))
    return ioError("cannot write the lock file '" + path + "': " + std::strerror(errno));
  return lock;
}

}  // namespace rubble::sim
