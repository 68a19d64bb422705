#pragma once
// Sweep files (docs/CAMPAIGNS.md, "Sweep files"): a base scene, parameters given as lists
// (combined as a grid or zipped), seeds, quakes and backends, expanded into jobs with
// deterministic ids and directory names: the same file always gives the same jobs.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/result.h"
#include "sim/scene.h"

namespace rubble::sim {

/// Sweeps larger than this are refused unless forced (a typo in a grid is a common way to ask
/// for a million runs).
inline constexpr std::size_t kMaxSweepJobs = 10000;

/// One varied scene key and its values, as scene-value text ("0.5", "inf", "box2d").
struct SweepParameter {
  std::string key;                  ///< "contact.mu"
  std::vector<std::string> values;  ///< in file order
};

/// A parsed sweep file.
struct SweepSpec {
  std::string name;                        ///< label; default the file's stem
  std::string scenePath;                   ///< base scene, resolved against the file's folder
  std::int64_t quakes = 0;                 ///< quakes per job, after the collapse
  std::vector<std::uint64_t> seeds;        ///< init.seed of each repetition
  std::vector<std::string> backends;       ///< empty = the base scene's
  bool zip = false;                        ///< combine = "zip": i-th values together; else grid
  bool frames = false;                     ///< record trajectories (pictures) in every job
  std::vector<SweepParameter> parameters;  ///< varied keys, sorted by key
  std::vector<std::pair<std::string, std::string>> fixed;  ///< [set]: applied to every job
};

/// One job: one parameter point, backend and seed.
struct SweepJob {
  std::size_t index = 0;  ///< 0-based; the Slurm array index
  std::string id;         ///< directory name under runs/: "003-mu0.5-seed1"
  std::vector<std::pair<std::string, std::string>> point;  ///< (key, value) of each parameter
  std::string backend;                                     ///< backend name
  std::uint64_t seed = 1;                                  ///< init.seed
  std::vector<std::string> sets;  ///< every override in order, "key=value" (--set form)
};

/// Parses sweep text; `source` (a path) names it in messages and anchors the scene path.
Result<SweepSpec> parseSweepSpec(std::string_view text, const std::string& source);

/// Number of jobs the spec expands to (points × backends × seeds).
std::size_t sweepJobCount(const SweepSpec& spec);

/// The jobs in order: parameter points (grid: last key fastest; zip: i-th values), then
/// backends, then seeds (fastest). Each job's scene is checked against `base`: a value out of
/// range is an error naming the job and the key.
Result<std::vector<SweepJob>> expandSweep(const SweepSpec& spec, const SceneDef& base);

/// The scene of one job: `base` with the job's overrides.
Result<SceneDef> jobScene(const SceneDef& base, const SweepJob& job);

/// jobs.csv: job, id, backend, seed, one column per parameter, quakes.
std::string sweepJobsCsv(const SweepSpec& spec, const std::vector<SweepJob>& jobs);

}  // namespace rubble::sim
