#include "app/compare_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "sim/io/json_writer.h"
#include "sim/analysis/segregation_fit.h"

namespace rubble::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double v, const char* spec = "%.4g") {
  if (!std::isfinite(v)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

// Rows of quakes 1..N (the collapse row 0 is left out of per-quake averages); all rows if the
// run has no quake yet.
std::vector<const sim::SeriesRow*> quakeRows(const CompareRun& run) {
  std::vector<const sim::SeriesRow*> rows;
  for (const auto& r : run.series)
    if (r.quake >= 1) rows.push_back(&r);
  if (rows.empty())
    for (const auto& r : run.series) rows.push_back(&r);
  return rows;
}

double meanOf(const CompareRun& run, double (*get)(const sim::SeriesRow&)) {
  const auto rows = quakeRows(run);
  if (rows.empty()) return kNaN;
  double s = 0.0;
  for (const auto* r : rows) s += get(*r);
  return s / static_cast<double>(rows.size());
}

double maxOf(const CompareRun& run, double (*get)(const sim::SeriesRow&)) {
  const auto rows = quakeRows(run);
  if (rows.empty()) return kNaN;
  double m = -std::numeric_limits<double>::infinity();
  for (const auto* r : rows) m = std::max(m, get(*r));
  return m;
}

double psiAt(const CompareRun& run, std::int64_t quake) {
  for (const auto& r : run.series)
    if (r.quake == quake) return r.bigPsi;
  return kNaN;
}

const CompareRun* findRun(const std::vector<CompareRun>& runs, const std::string& backend,
                          std::uint64_t seed) {
  for (const auto& r : runs)
    if (r.backend == backend && r.seed == seed) return &r;
  return nullptr;
}

// Ψ(n) = Ψ0 + (Ψ∞ - Ψ0)(1 - e^{-n/τ}) over all rows (sim/segregation_fit.h): the free Ψ0
// form for every run, since a collapsed pile's Ψ is not 0 and the backends must be fitted alike.
sim::ExponentialFit fitOf(const CompareRun& run) {
  std::vector<double> n, psi;
  for (const auto& r : run.series) {
    n.push_back(static_cast<double>(r.quake));
    psi.push_back(r.bigPsi);
  }
  return sim::fitSaturatingExponential(n, psi, true);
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
  d.push_back({"psi_inf", "Ψ∞ of the fit Ψ0 + (Ψ∞ − Ψ0)(1 − e^(−n/τ)) (— when no fit)", "",
               [](const CompareRun& r) {
                 const sim::ExponentialFit f = fitOf(r);
                 return f.ok() ? f.psiInf : kNaN;
               }});
  d.push_back({"tau", "τ of that fit", "quakes", [](const CompareRun& r) {
                 const sim::ExponentialFit f = fitOf(r);
                 return f.ok() ? f.tau : kNaN;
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
                 return meanOf(r, [](const sim::SeriesRow& x) { return double(x.contacts); });
               }});
  d.push_back({"coordination", "coordination 2 contacts / n (mean over quakes)", "",
               [](const CompareRun& r) {
                 return meanOf(r, [](const sim::SeriesRow& x) { return x.coordination; });
               }});
  d.push_back({"max_overlap", "largest overlap / smaller radius (max over quakes)", "",
               [](const CompareRun& r) {
                 return maxOf(r, [](const sim::SeriesRow& x) { return x.maxOverlap; });
               }});
  d.push_back({"period_max_overlap", "largest overlap / smaller radius (mean over quakes)", "",
               [](const CompareRun& r) {
                 return meanOf(r, [](const sim::SeriesRow& x) { return x.maxOverlap; });
               }});
  d.push_back({"kinetic_at_period_end", "kinetic energy at period end (mean over quakes)", "J",
               [](const CompareRun& r) {
                 return meanOf(r, [](const sim::SeriesRow& x) { return x.kinetic; });
               }});
  d.push_back(
      {"kinetic_final", "kinetic energy at the last period end", "J",
       [](const CompareRun& r) { return r.series.empty() ? kNaN : r.series.back().kinetic; }});
  d.push_back(
      {"alpha_s", "α_S, sliding contact-steps (mean over quakes)", "", [](const CompareRun& r) {
         return meanOf(r, [](const sim::SeriesRow& x) { return x.slidingFraction; });
       }});
  d.push_back({"alpha_s_rest", "α_S at period end (mean over quakes)", "", [](const CompareRun& r) {
                 return meanOf(r, [](const sim::SeriesRow& x) { return x.restSliding; });
               }});
  d.push_back(
      {"d_all", "mean displacement per quake d̄ (mean over quakes)", "m", [](const CompareRun& r) {
         return meanOf(r, [](const sim::SeriesRow& x) { return x.dAll; });
       }});
  d.push_back({"com_offset_max", "centre-of-mass offset from O (max over quakes)", "m",
               [](const CompareRun& r) {
                 return maxOf(r, [](const sim::SeriesRow& x) { return x.comOffset; });
               }});
  return d;
}

std::string pm(const SeedStats& s) {
  if (s.n == 0) return "—";
  if (s.n == 1) return fmt(s.mean);
  return fmt(s.mean) + " ± " + fmt(s.sd, "%.2g");
}

}  // namespace

SeedStats seedStats(const std::vector<double>& values) {
  SeedStats s;
  s.values = values;
  double sum = 0.0;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -std::numeric_limits<double>::infinity();
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    ++s.n;
    sum += v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  if (s.n == 0) {
    s.mean = s.min = s.max = kNaN;
    return s;
  }
  s.mean = sum / s.n;
  if (s.n > 1) {
    double ss = 0.0;
    for (double v : values)
      if (std::isfinite(v)) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / (s.n - 1));
  }
  return s;
}

Difference difference(const SeedStats& a, const SeedStats& b) {
  std::vector<double> d;
  for (std::size_t k = 0; k < a.values.size() && k < b.values.size(); ++k)
    if (std::isfinite(a.values[k]) && std::isfinite(b.values[k]))
      d.push_back(b.values[k] - a.values[k]);
  const SeedStats s = seedStats(d);
  Difference out;
  out.delta = s.mean;
  out.sd = s.sd;
  out.n = s.n;
  out.z = (s.n >= 2 && s.sd > 0.0) ? s.mean / (s.sd / std::sqrt(static_cast<double>(s.n))) : kNaN;
  return out;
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

std::string compareMarkdown(const CompareTable& t, const CompareContext& c,
                            const std::vector<CompareRun>& runs) {
  std::string md = "# Backend comparison: " + c.scene + "\n\n";
  md += "Scene `" + c.sceneSource + "`, " + std::to_string(t.quakes) + " quakes, seeds";
  for (std::uint64_t s : t.seeds) md += " " + std::to_string(s);
  md += "; every backend starts from the same initial grains of each seed.\n";
  md +=
      "Values are mean ± sample standard deviation over the seeds. Δ is paired by seed (the same "
      "initial grains): the mean ± sd over the seeds of (backend − `" +
      t.backends.front() + "`), and z = Δ / (sd/√n), the paired t statistic.\n\n";
  md += "Command: `" + c.command + "`\n\n| quantity |";
  for (const auto& b : t.backends) md += " " + b + " |";
  for (std::size_t k = 1; k < t.backends.size(); ++k)
    md += " Δ " + t.backends[k] + " − " + t.backends.front() + " (paired) | z |";
  md += "\n|---|";
  for (std::size_t k = 0; k < t.backends.size(); ++k) md += "---|";
  for (std::size_t k = 1; k < t.backends.size(); ++k) md += "---|---|";
  md += "\n";
  for (const CompareMetric& m : t.metrics) {
    md += "| " + m.label + (m.unit.empty() ? "" : " [" + m.unit + "]") + " |";
    for (const SeedStats& s : m.perBackend) md += " " + pm(s) + " |";
    for (std::size_t k = 1; k < m.perBackend.size(); ++k) {
      const Difference d = difference(m.perBackend.front(), m.perBackend[k]);
      md += " " + (d.n >= 2 ? fmt(d.delta) + " ± " + fmt(d.sd, "%.2g") : fmt(d.delta)) + " | " +
            fmt(d.z, "%.1f") + " |";
    }
    md += "\n";
  }
  md +=
      "\n## Runs\n\n| backend | seed | quakes done | status | directory |\n|---|---|---|---|---|\n";
  for (const CompareRun& r : runs) {
    const std::string done = r.series.empty() ? "0" : std::to_string(r.series.back().quake);
    md += "| " + r.backend + " | " + std::to_string(r.seed) + " | " + done + " | " +
          (r.failure.empty() ? "ok" : "failed: " + r.failure) + " | `" + r.dir + "` |\n";
  }
  md += "\nInitial grains (FNV-1a of radii, positions, angles) per seed:";
  for (std::size_t k = 0; k < c.initialHashes.size() && k < t.seeds.size(); ++k)
    md += " " + std::to_string(t.seeds[k]) + ": `" + c.initialHashes[k] + "`";
  md += ".\n";
  return md;
}

std::string compareJson(const CompareTable& t, const CompareContext& c,
                        const std::vector<CompareRun>& runs) {
  sim::JsonWriter j;
  j.beginObject();
  j.value("format", "rubble-compare").value("format_version", 1);
  j.value("scene", c.scene).value("scene_source", c.sceneSource).value("command", c.command);
  j.value("quakes", t.quakes);
  j.value("reference_backend", t.backends.front());
  j.beginArray("backends");
  for (const auto& b : t.backends) j.value({}, b);
  j.endArray();
  j.beginArray("seeds");
  for (std::uint64_t s : t.seeds) j.value({}, static_cast<std::int64_t>(s));
  j.endArray();
  j.beginArray("initial_grain_hashes");
  for (const auto& h : c.initialHashes) j.value({}, h);
  j.endArray();
  j.beginObject("metrics");
  for (const CompareMetric& m : t.metrics) {
    j.beginObject(m.key);
    j.value("label", m.label).value("unit", m.unit);
    for (std::size_t k = 0; k < t.backends.size(); ++k) {
      const SeedStats& s = m.perBackend[k];
      j.beginObject(t.backends[k]);
      j.value("mean", s.mean).value("sd", s.sd).value("min", s.min).value("max", s.max);
      j.value("n", s.n);
      j.beginArray("per_seed");
      for (double v : s.values) j.element(v);
      j.endArray();
      j.endObject();
    }
    j.beginObject("difference");
    for (std::size_t k = 1; k < t.backends.size(); ++k) {
      const Difference d = difference(m.perBackend.front(), m.perBackend[k]);
      j.beginObject(t.backends[k]).value("delta", d.delta).value("sd", d.sd).value("n", d.n);
      j.value("z", d.z).endObject();
    }
    j.endObject();
    j.endObject();
  }
  j.endObject();
  j.beginArray("runs");
  for (const CompareRun& r : runs) {
    j.beginObject();
    j.value("backend", r.backend).value("seed", static_cast<std::int64_t>(r.seed));
    j.value("dir", r.dir);
    j.value("quakes_done", r.series.empty() ? std::int64_t{0} : r.series.back().quake);
    j.value("status", r.failure.empty() ? "ok" : "failed");
    if (!r.failure.empty()) j.value("failure", r.failure);
    j.value("wall_seconds", r.wallSeconds).value("periods_timed", r.periodsTimed);
    j.value("steps", r.steps);
    j.endObject();
  }
  j.endArray();
  j.endObject();
  return j.str() + "\n";
}

std::string psiLongCsv(const std::vector<CompareRun>& runs) {
  std::string csv = "quake,backend,seed,Psi\n";
  char buf[96];
  for (const CompareRun& r : runs)
    for (const auto& row : r.series) {
      std::snprintf(buf, sizeof buf, ",%llu,%.17g\n", static_cast<unsigned long long>(r.seed),
                    row.bigPsi);
      csv += std::to_string(row.quake) + "," + r.backend + buf;
    }
  return csv;
}

std::string psiStatsCsv(const std::vector<CompareRun>& runs,
                        const std::vector<std::string>& backends, std::int64_t quakes) {
  std::string csv = "quake";
  for (const auto& b : backends) csv += "," + b + "_mean," + b + "_sd," + b + "_min," + b + "_max";
  csv += "\n";
  char buf[160];
  for (std::int64_t q = 0; q <= quakes; ++q) {
    csv += std::to_string(q);
    for (const auto& b : backends) {
      std::vector<double> v;
      for (const CompareRun& r : runs)
        if (r.backend == b) v.push_back(psiAt(r, q));
      const SeedStats s = seedStats(v);
      for (double x : {s.mean, s.sd, s.min, s.max}) {
        std::snprintf(buf, sizeof buf, "%.9g", x);
        csv += std::string(",") + (std::isfinite(x) ? buf : "");  // empty: no seed reached q
      }
    }
    csv += "\n";
  }
  return csv;
}

}  // namespace rubble::app
