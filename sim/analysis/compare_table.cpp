#include "sim/analysis/compare_table.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "sim/analysis/segregation_fit.h"

namespace rubble::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Rows of quakes 1..N (the collapse row 0 is left out of per-quake averages); all rows if the
// run has no quake yet.
std::vector<const SeriesRow*> quakeRows(const CompareRun& run) {
  std::vector<const SeriesRow*> rows;
  for (const auto& r : run.series)
    if (r.quake >= 1) rows.push_back(&r);
  if (rows.empty())
    for (const auto& r : run.series) rows.push_back(&r);
  return rows;
}

double meanOf(const CompareRun& run, double (*get)(const SeriesRow&)) {
  const auto rows = quakeRows(run);
  if (rows.empty()) return kNaN;
  double s = 0.0;
  for (const auto* r : rows) s += get(*r);
  return s / static_cast<double>(rows.size());
}

double maxOf(const CompareRun& run, double (*get)(const SeriesRow&)) {
  const auto rows = quakeRows(run);
  if (rows.empty()) return kNaN;
  double m = -std::numeric_limits<double>::infinity();
  for (const auto* r : rows) m = std::max(m, get(*r));
  return m;
}

const CompareRun* findRun(const std::vector<CompareRun>& runs, const std::string& backend,
                          std::uint64_t seed) {
  for (const auto& r : runs)
    if (r.backend == backend && r.seed == seed) return &r;
  return nullptr;
}

struct MetricDef {
  std::string key, label, unit;
  std::function<double(const CompareRun&)> value;
};

std::vector<MetricDef> metricDefs(std::int64_t quakes, const std::vector<std::int64_t>& at) {
  std::vector<MetricDef> d;
  for (std::int64_t q : at)
    d.push_back({"psi_at_" + std::to_string(q), "Ψ at quake " + std::to_string(q), "",
                 [q](const CompareRun& r) { return psiAt(r, q); }});
  d.push_back({"psi_gain", "Ψ(N) − Ψ(0): segregation gained after the collapse", "",
               [quakes](const CompareRun& r) { return psiAt(r, quakes) - psiAt(r, 0); }});
  const std::int64_t first = std::max<std::int64_t>(1, quakes - 9);
  d.push_back({"psi_last10",
               "Ψ, mean of quakes " + std::to_string(first) + "–" + std::to_string(quakes), "",
               [first](const CompareRun& r) {
                 double s = 0.0;
                 int n = 0;
                 for (const auto& row : r.series)
                   if (row.quake >= first) s += row.bigPsi, ++n;
                 return n ? s / n : kNaN;
               }});
  // The fit every output shows (shownFit): free Ψ0 wherever the collapsed pile is not at Ψ = 0.
  d.push_back({"psi_inf",
               "Ψ∞ of the fit shown (free Ψ0 where Ψ0 ≠ 0; — where the series does not determine "
               "it)",
               "", [](const CompareRun& r) {
                 const ExponentialFit& f = shownFit(r.analysis);
                 return f.ok() ? f.psiInf : kNaN;
               }});
  d.push_back({"tau", "τ of that fit (— where not resolved)", "quakes", [](const CompareRun& r) {
                 const ExponentialFit& f = shownFit(r.analysis);
                 return f.ok() ? f.tau : kNaN;
               }});
  // A rise that the series shows without its end still bounds τ from below: τ ≳ this.
  d.push_back({"tau_lower_bound", "τ at least (95 % profile likelihood; also where not resolved)",
               "quakes", [](const CompareRun& r) {
                 const ExponentialFit& f = shownFit(r.analysis);
                 return f.ok() || f.unresolved() ? f.tauLow : kNaN;
               }});
  d.push_back(
      {"seconds_per_quake", "wall time per quake (one core shared)", "s", [](const CompareRun& r) {
         return r.periodsTimed > 0 ? r.wallSeconds / static_cast<double>(r.periodsTimed) : kNaN;
       }});
  d.push_back({"us_per_step", "wall time per step", "µs", [](const CompareRun& r) {
                 return r.steps > 0 ? 1e6 * r.wallSeconds / static_cast<double>(r.steps) : kNaN;
               }});
  d.push_back({"contacts", "touching contacts at period end (mean over quakes)", "",
               [](const CompareRun& r) {
                 return meanOf(r, [](const SeriesRow& x) { return double(x.contacts); });
               }});
  d.push_back({"coordination", "coordination 2 contacts / n (mean over quakes)", "",
               [](const CompareRun& r) {
                 return meanOf(r, [](const SeriesRow& x) { return x.coordination; });
               }});
  d.push_back({"max_overlap", "largest overlap / smaller radius (max over quakes)", "",
               [](const CompareRun& r) {
                 return maxOf(r, [](const SeriesRow& x) { return x.maxOverlap; });
               }});
  d.push_back({"period_max_overlap", "largest overlap / smaller radius (mean over quakes)", "",
               [](const CompareRun& r) {
                 return meanOf(r, [](const SeriesRow& x) { return x.maxOverlap; });
               }});
  d.push_back({"kinetic_at_period_end", "kinetic energy at period end (mean over quakes)", "J",
               [](const CompareRun& r) {
                 return meanOf(r, [](const SeriesRow& x) { return x.kinetic; });
               }});
  d.push_back(
      {"kinetic_final", "kinetic energy at the last period end", "J",
       [](const CompareRun& r) { return r.series.empty() ? kNaN : r.series.back().kinetic; }});
  d.push_back(
      {"alpha_s", "α_S, sliding contact-steps (mean over quakes)", "", [](const CompareRun& r) {
         return meanOf(r, [](const SeriesRow& x) { return x.slidingFraction; });
       }});
  d.push_back({"alpha_s_rest", "α_S at period end (mean over quakes)", "", [](const CompareRun& r) {
                 return meanOf(r, [](const SeriesRow& x) { return x.restSliding; });
               }});
  d.push_back(
      {"d_all", "mean displacement per quake d̄ (mean over quakes)", "m",
       [](const CompareRun& r) { return meanOf(r, [](const SeriesRow& x) { return x.dAll; }); }});
  d.push_back({"com_offset_max", "centre-of-mass offset from O (max over quakes)", "m",
               [](const CompareRun& r) {
                 return maxOf(r, [](const SeriesRow& x) { return x.comOffset; });
               }});
  return d;
}

}  // namespace

double psiAt(const CompareRun& run, std::int64_t quake) {
  for (const auto& r : run.series)
    if (r.quake == quake) return r.bigPsi;
  return kNaN;
}

CompareTable buildCompareTable(const std::vector<CompareRun>& runs,
                               const std::vector<std::string>& backends,
                               const std::vector<std::uint64_t>& seeds, std::int64_t quakes,
                               const std::vector<std::int64_t>& atQuakes) {
  CompareTable t;
  t.backends = backends;
  t.seeds = seeds;
  t.quakes = quakes;
  for (const MetricDef& def : metricDefs(quakes, atQuakes)) {
    CompareMetric m{def.key, def.label, def.unit, {}};
    for (const std::string& b : backends) {
      std::vector<double> v;
      for (std::uint64_t seed : seeds) {
        const CompareRun* r = findRun(runs, b, seed);
        v.push_back(r ? def.value(*r) : kNaN);
      }
      m.perBackend.push_back(seedStats(v));
    }
    t.metrics.push_back(std::move(m));
  }
  return t;
}

}  // namespace rubble::sim
