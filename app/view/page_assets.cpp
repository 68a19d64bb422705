#include "app/view/page_assets.h"

namespace rubble::app::view {

const PageAsset* findPageAsset(const std::string& path) {
  const std::string wanted = path == "/" ? "/index.html" : path;
  for (const PageAsset& a : pageAssets())
    if (wanted == a.path) return &a;
  return nullptr;
}

}  // namespace rubble::app::view
