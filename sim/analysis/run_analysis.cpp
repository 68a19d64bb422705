#include "sim/analysis/run_analysis.h"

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
  if (!psi.empty()) a.psiStart = psi.front();
  if (psi.size() > 1) {
    // Successive differences (von Neumann): the scatter without the slow trend.
    double sum = 0.0;
    for (std::size_t i = 1; i < psi.size(); ++i) sum += (psi[i] - psi[i - 1]) * (psi[i] - psi[i - 1]);
    a.psiScatter = std::sqrt(sum / (2.0 * static_cast<double>(psi.size() - 1)));
  }
  // Mobility window: the first τ quakes (rows 1..ceil τ) of the shown fit, all rows when τ is
  // unknown or longer.
  const ExponentialFit& shown = shownFit(a);
  const int available = static_cast<int>(rows.size()) - 1;
  int window = available;
  if (shown.ok() && std::ceil(shown.tau) <= available) {
    window = std::max(1, static_cast<int>(std::ceil(shown.tau)));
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

const ExponentialFit& shownFit(const RunAnalysis& a) {
  const ExponentialFit& paper = a.fit;
  const ExponentialFit& offset = a.offsetFit;
  // The form is chosen first, by whether the data need a free Ψ0; its verdict (ok, or a rise
  // not resolved) is then shown as it is. Choosing by which form happens to be "ok" would
  // show the paper's form bent through 0 exactly where the offset form says the series has
  // not seen its plateau.
  auto rises = [](const ExponentialFit& f) { return f.ok() || f.unresolved(); };
  if (std::abs(a.psiStart) > 3.0 * a.psiScatter) return offset;
  if (rises(offset) && !rises(paper)) return offset;
  return paper;
}

}  // namespace rubble::sim
