#include "sim/io/sweep_dir.h"

#include <cstdio>
#include <filesystem>

#include "sim/analysis/run_analysis.h"
#include "sim/io/atomic_file.h"
#include "sim/io/path_status.h"
#include "sim/io/scene_io.h"
#include "sim/io/series_csv.h"

namespace rubble::sim {
namespace {

namespace fs = std::filesystem;

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

}  // namespace

const char* jobStatusName(JobStatus s) {
  switch (s) {
    case JobStatus::Pending:
      return "pending";
    case JobStatus::Running:
      return "running";
    case JobStatus::Done:
      return "done";
    case JobStatus::Failed:
      return "failed";
    case JobStatus::Interrupted:
      return "interrupted";
  }
  return "?";
}

bool isSweepDir(const std::string& dir) {
  auto kind = pathKind(dir + "/" + kSweepSpecFile);  // never throws (sim/io/path_status.h)
  return kind && *kind == PathKind::File;
}

Status createSweepDir(const std::string& dir, const std::string& specText,
                      const std::string& baseSceneText, const SweepSpec& spec,
                      const std::vector<SweepJob>& jobs) {
  std::error_code ec;
  for (const char* sub : {"runs", "logs", "state"}) {
    fs::create_directories(fs::path(dir) / sub, ec);
    if (ec) return Error{"cannot create '" + (fs::path(dir) / sub).string() + "': " + ec.message()};
  }
  if (auto s = writeFileAtomic(dir + "/" + kSweepSceneFile, baseSceneText); !s) return s;
  if (auto s = writeFileAtomic(dir + "/" + kSweepJobsFile, sweepJobsCsv(spec, jobs)); !s) return s;
  // The name defaults to the sweep file's stem, which the frozen copy no longer has.
  if (auto s = writeFileAtomic(dir + "/" + kSweepNameFile, spec.name + "\n"); !s) return s;
  // The spec last: a directory with sweep.toml is a complete sweep.
  return writeFileAtomic(dir + "/" + kSweepSpecFile, specText);
}

Result<SweepDir> openSweepDir(const std::string& dir) {
  const std::string specPath = dir + "/" + kSweepSpecFile;
  auto text = readFile(specPath);
  if (!text) return Error{"'" + dir + "' is not a sweep directory (no " + kSweepSpecFile + ")"};
  auto spec = parseSweepSpec(*text, specPath);
  if (!spec) return spec.error();
  if (auto name = readFile(dir + "/" + kSweepNameFile))
    spec->name = name->substr(0, name->find('\n'));
  // The frozen base scene, not the file the spec names: the sweep runs what it started with.
  auto sceneText = readFile(dir + "/" + kSweepSceneFile);
  if (!sceneText) return Error{"'" + dir + "' has no " + kSweepSceneFile};
  auto base = parseScene(*sceneText, dir + "/" + kSweepSceneFile);
  if (!base) return base.error();
  auto jobs = expandSweep(*spec, *base);
  if (!jobs) return jobs.error();
  // The ids are recomputed from the spec: they must be the ones the directory was made with.
  auto stored = readFile(dir + "/" + kSweepJobsFile);
  if (!stored || *stored != sweepJobsCsv(*spec, *jobs))
    return Error{"'" + dir + "/" + kSweepJobsFile +
                 "' does not match its sweep.toml (written by another rubble version?)"};
  return SweepDir{dir, *spec, *base, *jobs};
}

JobState readJobState(const SweepDir& sweep, std::size_t k) {
  auto text = readFile(sweep.stateFile(k));
  if (!text) return {};
  std::string line = text->substr(0, text->find('\n'));
  const std::string word = line.substr(0, line.find(' '));
  const std::string detail =
      line.find(' ') == std::string::npos ? "" : line.substr(line.find(' ') + 1);
  for (JobStatus s :
       {JobStatus::Running, JobStatus::Done, JobStatus::Failed, JobStatus::Interrupted})
    if (word == jobStatusName(s)) return {s, detail};
  return {JobStatus::Pending, ""};
}

Status writeJobState(const SweepDir& sweep, std::size_t k, const JobState& state) {
  return writeFileAtomic(sweep.stateFile(k), std::string(jobStatusName(state.status)) +
                                                 (state.detail.empty() ? "" : " " + state.detail) +
                                                 "\n");
}

Result<std::string> sweepResultsCsv(const SweepDir& sweep) {
  std::string out = "job,id,backend,seed";
  for (const SweepParameter& p : sweep.spec.parameters) out += "," + p.key;
  out +=
      ",quakes,psi_final,fit_status,psi_inf,psi_inf_error,tau,tau_error,d_small,d_large,"
      "alpha_s\n";
  for (const SweepJob& j : sweep.jobs) {
    if (readJobState(sweep, j.index).status != JobStatus::Done) continue;
    const std::string series = sweep.runDir(j.index) + "/series.csv";
    auto text = readFile(series);
    if (!text) return Error{"job " + std::to_string(j.index) + " is done but has no " + series};
    auto rows = parseSeriesCsv(*text, series);
    if (!rows) return rows.error();
    if (rows->empty()) return Error{series + ": no rows"};
    const RunAnalysis a = analyzeSeries(*rows);
    out += std::to_string(j.index) + "," + j.id + "," + j.backend + "," + std::to_string(j.seed);
    for (const auto& [k, v] : j.point) out += "," + v;
    const ExponentialFit& fit = shownFit(a);  // the one fit policy (sim/analysis/run_analysis.h)
    out += "," + std::to_string(rows->back().quake) + "," + num(rows->back().bigPsi) + "," +
           fit.status;
    if (fit.ok())
      out += "," + num(fit.psiInf) + "," + num(fit.psiInfError) + "," + num(fit.tau) + "," +
             num(fit.tauError);
    else
      out += ",,,,";  // undetermined: no value rather than a number the data do not support
    out += "," + num(a.mobility.dSmall) + "," + num(a.mobility.dLarge) + "," + num(a.alphaS) + "\n";
  }
  return out;
}

}  // namespace rubble::sim
