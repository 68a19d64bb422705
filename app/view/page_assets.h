#pragma once
// The viewer page's files (app/view/page/), compiled into the binary at build time by
// app/view/embed_page.cmake.

#include <cstddef>
#include <string>
#include <vector>

namespace rubble::app::view {

/// One embedded file.
struct PageAsset {
  const char* path;  ///< URL path, "/index.html"
  const char* mime;  ///< Content-Type
  const char* data;  ///< the bytes
  std::size_t size;  ///< their count
};
/// Every embedded file.
const std::vector<PageAsset>& pageAssets();
/// The file at URL `path` ("/" is "/index.html"), or nullptr.
const PageAsset* findPageAsset(const std::string& path);

}  // namespace rubble::app::view
