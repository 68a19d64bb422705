#include "sim/io/summary.h"

#include <algorithm>
#include <cmath>

#include "sim/analysis/run_analysis.h"
#include "sim/io/atomic_file.h"
#include "sim/io/run_directory.h"
#include "sim/io/series_csv.h"
#include "sim/observables.h"
#include "sim/world.h"

namespace rubble::sim {
namespace {

Json fitJson(const ExponentialFit& f) {
  Json j;
  j["model"] = f.withOffset ? "Psi(n) = Psi_0 + (Psi_inf - Psi_0) (1 - exp(-n / tau))"
                            : "Psi(n) = Psi_inf (1 - exp(-n / tau))";
  j["status"] = f.status;
  if (!f.reason.empty()) j["reason"] = f.reason;
  j["points"] = f.points;
  j["shown_as"] = describeFit(f);
  if (f.effectivePoints > 0.0 && f.status != "not-converged") {  // computed at the best fit
    // How much the residuals weigh (docs/OBSERVABLES.md eq. F1).
    j["residual_correlation"] = f.residualCorrelation;
    j["effective_points"] = f.effectivePoints;
    j["rise_ratio"] = finiteOrNull(f.riseRatio);  // eq. F3
  }
  if (f.ok() || f.unresolved()) {
    // The 95 % profile-likelihood interval of τ; null for an open upper end.
    j["tau_lower_bound"] = f.tauLow;
    j["tau_upper_bound"] = finiteOrNull(f.tauHigh);
  }
  if (f.ok()) {
    j["psi_inf"] = f.psiInf;
    j["psi_inf_error"] = f.psiInfError;
    j["tau"] = f.tau;
    j["tau_error"] = f.tauError;
    if (f.withOffset) {
      j["psi_0"] = f.psi0;
      j["psi_0_error"] = f.psi0Error;
    }
    j["correlation"] = f.correlation;
    j["rms_residual"] = f.rmsResidual;
    j["r_squared"] = f.rSquared;
  }
  return j;
}

Json analysisJson(const RunAnalysis& a) {
  Json j;
  j["psi_fit"] = fitJson(a.fit);
  j["psi_fit_offset"] = fitJson(a.offsetFit);
  j["shown_fit"] = shownFit(a).withOffset ? "psi_fit_offset" : "psi_fit";
  j["mobility"] = {{"d_all", a.mobility.dAll},
                   {"d_small", a.mobility.dSmall},
                   {"d_large", a.mobility.dLarge},
                   {"d_large_minus_small", a.mobility.dLarge - a.mobility.dSmall},
                   {"quakes", a.mobility.quakes},
                   {"covers_tau", a.mobility.coversTau}};
  j["alpha_s"] = a.alphaS;
  j["alpha_s_rest"] = a.alphaSRest;
  j["coordination"] = a.coordination;
  j["final_lobes"] = a.finalLobes;
  j["mean_lobes_last_quarter"] = a.meanLobes;
  return j;
}

}  // namespace

Json summaryJson(const World& w, const std::vector<SeriesRow>& series, const RunTiming& timing,
                 const std::string& status, const std::string& failure) {
  const SceneDef& s = w.scene();
  Json j;
  j["format"] = "rubble-summary";
  j["format_version"] = 1;
  j["rubble_version"] = RUBBLE_VERSION;
  j["status"] = status;
  if (!failure.empty()) j["failure"] = failure;
  j["scene"] = s.name;
  j["backend"] = s.backend;
  j["parameters"] = {{"n_large", s.grains.nLarge},
                     {"n_small", s.grains.nSmall},
                     {"mu", s.contact.mu},
                     {"kn", s.contact.kn},
                     {"gamma", s.contact.gamma},
                     {"kt", s.kt()},
                     {"g", s.field.g},
                     {"inertia_scale", finiteOrNull(s.grains.inertiaScale)},
                     {"inertia_frozen", std::isinf(s.grains.inertiaScale)},
                     {"quake_period", s.quake.period},
                     {"quake_duration", s.quake.duration},
                     {"ts_sqrt_g", s.quake.duration * std::sqrt(s.field.g)},
                     {"seed", s.init.seed},
                     {"attractive_dashpot", s.contact.attractiveDashpot},
                     {"rest_detect", s.rest.detect}};
  j["r_ast"] = w.rAst();
  j["r_ast_rule"] = w.rAstRule();
  j["large_area_fraction"] = largeAreaFraction(w.model());
  j["psi_max"] = psiMax(largeAreaFraction(w.model()));
  j["dt"] = w.dt();
  j["steps_per_period"] = w.stepsPerPeriod();
  j["quakes_done"] = series.empty() ? std::int64_t{0} : series.back().quake;
  j["steps_total"] = w.stepsTaken();
  j["timing"] = {{"wall_seconds", timing.wallSeconds},
                 {"steps", timing.steps},
                 {"us_per_step", timing.usPerStep()},
                 {"note", "this invocation only (a resumed run reports its own part)"}};
  if (!series.empty()) {
    const SeriesRow& last = series.back();
    j["final"] = {{"Psi", last.bigPsi},           {"psi", last.psi},
                  {"kinetic", last.kinetic},      {"contacts", last.contacts},
                  {"com_offset", last.comOffset}, {"com_kinetic", last.comKinetic}};
    double maxOffset = 0, maxComKe = 0, maxOverlap = 0;
    for (const auto& r : series) {
      maxOffset = std::max(maxOffset, r.comOffset);
      maxComKe = std::max(maxComKe, r.comKinetic);
      maxOverlap = std::max(maxOverlap, r.maxOverlap);
    }
    j["analysis"] = analysisJson(analyzeSeries(series));
    j["health"] = {
        {"max_com_offset", maxOffset}, {"max_com_kinetic", maxComKe}, {"max_overlap", maxOverlap}};
  }
  return j;
}

Result<RunSummary> readSummary(const std::string& path) {
  auto j = readJsonFile(path);
  if (!j) return j.error();
  // Typed look-ups that never throw: a key of the wrong type reads as missing.
  auto text = [](const Json& o, const char* key) {
    return o.contains(key) && o[key].is_string() ? o[key].get<std::string>() : std::string();
  };
  auto number = [](const Json& o, const char* key) {
    return o.contains(key) && o[key].is_number() ? o[key].get<double>() : 0.0;
  };
  if (!j->is_object() || text(*j, "format") != "rubble-summary")
    return Error{path + ": not a rubble summary"};
  RunSummary s;
  s.status = text(*j, "status");
  s.failure = text(*j, "failure");
  s.quakesDone = static_cast<std::int64_t>(number(*j, "quakes_done"));
  if (j->contains("timing") && (*j)["timing"].is_object()) {
    s.timing.wallSeconds = number((*j)["timing"], "wall_seconds");
    s.timing.steps = static_cast<std::int64_t>(number((*j)["timing"], "steps"));
  }
  return s;
}

Status refitSummary(const std::string& runDir) {
  const RunFiles dir{runDir};
  auto j = readJsonFile(dir.summary());
  if (!j) return j.error();
  if (!j->is_object() || !j->contains("format") || (*j)["format"] != "rubble-summary")
    return Error{dir.summary() + ": not a rubble summary"};
  auto text = readFile(dir.series());
  if (!text) return text.error();
  auto series = parseSeriesCsv(*text, dir.series());
  if (!series) return series.error();
  if (series->empty()) return Error{dir.series() + ": no rows to analyse"};
  (*j)["analysis"] = analysisJson(analyzeSeries(*series));
  (*j)["analysis_by"] = {{"rubble_version", RUBBLE_VERSION},
                         {"note", "analysis recomputed from series.csv by rubble refit; the other "
                                  "keys are the run's own"}};
  return writeFileAtomic(dir.summary(), dumpJson(*j));
}

}  // namespace rubble::sim
