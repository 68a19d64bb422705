#include "sim/io/point_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <map>

#include "sim/io/json.h"
#include "sim/io/number_format.h"
#include "sim/io/scene_io.h"
#include "sim/io/scene_params.h"

namespace rubble::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// (key, value text) of every key that says what a run is, the seed and the name left out.
std::vector<std::pair<std::string, std::string>> keyValues(const SceneDef& scene) {
  SceneDef copy = scene;
  std::vector<std::pair<std::string, std::string>> out;
  for (const Param& p : sceneParams()) {
    const std::string key = p.key;
    if (key == "init.seed" || key == "name") continue;
    out.emplace_back(key, formatParamValue(p, copy));
  }
  return out;
}

std::string cell(const SeedStats& s, const char* f = "%.3g") {
  if (s.n == 0) return "undetermined";
  std::string out = formatNumber(s.mean, f);
  if (s.n > 1) out += " ± " + formatNumber(s.standardError(), "%.2g");
  return out + " (" + std::to_string(s.n) + ")";
}

Json statsJson(const SeedStats& s) {
  Json j = Json::object();
  j["n"] = s.n;
  j["mean"] = finiteOrNull(s.n ? s.mean : kNaN);
  j["standard_error"] = finiteOrNull(s.n > 1 ? s.standardError() : kNaN);
  Json values = Json::array();
  for (double v : s.values) values.push_back(finiteOrNull(v));
  j["per_seed"] = values;
  return j;
}

}  // namespace

std::string pointKey(const SceneDef& scene) {
  std::string key;
  for (const auto& [k, v] : keyValues(scene)) key += k + "=" + v + ";";
  return key;
}

std::string pointLabel(const PointStats& point, const std::vector<std::string>& leaveOut,
                       LabelNumbers numbers, const std::map<std::string, std::string>& names) {
  std::string label;
  for (const auto& [key, value] : point.varying) {
    if (std::find(leaveOut.begin(), leaveOut.end(), key) != leaveOut.end()) continue;
    const auto name = names.find(key);
    label += (label.empty() ? "" : ", ") + (name == names.end() ? key : name->second) + " = " +
             (numbers == LabelNumbers::Readable ? readableValue(value) : value);
  }
  return label;
}

std::string readableValue(const std::string& sceneText) {
  const char* begin = sceneText.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (sceneText.empty() || end != begin + sceneText.size() || std::isnan(v)) return sceneText;
  const std::string minus = v < 0 ? "−" : "";
  const double a = std::abs(v);
  if (std::isinf(a)) return minus + "∞";
  if (a == 0.0) return "0";
  // "10" and the exponent in superscript digits (U+2070 ...; ¹ ² ³ sit in Latin-1)
  auto powerOfTen = [](int e) {
    static const char* const kDigits[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string digits = std::to_string(std::abs(e)), out = e < 0 ? "10⁻" : "10";
    for (char c : digits) out += kDigits[c - '0'];
    return out;
  };
  int e = static_cast<int>(std::floor(std::log10(a)));
  double mantissa = a / std::pow(10.0, e);
  if (mantissa >= 9.9995) {  // log10 rounded down a power of ten (or "%.4g" would round up)
    ++e;
    mantissa /= 10.0;
  }
  if (std::abs(mantissa - 1.0) < 1e-9 && std::abs(e) >= 3) return minus + powerOfTen(e);
  if (e >= 4 || e < -3) return minus + formatNumber(mantissa, "%.3g") + "×" + powerOfTen(e);
  return minus + formatNumber(a, "%.4g");
}

std::vector<PointStats> groupByPoint(const std::vector<RunRecord>& runs) {
  std::vector<PointStats> points;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<const RunRecord*>> members;
  for (const RunRecord& r : runs) {
    const std::string key = pointKey(r.scene);
    auto [it, fresh] = index.emplace(key, points.size());
    if (fresh) {
      points.push_back({});
      points.back().scene = r.scene;
      members.emplace_back();
    }
    members[it->second].push_back(&r);
  }
  // The label names the keys whose values differ between points.
  std::vector<std::pair<std::string, std::string>> first =
      points.empty() ? decltype(first){} : keyValues(points.front().scene);
  std::vector<bool> varies(first.size(), false);
  for (const PointStats& p : points) {
    const auto kv = keyValues(p.scene);
    for (std::size_t k = 0; k < kv.size(); ++k)
      varies[k] = varies[k] || kv[k].second != first[k].second;
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    PointStats& p = points[i];
    const auto kv = keyValues(p.scene);
    for (std::size_t k = 0; k < kv.size(); ++k)
      if (varies[k]) {
        const std::string& key = kv[k].first;
        p.varying.emplace_back(key.substr(key.rfind('.') + 1), kv[k].second);
      }
    p.label = pointLabel(p);
    if (p.label.empty()) p.label = "all runs";
    std::vector<double> psiInf, tau, ds, dl, as;
    for (const RunRecord* r : members[i]) {
      p.runs.push_back(r->dir);
      p.seeds.push_back(r->scene.init.seed);
      const ExponentialFit& f = shownFit(r->analysis);
      psiInf.push_back(f.ok() ? f.psiInf : kNaN);
      tau.push_back(f.ok() ? f.tau : kNaN);
      ds.push_back(r->analysis.mobility.dSmall);
      dl.push_back(r->analysis.mobility.dLarge);
      as.push_back(r->analysis.alphaS);
    }
    for (double v : psiInf) p.fitsDetermined += std::isfinite(v);
    if (p.fitsDetermined < static_cast<int>(psiInf.size())) {  // some seed undetermined
      psiInf.assign(psiInf.size(), kNaN);
      tau.assign(tau.size(), kNaN);
    }
    p.psiInf = seedStats(psiInf);
    p.tau = seedStats(tau);
    p.dSmall = seedStats(ds);
    p.dLarge = seedStats(dl);
    p.alphaS = seedStats(as);
  }
  return points;
}

std::string pointTableMarkdown(const std::vector<PointStats>& points) {
  std::string md =
      "| point | seeds | Ψ∞ | τ [quakes] | d̄_s [m] | d̄_l [m] | α_S |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const PointStats& p : points) {
    // A point with some seeds determined says how many: "undetermined (1 of 3 seeds)".
    auto fitCell = [&](const SeedStats& s) {
      if (s.n == 0 && p.fitsDetermined > 0)
        return "undetermined (" + std::to_string(p.fitsDetermined) + " of " +
               std::to_string(p.seeds.size()) + " seeds)";
      return cell(s);
    };
    md += "| " + p.label + " | " + std::to_string(p.seeds.size()) + " | " + fitCell(p.psiInf) +
          " | " + fitCell(p.tau) + " | " + cell(p.dSmall) + " | " + cell(p.dLarge) + " | " +
          cell(p.alphaS) + " |\n";
  }
  md +=
      "\nmean ± standard error over the seeds (n = seeds with a value). Ψ∞ and τ come from the "
      "fit each run shows, and only when every seed's fit is determined: a point where some seed's "
      "data cannot support one (too short, no trend) is undetermined, with the count of the seeds "
      "that do (their mean alone would favour the seeds that plateaued early). Mobility and α_S "
      "over the first τ quakes (all quakes when the run is shorter or τ is unknown).\n";
  return md;
}

std::string pointTableCsv(const std::vector<PointStats>& points) {
  std::string out = "point,seeds";
  for (const char* q : {"psi_inf", "tau", "d_small", "d_large", "alpha_s"})
    out += std::string(",") + q + "_n," + q + "_mean," + q + "_se";
  out += "\n";
  for (const PointStats& p : points) {
    out += "\"" + p.label + "\"," + std::to_string(p.seeds.size());
    for (const SeedStats* s : {&p.psiInf, &p.tau, &p.dSmall, &p.dLarge, &p.alphaS}) {
      out += "," + std::to_string(s->n) + ",";
      out += s->n ? formatNumber(s->mean, "%.10g") : "";
      out += ",";
      out += s->n > 1 ? formatNumber(s->standardError(), "%.10g") : "";
    }
    out += "\n";
  }
  return out;
}

std::string pointTableJson(const std::vector<PointStats>& points) {
  Json doc = Json::object();
  doc["format"] = "rubble-points";
  doc["format_version"] = 1;
  Json list = Json::array();
  for (const PointStats& p : points) {
    Json j = Json::object();
    j["point"] = p.label;
    j["runs"] = p.runs;
    j["seeds"] = p.seeds;
    j["fits_determined"] = p.fitsDetermined;
    j["psi_inf"] = statsJson(p.psiInf);
    j["tau"] = statsJson(p.tau);
    j["d_small"] = statsJson(p.dSmall);
    j["d_large"] = statsJson(p.dLarge);
    j["alpha_s"] = statsJson(p.alphaS);
    list.push_back(j);
  }
  doc["points"] = list;
  return dumpJson(doc);
}

}  // namespace rubble::sim
