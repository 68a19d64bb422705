#include "sim/io/analysis_json.h"

namespace rubble::sim {
namespace {

void writeFit(JsonWriter& j, const char* key, const ExponentialFit& f) {
  j.beginObject(key);
  j.value("model", f.withOffset ? "Psi(n) = Psi_0 + (Psi_inf - Psi_0) (1 - exp(-n / tau))"
                                : "Psi(n) = Psi_inf (1 - exp(-n / tau))");
  j.value("status", f.status);
  if (!f.reason.empty()) j.value("reason", f.reason);
  j.value("points", f.points);
  if (f.ok()) {
    j.value("psi_inf", f.psiInf).value("psi_inf_error", f.psiInfError);
    j.value("tau", f.tau).value("tau_error", f.tauError);
    if (f.withOffset) j.value("psi_0", f.psi0).value("psi_0_error", f.psi0Error);
    j.value("correlation", f.correlation);
    j.value("rms_residual", f.rmsResidual).value("r_squared", f.rSquared);
  }
  j.endObject();
}

}  // namespace

void writeAnalysis(JsonWriter& j, const RunAnalysis& a) {
  j.beginObject("analysis");
  writeFit(j, "psi_fit", a.fit);
  writeFit(j, "psi_fit_offset", a.offsetFit);
  j.beginObject("mobility");
  j.value("d_all", a.mobility.dAll).value("d_small", a.mobility.dSmall);
  j.value("d_large", a.mobility.dLarge)
      .value("d_large_minus_small", a.mobility.dLarge - a.mobility.dSmall);
  j.value("quakes", a.mobility.quakes).value("covers_tau", a.mobility.coversTau);
  j.endObject();
  j.value("alpha_s", a.alphaS).value("alpha_s_rest", a.alphaSRest);
  j.value("coordination", a.coordination);
  j.value("final_lobes", a.finalLobes).value("mean_lobes_last_quarter", a.meanLobes);
  j.endObject();
}

}  // namespace rubble::sim
