#pragma once
// The parts of `rubble sweep` (app/sweep_command.cpp) that run the jobs (app/sweep_modes.cpp).

#include <cstddef>
#include <string>
#include <vector>

#include "sim/io/sweep_dir.h"
#include "sim/io/sweep_slurm.h"

namespace rubble::app {

/// This program's path (what the pool and the array run for each job).
std::string selfPath();
/// Runs `todo` on this machine, `slots` at a time; the exit code of the sweep.
int runLocal(const sim::SweepDir& sweep, const std::vector<std::size_t>& todo, int slots);
/// Writes the job array of `todo` and submits it when sbatch exists (not with `dryRun`).
int submitSlurm(const sim::SweepDir& sweep, const std::vector<std::size_t>& todo,
                const sim::SlurmOptions& options, bool dryRun, bool wait);
/// Prints (unless `quiet`) where the sweep stands; rewrites results.csv; 1 if a job failed.
int sweepStatus(const std::string& dir, bool quiet);

}  // namespace rubble::app
