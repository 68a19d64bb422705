#include "sim/io/report_files.h"

#include <cmath>

#include "sim/io/json.h"
#include "sim/io/number_format.h"
#include "sim/io/scene_io.h"

namespace rubble::sim {
namespace {

double strength(const RunRecord& r) { return r.scene.quake.duration * std::sqrt(r.scene.field.g); }

std::string fmt(double v, const char* f = "%.3g") { return formatNumber(v, f); }

// The departures a run's scene turns on, "—" for the paper's law (its "departure." prefix left
// out: the column says it).
std::string departureCell(const SceneDef& scene) {
  std::string cell;
  for (const std::string& d : sceneDepartures(scene))
    cell += (cell.empty() ? "" : ", ") + d.substr(std::string("departure.").size());
  return cell.empty() ? "—" : cell;
}

}  // namespace

std::string reportMarkdown(const std::vector<RunRecord>& runs,
                           const std::vector<std::string>& figures) {
  std::string md =
      "# rubble report\n\n| run | μ | T_S [s] | g | T_S√g | J* | quakes | fit | Ψ∞ | τ | d̄ | d̄_s | "
      "d̄_l | α_S | lobes (last) | departure |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RunRecord& r : runs) {
    const ExponentialFit& f = shownFit(r.analysis);
    const Mobility& m = r.analysis.mobility;
    const double js = r.scene.grains.inertiaScale;
    md += "| " + r.label + " | " + fmt(r.scene.contact.mu) + " | " + fmt(r.scene.quake.duration) +
          " | " + fmt(r.scene.field.g) + " | " + fmt(strength(r)) + " | " +
          (std::isinf(js) ? std::string("∞") : fmt(js)) + " | " +
          std::to_string(r.series.back().quake) + " | " +
          (f.ok() ? (f.withOffset ? "ok (Ψ0 free)" : "ok") : f.status) + " | " +
          (f.ok()           ? fmt(f.psiInf) + " ± " + fmt(f.psiInfError, "%.2g")
           : f.unresolved() ? "not determined"
                            : "—") +
          " | " +
          (f.ok()           ? fmt(f.tau) + " ± " + fmt(f.tauError, "%.2g")
           : f.unresolved() ? "≳ " + fmt(f.tauLow, "%.0f")
                            : "—") +
          " | " + fmt(m.dAll) + " | " + fmt(m.dSmall) + " | " + fmt(m.dLarge) + " | " +
          fmt(r.analysis.alphaS) + " | " + std::to_string(r.analysis.finalLobes) + " | " +
          departureCell(r.scene) + " |\n";
  }
  md +=
      "\nFits: the paper's Ψ∞ (1 − e^{−n/τ}); \"ok (Ψ0 free)\" where the form with a free "
      "starting value is shown (sim/analysis/run_analysis.h, shownFit). \"unresolved\": the "
      "series shows a rise but not its end (it spans less than 3 τ, or τ has no upper bound, "
      "or Ψ∞ lies outside [Ψ0, 1]), so only a lower bound on τ (95 % profile likelihood) is "
      "given and Ψ∞ is not determined (docs/OBSERVABLES.md). Mobility d̄ over the first τ quakes "
      "(all quakes if the run is shorter). Departure: the departures from the paper's model the "
      "run's scene turns on (docs/FLYWHEELS.md), \"—\" for the paper's law. Figures:";
  for (const std::string& name : figures) md += " [" + name + "](" + name + ")";
  return md + "\n";
}

std::string reportJson(const std::vector<RunRecord>& runs) {
  Json list = Json::array();
  for (const RunRecord& r : runs) {
    const ExponentialFit& f = shownFit(r.analysis);
    const Mobility& m = r.analysis.mobility;
    Json j = {{"run", r.dir},
              {"label", r.label},
              {"mu", r.scene.contact.mu},
              {"ts", r.scene.quake.duration},
              {"g", r.scene.field.g},
              {"ts_sqrt_g", strength(r)},
              {"inertia_scale", finiteOrNull(r.scene.grains.inertiaScale)},
              {"quakes", r.series.back().quake},
              {"fit_status", f.status},
              {"fit_with_offset", f.withOffset}};
    j["fit_shown_as"] = describeFit(f);
    if (f.ok()) {
      j["psi_inf"] = f.psiInf;
      j["psi_inf_error"] = f.psiInfError;
      j["tau"] = f.tau;
      j["tau_error"] = f.tauError;
    }
    if (f.ok() || f.unresolved()) j["tau_lower_bound"] = f.tauLow;
    j["d_all"] = m.dAll;
    j["d_small"] = m.dSmall;
    j["d_large"] = m.dLarge;
    j["alpha_s"] = r.analysis.alphaS;
    j["final_lobes"] = r.analysis.finalLobes;
    j["departures"] = sceneDepartures(r.scene);
    list.push_back(j);
  }
  Json doc = {{"format", "rubble-report"}, {"format_version", 1}, {"runs", list}};
  return dumpJson(doc);
}

}  // namespace rubble::sim
