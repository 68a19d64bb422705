#pragma once
// The sbatch job-array script of a sweep (docs/CAMPAIGNS.md, "Slurm"): one array task per
// unfinished job, each running `rubble sweep --task K DIR`, so the job ↔ task mapping lives in
// one place (the sweep directory) for Slurm and the local pool alike.

#include <cstddef>
#include <string>
#include <vector>

#include "sim/result.h"

namespace rubble::sim {

/// What `rubble sweep --slurm` passes to sbatch (empty = the cluster's default).
struct SlurmOptions {
  std::string partition;  ///< --partition
  std::string time;       ///< --time, e.g. "02:00:00"
  int cpusPerTask = 1;    ///< --cpus-per-task; rubble runs one thread per job
  std::string mem;        ///< --mem, e.g. "1G"
  std::string account;    ///< --account
  std::string qos;        ///< --qos
};

/// "0-3,7,9-10": the array specification of sorted, distinct indices.
std::string arrayRanges(const std::vector<std::size_t>& indices);

/// The script: #SBATCH lines (name, array of `indices`, per-task log in DIR/logs/%a.log
/// appended, options), then exec of `rubble` on the task. Paths must be absolute.
std::string slurmArrayScript(const std::string& name, const std::string& sweepDir,
                             const std::string& rubble, const std::vector<std::size_t>& indices,
                             const SlurmOptions& options);

/// Writes DIR/slurm/array.sh (executable) for the jobs `indices` of the sweep in `sweepDir`
/// (made absolute) running `rubble`; returns the script's path.
Result<std::string> writeSlurmArray(const std::string& name, const std::string& sweepDir,
                                    const std::string& rubble,
                                    const std::vector<std::size_t>& indices,
                                    const SlurmOptions& options);

}  // namespace rubble::sim
