#pragma once
// JSON files (summary.json, compare.json, report.json; docs/FORMATS.md) through nlohmann-json,
// with insertion-ordered keys so the files read in the order they are written. Non-finite
// numbers are written as null. Reading never throws: a bad file is an Error naming it.

#include <string>

#include <nlohmann/json.hpp>

#include "sim/result.h"

namespace rubble::sim {

using Json = nlohmann::ordered_json;

/// The document as text, indented by two spaces, with a trailing newline.
std::string dumpJson(const Json& j);
/// Parses `text`; `source` names it in the message of a parse error.
Result<Json> parseJson(const std::string& text, const std::string& source);
/// Reads and parses a file.
Result<Json> readJsonFile(const std::string& path);
/// A number, or null when it is not finite (NaN, ±inf), as JSON has no such values.
Json finiteOrNull(double v);

}  // namespace rubble::sim
