#include "sim/io/path_status.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace rubble::sim {

Result<PathKind> pathKind(const std::string& path, bool follow) {
  struct stat st {};
  if ((follow ? ::stat(path.c_str(), &st) : ::lstat(path.c_str(), &st)) != 0) {
    if (errno == ENOENT) return PathKind::Missing;
    return Error{"cannot look at '" + path + "': " + std::strerror(errno)};
  }
  if (S_ISREG(st.st_mode)) return PathKind::File;
  if (S_ISDIR(st.st_mode)) return PathKind::Directory;
  if (S_ISLNK(st.st_mode)) return PathKind::Link;
  return PathKind::Other;
}

}  // namespace rubble::sim
