#include "sim/run_analysis.h"

#include <algorithm>
#include <cmath>

namespace rubble::sim {

RunAnalysis analyzeSeries(const std::vector<SeriesRow>& rows) {
  RunAnalysis a;
  std::vector<double> n, psi;
  for (const SeriesRow& r : rows) {
    n.push_back(static_cast<double>(r.quake));
    psi.push_back(r.bigPsi);
  }
  a.fit = fitSaturatingExponential(n, psi);
  a.offsetFit = fitSaturatingExponential(n, psi, true);
  // Mobility window: the first τ quakes (rows 1..ceil τ), all rows when τ is unknown or longer.
  const int available = static_cast<int>(rows.size()) - 1;
  int window = available;
  if (a.fit.ok() && std::ceil(a.fit.tau) <= available) {
    window = std::max(1, static_cast<int>(std::ceil(a.fit.tau)));
    a.mobility.coversTau = true;
  }
  a.mobility.quakes = std::max(0, window);
  for (int i = 1; i <= window; ++i) {
    const SeriesRow& r = rows[static_cast<std::size_t>(i)];
    a.mobility.dAll += r.dAll;
    a.mobility.dSmall += r.dSmall;
    a.mobility.dLarge += r.dLarge;
    a.alphaS += r.slidingFraction;
    a.alphaSRest += r.restSliding;
    a.coordination += r.coordination;
  }
  if (window > 0) {
    const double w = window;
    a.mobility.dAll /= w;
    a.mobility.dSmall /= w;
    a.mobility.dLarge /= w;
    a.alphaS /= w;
    a.alphaSRest /= w;
    a.coordination /= w;
  }
  if (!rows.empty()) {
    a.finalLobes = static_cast<int>(rows.back().lobes);
    const std::size_t from = rows.size() - std::max<std::size_t>(1, rows.size() / 4);
    for (std::size_t i = from; i < rows.size(); ++i)
      a.meanLobes += static_cast<double>(rows[i].lobes);
    a.meanLobes /= static_cast<double>(rows.size() - from);
  }
  return a;
}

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
