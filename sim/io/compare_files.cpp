#include "sim/io/compare_files.h"

#include <cmath>
#include <cstdio>

#include "sim/io/json.h"
#include "sim/io/number_format.h"

namespace rubble::sim {
namespace {

// "mean ± sd" over the seeds; the mean alone for one seed; a dash for none.
std::string pm(const SeedStats& s) {
  if (s.n == 0) return "—";
  if (s.n == 1) return formatNumber(s.mean);
  return formatNumber(s.mean) + " ± " + formatNumber(s.sd, "%.2g");
}

}  // namespace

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
      md += " " +
            (d.n >= 2 ? formatNumber(d.delta) + " ± " + formatNumber(d.sd, "%.2g")
                      : formatNumber(d.delta)) +
            " | " + formatNumber(d.z, "%.1f") + " |";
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
  Json j;
  j["format"] = "rubble-compare";
  j["format_version"] = 1;
  j["scene"] = c.scene;
  j["scene_source"] = c.sceneSource;
  j["command"] = c.command;
  j["quakes"] = t.quakes;
  j["reference_backend"] = t.backends.front();
  j["backends"] = t.backends;
  j["seeds"] = t.seeds;
  j["initial_grain_hashes"] = c.initialHashes;
  Json metrics = Json::object();
  for (const CompareMetric& m : t.metrics) {
    Json entry;
    entry["label"] = m.label;
    entry["unit"] = m.unit;
    for (std::size_t k = 0; k < t.backends.size(); ++k) {
      const SeedStats& s = m.perBackend[k];
      Json perSeed = Json::array();
      for (double v : s.values) perSeed.push_back(finiteOrNull(v));
      entry[t.backends[k]] = {{"mean", finiteOrNull(s.mean)},
                              {"sd", finiteOrNull(s.sd)},
                              {"min", finiteOrNull(s.min)},
                              {"max", finiteOrNull(s.max)},
                              {"n", s.n},
                              {"per_seed", perSeed}};
    }
    Json differences = Json::object();
    for (std::size_t k = 1; k < t.backends.size(); ++k) {
      const Difference d = difference(m.perBackend.front(), m.perBackend[k]);
      differences[t.backends[k]] = {{"delta", finiteOrNull(d.delta)},
                                    {"sd", finiteOrNull(d.sd)},
                                    {"n", d.n},
                                    {"z", finiteOrNull(d.z)}};
    }
    entry["difference"] = differences;
    metrics[m.key] = entry;
  }
  j["metrics"] = metrics;
  Json list = Json::array();
  for (const CompareRun& r : runs) {
    Json run = {{"backend", r.backend},
                {"seed", r.seed},
                {"dir", r.dir},
                {"quakes_done", r.series.empty() ? std::int64_t{0} : r.series.back().quake},
                {"status", r.failure.empty() ? "ok" : "failed"}};
    if (!r.failure.empty()) run["failure"] = r.failure;
    run["wall_seconds"] = r.wallSeconds;
    run["periods_timed"] = r.periodsTimed;
    run["steps"] = r.steps;
    list.push_back(run);
  }
  j["runs"] = list;
  return dumpJson(j);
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

}  // namespace rubble::sim
