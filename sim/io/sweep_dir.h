#pragma once
// The sweep directory (docs/CAMPAIGNS.md, "Sweep directory"): the frozen sweep file and base
// scene, jobs.csv, one run directory per job under runs/, one log per job under logs/, one
// state file per job under state/, and the aggregated results.csv. Everything a job needs is in
// the directory, so a job runs the same on this machine and on any node that mounts it.

#include <cstddef>
#include <string>
#include <vector>

#include "sim/io/sweep_spec.h"
#include "sim/result.h"
#include "sim/scene.h"

namespace rubble::sim {

/// Where a job stands.
enum class JobStatus { Pending, Running, Done, Failed, Interrupted };

/// A job's state file: its status and one line of detail (failure message, host and pid).
struct JobState {
  JobStatus status = JobStatus::Pending;
  std::string detail;
};

/// "pending", "running", "done", "failed", "interrupted".
const char* jobStatusName(JobStatus s);

/// An opened sweep directory: its spec, base scene and jobs.
struct SweepDir {
  std::string dir;  ///< the sweep directory
  SweepSpec spec;
  SceneDef base;
  std::vector<SweepJob> jobs;

  std::string runDir(std::size_t job) const { return dir + "/runs/" + jobs[job].id; }
  std::string logFile(std::size_t job) const {
    return dir + "/logs/" + std::to_string(job) + ".log";
  }
  std::string stateFile(std::size_t job) const { return dir + "/state/" + std::to_string(job); }
};

/// File names inside a sweep directory.
inline constexpr const char* kSweepSpecFile = "sweep.toml";
inline constexpr const char* kSweepSceneFile = "base_scene.toml";
inline constexpr const char* kSweepJobsFile = "jobs.csv";
inline constexpr const char* kSweepNameFile = "name";
inline constexpr const char* kSweepResultsFile = "results.csv";

/// Whether `dir` holds a sweep (its sweep.toml).
bool isSweepDir(const std::string& dir);

/// Creates the directory with the frozen spec text, the resolved base scene and jobs.csv.
Status createSweepDir(const std::string& dir, const std::string& specText,
                      const std::string& baseSceneText, const SweepSpec& spec,
                      const std::vector<SweepJob>& jobs);

/// Opens a sweep directory: parses its frozen spec and base scene and expands the jobs.
Result<SweepDir> openSweepDir(const std::string& dir);

/// Reads job `k`'s state (Pending when it has none).
JobState readJobState(const SweepDir& sweep, std::size_t k);
/// Writes job `k`'s state atomically.
Status writeJobState(const SweepDir& sweep, std::size_t k, const JobState& state);

/// results.csv: one row per finished job (id, backend, seed, parameters, quakes, final Ψ, the
/// paper-form fit Ψ∞ and τ with errors and status, d̄_s, d̄_l, α_S). Deterministic: no timings.
Result<std::string> sweepResultsCsv(const SweepDir& sweep);

}  // namespace rubble::sim
