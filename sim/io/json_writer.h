#pragma once
// A small streaming JSON writer for summaries and tables (no parsing needed by rubble).

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rubble::sim {

class JsonWriter {
 public:
  JsonWriter& beginObject(std::string_view key = {});
  JsonWriter& endObject();
  JsonWriter& beginArray(std::string_view key = {});
  JsonWriter& endArray();
  JsonWriter& value(std::string_view key, double v);
  JsonWriter& value(std::string_view key, std::int64_t v);
  JsonWriter& value(std::string_view key, int v) { return value(key, std::int64_t{v}); }
  JsonWriter& value(std::string_view key, bool v);
  JsonWriter& value(std::string_view key, std::string_view v);
  JsonWriter& value(std::string_view key, const char* v) { return value(key, std::string_view(v)); }
  JsonWriter& null(std::string_view key);
  /// Array element (key empty).
  JsonWriter& element(double v) { return value({}, v); }
  const std::string& str() const { return out_; }

 private:
  void prefix(std::string_view key);
  static std::string quote(std::string_view s);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
};

}  // namespace rubble::sim
