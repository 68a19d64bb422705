#include "sim/io/json.h"

#include <cmath>

#include "sim/io/atomic_file.h"

namespace rubble::sim {

std::string dumpJson(const Json& j) {
  // error_handler replace: a string that is not UTF-8 (a scene name from a careless file) is
  // written with U+FFFD instead of throwing.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

Result<Json> parseJson(const std::string& text, const std::string& source) {
  Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return Error{source + ": not valid JSON"};
  return j;
}

Result<Json> readJsonFile(const std::string& path) {
  auto text = readFile(path);
  if (!text) return text.error();
  return parseJson(*text, path);
}

Json finiteOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace rubble::sim
