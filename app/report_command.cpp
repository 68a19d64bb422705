// rubble report RUN... --out DIR: the paper's cross-run figures (Figs. 4-10) for runs that vary
// one parameter or a few, choosing the figures from the parameters that differ between runs,
// plus a markdown and JSON table of every run's analysis.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/run_data.h"
#include "render/plot/plot.h"
#include "sim/io/atomic_file.h"
#include "sim/io/json_writer.h"

namespace rubble::app {
namespace {

using render::plot::Figure;
using render::plot::Marker;
using render::plot::Panel;
using render::plot::Series;

const std::vector<OptionSpec> kReportOptions = {
    {"out", true, false, "output directory (default report)"},
    {"help", false, false, "show this help"},
};

double strength(const RunData& r) { return r.scene.quake.duration * std::sqrt(r.scene.field.g); }

std::string fmt(double v, const char* f = "%.3g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Groups runs by a key (e.g. μ) into one series per group, ordered by x.
template <class KeyFn, class XFn, class YFn>
std::vector<Series> grouped(const std::vector<const RunData*>& runs, const std::string& keyName,
                            KeyFn key, XFn x, YFn y, Marker marker) {
  std::map<double, Series> groups;
  for (const RunData* r : runs) {
    const double k = key(*r), xv = x(*r), yv = y(*r);
    if (!std::isfinite(xv) || !std::isfinite(yv)) continue;
    Series& s = groups[k];
    s.label = keyName.empty() ? "" : keyName + " = " + fmt(k);
    s.x.push_back(xv);
    s.y.push_back(yv);
    s.marker = marker;
  }
  std::vector<Series> out;
  int colour = 0;
  for (auto& [k, s] : groups) {
    std::vector<std::size_t> order(s.x.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return s.x[a] < s.x[b]; });
    Series sorted = s;
    for (std::size_t i = 0; i < order.size(); ++i) {
      sorted.x[i] = s.x[order[i]];
      sorted.y[i] = s.y[order[i]];
    }
    sorted.colour = colour++;
    out.push_back(sorted);
  }
  return out;
}

Panel panel(const std::string& title, const std::string& xl, const std::string& yl) {
  Panel p;
  p.title = title;
  p.xLabel = xl;
  p.yLabel = yl;
  return p;
}

std::size_t distinct(const std::vector<RunData>& runs, double (*get)(const RunData&)) {
  std::set<double> v;
  for (const RunData& r : runs) v.insert(get(r));
  return v.size();
}

}  // namespace

int reportCommand(const std::vector<std::string>& argv) {
  Args parsed;
  if (auto exit = parseCommand("report", kReportOptions, argv,
                               "usage: rubble report RUN [RUN ...] [--out DIR]\n", parsed))
    return *exit;
  const Args* args = &parsed;
  if (args->positional.empty()) {
    std::fprintf(stderr, "rubble report: expected at least one RUN directory (see --help)\n");
    return kExitUsage;
  }
  auto loaded = loadRuns(args->positional);
  if (!loaded) {
    std::fprintf(stderr, "rubble report: %s\n", loaded.error().message.c_str());
    return kExitUsage;
  }
  const std::vector<RunData>& runs = *loaded;
  const std::string out = args->get("out", "report");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "rubble report: cannot create '%s': %s\n", out.c_str(),
                 ec.message().c_str());
    return kExitFailure;
  }

  std::vector<const RunData*> fitted, all;
  for (const RunData& r : runs) {
    all.push_back(&r);
    if (shownFit(r).ok()) fitted.push_back(&r);
  }
  auto mu = [](const RunData& r) { return r.scene.contact.mu; };
  auto ts = [](const RunData& r) { return r.scene.quake.duration; };
  auto js = [](const RunData& r) { return r.scene.grains.inertiaScale; };
  auto psiInf = [](const RunData& r) { return shownFit(r).psiInf; };
  auto tau = [](const RunData& r) { return shownFit(r).tau; };
  const auto& m = [](const RunData& r) -> const sim::Mobility& { return r.analysis.mobility; };

  std::vector<std::pair<std::string, Figure>> figures;
  const bool strengthVaries = distinct(runs, [](const RunData& r) { return strength(r); }) > 1;
  const bool muVaries = distinct(runs, [](const RunData& r) { return r.scene.contact.mu; }) > 1;
  const bool inertiaVaries =
      distinct(runs, [](const RunData& r) { return r.scene.grains.inertiaScale; }) > 1;
  if (strengthVaries) {  // Fig. 4
    Figure f;
    Panel a = panel("Fig. 4: segregation quality", "T#dS#u √g [m#u1/2#d]", "Ψ∞");
    a.series = grouped(fitted, "μ", mu, strength, psiInf, Marker::Circle);
    Panel b = panel("segregation time", "T#dS#u √g [m#u1/2#d]", "τ [quakes]");
    b.yLog = true;
    b.series = grouped(fitted, "μ", mu, strength, tau, Marker::Circle);
    f.panels = {a, b};
    render::plot::gridLayout(f, 2, 1);
    figures.emplace_back("fig4_strength.png", f);
  }
  if (muVaries) {  // Figs. 5 and 8
    Figure f;
    f.height = 1100;
    Panel a = panel("Fig. 5: mobility over the first τ quakes", "μ", "d̄#dl#u [m]");
    a.series = grouped(
        all, "T#dS#u", ts, mu, [&](const RunData& r) { return m(r).dLarge; }, Marker::Circle);
    Panel b = panel("", "μ", "d̄#ds#u [m]");
    b.series = grouped(
        all, "T#dS#u", ts, mu, [&](const RunData& r) { return m(r).dSmall; }, Marker::Square);
    Panel c = panel("", "μ", "d̄#dl#u − d̄#ds#u [m]");
    c.series = grouped(
        all, "T#dS#u", ts, mu, [&](const RunData& r) { return m(r).dLarge - m(r).dSmall; },
        Marker::Diamond);
    f.panels = {a, b, c};
    render::plot::gridLayout(f, 3, 1);
    figures.emplace_back("fig5_mobility_vs_mu.png", f);

    Figure g;
    Panel s = panel("Fig. 8: sliding contacts", "μ", "α#dS#u");
    s.series = grouped(
        all, "", [](const RunData&) { return 0.0; }, mu,
        [](const RunData& r) { return r.analysis.alphaS; }, Marker::Circle);
    s.series[0].line = false;
    s.series[0].label = "α#dS#u over the first τ quakes' contact-steps";
    std::vector<double> mus, alphas;
    for (const RunData& r : runs) {
      mus.push_back(r.scene.contact.mu);
      alphas.push_back(r.analysis.alphaS);
    }
    const sim::SlidingLineFit line = sim::fitSlidingLine(mus, alphas);
    if (line.ok) {
      Series fitLine;
      fitLine.label = "1 − μ/μ0, μ0 = " + fmt(line.mu0) + " ± " + fmt(line.mu0Error, "%.2g");
      fitLine.dashed = true;
      fitLine.colour = 1;
      const double hi = *std::max_element(mus.begin(), mus.end());
      for (int k = 0; k <= 20; ++k) {
        fitLine.x.push_back(hi * k / 20.0);
        fitLine.y.push_back(1.0 - hi * k / 20.0 / line.mu0);
      }
      s.series.push_back(fitLine);
    }
    g.panels = {s};
    figures.emplace_back("fig8_sliding_vs_mu.png", g);
  }
  if (runs.size() > 1) {  // Figs. 6 and 7
    Figure f6;
    Panel p6 = panel("Fig. 6: segregation time against mobility", "1/d̄ [1/m]", "τ [quakes]");
    p6.yLog = true;
    p6.series = grouped(
        fitted, "μ", mu, [&](const RunData& r) { return 1.0 / m(r).dAll; }, tau, Marker::Circle);
    for (auto& s : p6.series) s.line = false;
    f6.panels = {p6};
    figures.emplace_back("fig6_tau_vs_inverse_mobility.png", f6);
    Figure f7;
    Panel p7 = panel("Fig. 7: quality against mobility difference", "d̄#dl#u − d̄#ds#u [m]", "Ψ∞");
    p7.series = grouped(
        fitted, "μ", mu, [&](const RunData& r) { return m(r).dLarge - m(r).dSmall; }, psiInf,
        Marker::Circle);
    for (auto& s : p7.series) s.line = false;
    f7.panels = {p7};
    figures.emplace_back("fig7_quality_vs_mobility_difference.png", f7);
  }
  if (inertiaVaries) {  // Figs. 9 and 10
    std::vector<const RunData*> finite, frozen;
    for (const RunData* r : fitted) (std::isinf(js(*r)) ? frozen : finite).push_back(r);
    Figure f;
    Panel a = panel("Figs. 9-10: rotational inertia", "J*", "Ψ∞");
    a.xLog = true;
    a.series = grouped(finite, "μ", mu, js, psiInf, Marker::Circle);
    Panel b = panel("", "J*", "τ [quakes]");
    b.xLog = true;
    b.series = grouped(finite, "μ", mu, js, tau, Marker::Circle);
    for (const RunData* r : frozen) {
      a.references.push_back({psiInf(*r), "J* = ∞ (rotation frozen), μ = " + fmt(mu(*r)), 6});
      b.references.push_back({tau(*r), "J* = ∞, μ = " + fmt(mu(*r)), 6});
    }
    f.panels = {a, b};
    render::plot::gridLayout(f, 2, 1);
    figures.emplace_back("fig9_10_inertia.png", f);
  }

  int failures = 0;
  std::vector<std::string> written;
  for (auto& [name, fig] : figures) {
    bool empty = true;
    for (const Panel& p : fig.panels) empty = empty && p.series.empty();
    if (empty) {
      std::printf("skipped %s: no run has the values it needs (a converged fit)\n", name.c_str());
      continue;
    }
    if (sim::Status s = render::plot::savePlot(fig, out + "/" + name); !s) {
      std::fprintf(stderr, "rubble report: %s\n", s.error().message.c_str());
      ++failures;
    } else {
      std::printf("wrote %s/%s\n", out.c_str(), name.c_str());
      written.push_back(name);
    }
  }

  std::string md =
      "# rubble report\n\n| run | μ | T_S [s] | g | T_S√g | J* | quakes | fit | Ψ∞ | τ | d̄ | d̄_s | "
      "d̄_l | α_S | lobes (last) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  sim::JsonWriter j;
  j.beginObject();
  j.value("format", "rubble-report").value("format_version", 1);
  j.beginArray("runs");
  for (const RunData& r : runs) {
    const sim::ExponentialFit& f = shownFit(r);
    md += "| " + r.label + " | " + fmt(r.scene.contact.mu) + " | " + fmt(r.scene.quake.duration) +
          " | " + fmt(r.scene.field.g) + " | " + fmt(strength(r)) + " | " +
          (std::isinf(js(r)) ? std::string("∞") : fmt(js(r))) + " | " +
          std::to_string(r.series.back().quake) + " | " +
          (f.ok() ? (f.withOffset ? "ok (Ψ0 free)" : "ok") : f.status) + " | " +
          (f.ok() ? fmt(f.psiInf) + " ± " + fmt(f.psiInfError, "%.2g") : "—") + " | " +
          (f.ok() ? fmt(f.tau) + " ± " + fmt(f.tauError, "%.2g") : "—") + " | " + fmt(m(r).dAll) +
          " | " + fmt(m(r).dSmall) + " | " + fmt(m(r).dLarge) + " | " + fmt(r.analysis.alphaS) +
          " | " + std::to_string(r.analysis.finalLobes) + " |\n";
    j.beginObject();
    j.value("run", r.dir).value("label", r.label).value("mu", r.scene.contact.mu);
    j.value("ts", r.scene.quake.duration)
        .value("g", r.scene.field.g)
        .value("ts_sqrt_g", strength(r));
    j.value("inertia_scale", js(r)).value("quakes", r.series.back().quake);
    j.value("fit_status", f.status).value("fit_with_offset", f.withOffset);
    if (f.ok()) {
      j.value("psi_inf", f.psiInf).value("psi_inf_error", f.psiInfError);
      j.value("tau", f.tau).value("tau_error", f.tauError);
    }
    j.value("d_all", m(r).dAll).value("d_small", m(r).dSmall).value("d_large", m(r).dLarge);
    j.value("alpha_s", r.analysis.alphaS).value("final_lobes", r.analysis.finalLobes);
    j.endObject();
  }
  j.endArray();
  j.endObject();
  md +=
      "\nFits: the paper's Ψ∞ (1 − e^{−n/τ}); \"ok (Ψ0 free)\" where only the form with a free "
      "starting value holds. Mobility d̄ over the first τ quakes (all quakes if the run is "
      "shorter). Figures:";
  for (const std::string& name : written) md += " [" + name + "](" + name + ")";
  md += "\n";
  for (const auto& [file, text] : {std::pair<std::string, std::string>{out + "/report.md", md},
                                   {out + "/report.json", j.str()}})
    if (sim::Status s = sim::writeFileAtomic(file, text); !s) {
      std::fprintf(stderr, "rubble report: %s\n", s.error().message.c_str());
      return kExitFailure;
    }
  std::printf("wrote %s/report.md and report.json (%zu runs, %zu with a fit)\n", out.c_str(),
              runs.size(), fitted.size());
  return failures ? kExitFailure : kExitOk;
}

}  // namespace rubble::app
