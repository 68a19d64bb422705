#pragma once
// The files of `rubble compare` (docs/FORMATS.md): compare.md (the table, mean ± sd per backend,
// paired differences and z), compare.json (the same with per-seed values and the run list),
// psi.csv (every row of every run) and psi_stats.csv (Ψ per quake over seeds, per backend).

#include <string>
#include <vector>

#include "sim/analysis/compare_table.h"

namespace rubble::sim {

/// Where a comparison came from, for the headers of its files.
struct CompareContext {
  std::string scene;                       ///< scene name
  std::string sceneSource;                 ///< scene file
  std::string command;                     ///< the command line
  std::vector<std::string> initialHashes;  ///< per seed: hash of the initial grains (hex)
};

/// compare.md: the table, one column per backend (mean ± sd), then each paired difference and z.
std::string compareMarkdown(const CompareTable& table, const CompareContext& context,
                            const std::vector<CompareRun>& runs);
/// compare.json: the same numbers, with per-seed values and the run list.
std::string compareJson(const CompareTable& table, const CompareContext& context,
                        const std::vector<CompareRun>& runs);
/// psi.csv: quake,backend,seed,Psi for every row of every run.
std::string psiLongCsv(const std::vector<CompareRun>& runs);
/// psi_stats.csv: quake, then per backend mean, sd, min, max of Ψ over seeds.
std::string psiStatsCsv(const std::vector<CompareRun>& runs,
                        const std::vector<std::string>& backends, std::int64_t quakes);

}  // namespace rubble::sim
