#pragma once
// The one table of scene keys: name, type, allowed range, unit, meaning, and where it lives in
// SceneDef. Reading, writing, --set and the docs all walk this table.

#include <span>

#include "sim/scene.h"

namespace rubble::sim {

enum class ParamKind { Int, Double, Bool, String, Seed };

/// One scene key.
struct Param {
  const char* key;                ///< "section.key" as written in scene files
  ParamKind kind;                 ///< value type
  double lo, hi;                  ///< allowed closed range for numbers (hi may be +inf)
  const char* unit;               ///< unit, "" if dimensionless
  const char* doc;                ///< one-line meaning with the paper's value
  void* (*ref)(SceneDef&);        ///< where the value lives
  const char* choices = nullptr;  ///< for strings: allowed values separated by '|'
  bool zeroMeansAuto = false;     ///< number where 0 (or the string "auto") selects a rule
};

/// All keys in file order.
std::span<const Param> sceneParams();
/// The key's entry, or nullptr.
const Param* findParam(const char* key);

}  // namespace rubble::sim
