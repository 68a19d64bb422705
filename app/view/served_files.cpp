#include "app/view/served_files.h"

#include <filesystem>
#include <sstream>

namespace rubble::app::view {

namespace fs = std::filesystem;

sim::Result<std::string> resolveServedFile(const std::string& root, const std::string& relative) {
  if (relative.empty() || relative.front() == '/')
    return sim::Error{"not a file of the run: '" + relative + "'"};
  if (relative.find('\0') != std::string::npos || relative.find('\\') != std::string::npos)
    return sim::Error{"not a file of the run: the name holds a NUL or a backslash"};
  fs::path path = fs::path(root);
  std::stringstream parts(relative);
  std::string part;
  std::size_t depth = 0;
  while (std::getline(parts, part, '/')) {
    if (part.empty() || part == "." || part == "..")
      return sim::Error{"not a file of the run: '" + relative + "' (empty, '.' or '..' part)"};
    path /= part;
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(path, ec);
    if (ec || !fs::exists(st)) return sim::Error{"no such file in the run: '" + relative + "'"};
    if (fs::is_symlink(st))
      return sim::Error{"'" + relative + "' goes through a symbolic link: not served"};
    ++depth;
  }
  if (relative.back() == '/' || depth == 0)
    return sim::Error{"not a file of the run: '" + relative + "'"};
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(path, ec)))
    return sim::Error{"'" + relative + "' is not a regular file: not served"};
  return path.string();
}

}  // namespace rubble::app::view
