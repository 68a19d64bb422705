#pragma once
// Scene files (TOML): reading with validation, overrides from the command line, and writing the
// resolved scene with every default spelled out. Keys and ranges: sim/scene_params.cpp.

#include <string>
#include <string_view>
#include <vector>

#include "sim/result.h"
#include "sim/scene.h"

namespace rubble::sim {

/// Reads and validates a scene file; unknown keys and out-of-range values are errors.
Result<SceneDef> loadScene(const std::string& path);
/// Parses scene text; `source` names it in messages (a path or "<string>").
Result<SceneDef> parseScene(std::string_view text, std::string_view source);
/// Applies one "section.key=value" override (the CLI's --set) and revalidates.
Status applyOverride(SceneDef& scene, std::string_view assignment);
/// Cross-field checks (ranges of single keys are checked when they are read).
Status validateScene(const SceneDef& scene);
/// The scene as TOML with every key, its value, unit and allowed range as comments.
std::string formatScene(const SceneDef& scene);
struct Param;
/// One key's value as TOML text, as formatScene writes it ("auto" for an automatic R_ast).
/// Param::ref needs a mutable scene; nothing is written through it.
std::string formatParamValue(const Param& p, SceneDef& scene);
/// One key whose value differs between two scenes, as scene files write the values.
struct SceneDifference {
  std::string key;     ///< "contact.mu"
  std::string first;   ///< its value in the first scene, "0.8"
  std::string second;  ///< in the second, "0.5"
};
/// The keys whose values differ, in file order; empty when the scenes describe the same run.
std::vector<SceneDifference> sceneDifferences(const SceneDef& a, const SceneDef& b);
/// "contact.mu = 0.8 in A, 0.5 in B; …": the first few differences in a sentence.
std::string describeDifferences(const std::vector<SceneDifference>& d, const std::string& a,
                                const std::string& b);
/// The departures from the paper's model a scene turns on (docs/FLYWHEELS.md, "Departures"):
/// "departure.torque_damping = 0.7", one per departure.* key away from its default, in file
/// order; empty for the paper's law. Reports and figures name them so that a departure's runs
/// are never read as the paper's model.
std::vector<std::string> sceneDepartures(const SceneDef& scene);
/// Every key a scene file may hold, in file order ("section.key").
std::vector<std::string> sceneKeys();
/// The key table as markdown (key, default, unit, range, meaning): docs/SCENE.md.
std::string sceneKeysMarkdown();

}  // namespace rubble::sim
