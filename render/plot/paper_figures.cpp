#include "render/plot/paper_figures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "sim/analysis/lack_of_fit.h"
#include "sim/analysis/seed_stats.h"
#include "sim/analysis/segregation_fit.h"
#include "sim/io/number_format.h"
#include "sim/io/point_table.h"
#include "sim/io/scene_io.h"

namespace rubble::render::plot {
namespace {

double strength(const sim::RunRecord& r) {
  return r.scene.quake.duration * std::sqrt(r.scene.field.g);
}

std::string fmt(double v, const char* f = "%.3g") { return sim::formatNumber(v, f); }

// Groups runs by a key (e.g. μ) into one series per group, ordered by x. The seeds of one
// parameter point (sim/io/point_table.h) become one point: the means of x and y, with error bars
// of ± the standard error of y over the seeds that have a value. Colours follow the groups in
// order, or, given a palette (every key value of the figure, sorted), the key value's place in
// it, so that one μ has one colour in every series of a panel (determined points and bounds).
// Given pointNames (point key -> its label, sim::groupByPoint), each point is named beside it:
// for pooled grids whose points differ in more than the legend's key (Figs. 6-7). Given
// seriesNames (point key -> the other keys that vary between the figure's points, otherKeys), a
// group is split into one series per name (an empty map: no split), "μ = 0.8, J* = ∞", each
// with its own marker (bounds keep the triangle), so that a line joins only points that differ
// in x alone.
template <class KeyFn, class XFn, class YFn>
std::vector<Series> grouped(const std::vector<const sim::RunRecord*>& runs,
                            const std::string& keyName, KeyFn key, XFn x, YFn y, Marker marker,
                            const std::vector<double>& palette = {},
                            const std::map<std::string, std::string>* pointNames = nullptr,
                            const std::map<std::string, std::string>* seriesNames = nullptr) {
  std::map<std::pair<double, std::string>,
           std::map<std::string, std::pair<std::vector<double>, std::vector<double>>>>
      groups;
  if (seriesNames && seriesNames->empty()) seriesNames = nullptr;  // nothing else varies
  std::set<std::string> splits;  // every name of the figure: one marker per name
  if (seriesNames)
    for (const auto& [pk, name] : *seriesNames) splits.insert(name);
  for (const sim::RunRecord* r : runs) {
    const double k = key(*r), xv = x(*r), yv = y(*r);
    if (!std::isfinite(xv) || !std::isfinite(yv)) continue;
    const std::string pk = sim::pointKey(r->scene);
    std::string split;
    if (seriesNames)
      if (auto it = seriesNames->find(pk); it != seriesNames->end()) split = it->second;
    auto& [xs, ys] = groups[{k, split}][pk];
    xs.push_back(xv);
    ys.push_back(yv);
  }
  // one marker per split, the same in every panel (bounds keep their triangles)
  std::vector<Marker> markers = {marker};
  if (seriesNames && marker != Marker::Triangle)
    markers = {Marker::Circle, Marker::Square, Marker::Diamond, Marker::Cross};
  std::vector<Series> out;
  int colour = -1;
  double lastKey = 0.0;
  for (auto& [group, points] : groups) {
    const auto& [k, split] = group;
    struct Point {
      double x, y, se;
      int n;
      std::string name;
    };
    std::vector<Point> pts;
    bool seeds = false;
    for (auto& [pk, xy] : points) {
      const sim::SeedStats sx = sim::seedStats(xy.first), sy = sim::seedStats(xy.second);
      std::string name;
      if (pointNames)
        if (auto it = pointNames->find(pk); it != pointNames->end()) name = it->second;
      pts.push_back({sx.mean, sy.mean, sy.standardError(), sy.n, name});
      seeds = seeds || sy.n > 1;
    }
    std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
    Series s;
    s.label = keyName.empty() ? "" : keyName + " = " + fmt(k);
    if (!split.empty()) s.label += (s.label.empty() ? "" : ", ") + split;
    const auto place =
        split.empty() ? 0 : static_cast<std::size_t>(std::distance(splits.begin(), splits.find(split)));
    s.marker = markers[place % markers.size()];
    if (out.empty() || k != lastKey) ++colour;  // by key: the splits of one key share it
    lastKey = k;
    s.colour = palette.empty() ? colour
                               : static_cast<int>(std::lower_bound(palette.begin(), palette.end(), k) -
                                                  palette.begin());
    for (const Point& p : pts) {
      s.x.push_back(p.x);
      s.y.push_back(p.y);
      if (pointNames) s.pointLabels.push_back(p.name);
      if (seeds) {
        s.yLow.push_back(p.y - p.se);
        s.yHigh.push_back(p.y + p.se);
      }
    }
    out.push_back(s);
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

std::size_t distinct(const std::vector<sim::RunRecord>& runs,
                     double (*get)(const sim::RunRecord&)) {
  std::set<double> v;
  for (const sim::RunRecord& r : runs) v.insert(get(r));
  return v.size();
}

// Every value the key takes over the runs, sorted: a panel's colour per value (grouped).
template <class KeyFn>
std::vector<double> keyPalette(const std::vector<const sim::RunRecord*>& runs, KeyFn key) {
  std::set<double> v;
  for (const sim::RunRecord* r : runs) v.insert(key(*r));
  return {v.begin(), v.end()};
}

// Runs whose series shows a rise without its end are drawn in τ panels at their lower bound
// (triangles with an arrow up, "τ ≳"; the mean over a point's seeds of their bounds), and
// nowhere at a τ or Ψ∞ the data do not support.
template <class KeyFn, class XFn>
void addTauLowerBounds(Panel& p, const std::vector<const sim::RunRecord*>& unresolved, KeyFn key,
                       XFn x, const std::vector<double>& palette,
                       const std::map<std::string, std::string>* seriesNames = nullptr) {
  auto low = [](const sim::RunRecord& r) { return sim::shownFit(r.analysis).tauLow; };
  for (Series s :
       grouped(unresolved, "μ", key, x, low, Marker::Triangle, palette, nullptr, seriesNames)) {
    s.label += ": lower bound on τ";  // short: a long legend found no place clear of the data
    // one-sided: each seed's τ lies above its bound, so the point's mean τ above the mean of
    // the bounds; the seeds' spread of bounds is no interval on τ and is not drawn
    s.line = false;
    s.lowerBounds = true;
    s.yLow.clear();
    s.yHigh.clear();
    p.series.push_back(s);
  }
}

// The early rise Ψ(L) − Ψ(0) (rows of quake 0 and L), NaN when the run has no row L: what a run
// too short for the fit does measure. L is the last quake every run of the figure reached.
double riseAt(const sim::RunRecord& r, std::int64_t last) {
  double at0 = NAN, atL = NAN;
  for (const sim::SeriesRow& row : r.series) {
    if (row.quake == 0) at0 = row.bigPsi;
    if (row.quake == last) atL = row.bigPsi;
  }
  return atL - at0;
}

std::int64_t commonLastQuake(const std::vector<const sim::RunRecord*>& runs) {
  std::int64_t last = -1;
  for (const sim::RunRecord* r : runs) {
    if (r->series.empty()) continue;
    const std::int64_t q = r->series.back().quake;
    last = last < 0 ? q : std::min(last, q);
  }
  return last;
}

// Panel "Ψ(L) − Ψ(0)" against x, by key, for runs too short for the fit as well as long ones
// (L = `last`, the figure's commonLastQuake).
template <class KeyFn, class XFn>
Panel risePanel(const std::vector<const sim::RunRecord*>& runs, std::int64_t last,
                const std::string& keyName, KeyFn key, XFn x, const std::string& xLabel,
                const std::map<std::string, std::string>* seriesNames = nullptr) {
  Panel p = panel("early rise over the first " + std::to_string(last) + " quakes (measured)",
                  xLabel, "Ψ(" + std::to_string(last) + ") − Ψ(0)");
  p.series = grouped(
      runs, keyName, key, x, [&](const sim::RunRecord& r) { return riseAt(r, last); },
      Marker::Square, {}, nullptr, seriesNames);
  return p;
}

// A panel with nothing to draw (no run resolves its fit) says so in its title, over the x range
// the figure's other panels show, rather than an empty frame with arbitrary axes.
template <class XFn>
void markUndetermined(Panel& p, const std::vector<const sim::RunRecord*>& runs, XFn x) {
  bool any = false;
  for (const Series& s : p.series) any = any || !s.x.empty();
  if (any) return;
  p.title += (p.title.empty() ? "" : ": ") +
             std::string(p.references.empty() ? "undetermined (no run resolves its fit)"
                                              : "undetermined but for the reference line");
  double lo = INFINITY, hi = -INFINITY;
  for (const sim::RunRecord* r : runs) {
    const double v = x(*r);
    if (!std::isfinite(v) || (p.xLog && v <= 0)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (lo < hi) {
    p.xMin = lo;
    p.xMax = hi;
  }
  p.yMin = p.yLog ? 1.0 : 0.0;  // τ [quakes] on a log axis: one to a thousand
  p.yMax = p.yLog ? 1000.0 : 1.0;
}

// "0.986 ± 0.0098 (3)": a mean over seeds with its standard error and count.
std::string meanText(const sim::SeedStats& st) {
  return fmt(st.mean) + (st.n > 1 ? " ± " + fmt(st.standardError(), "%.2g") : "") + " (" +
         std::to_string(st.n) + ")";
}

// A y axis from min(0, data) (τ, rises: quantities measured from 0); its top is the data's, and
// savePlot raises it when the legend finds no place clear of the data.
void fromZero(Panel& p) {
  double lo = 0.0;
  for (const Series& s : p.series)
    for (std::size_t i = 0; i < s.y.size(); ++i) lo = std::min(lo, s.yLow.empty() ? s.y[i] : s.yLow[i]);
  for (const ReferenceLine& r : p.references) lo = std::min(lo, r.y);
  p.yMin = lo;
}

// What the figure's runs depart from the paper's model (docs/FLYWHEELS.md): "departs from the
// paper: departure.torque_damping = 0.7" when every run does, "(in 12 of 15 runs)" after a
// departure some runs lack; empty when every run has the paper's law.
std::string departureNote(const std::vector<sim::RunRecord>& runs) {
  std::map<std::string, int> count;
  std::vector<std::string> order;
  for (const sim::RunRecord& r : runs)
    for (const std::string& d : sim::sceneDepartures(r.scene))
      if (count[d]++ == 0) order.push_back(d);
  std::string note;
  for (const std::string& d : order) {
    note += (note.empty() ? "departs from the paper: " : "; ") + d;
    if (count[d] < static_cast<int>(runs.size()))
      note += " (in " + std::to_string(count[d]) + " of " + std::to_string(runs.size()) + " runs)";
  }
  return note;
}

// Point key -> the keys but `leaveOut` that vary between the points of runs, by the paper's
// symbols where the figures have them ("J* = 10⁴, T_S = 1.75", as the legends and axes write
// them); empty when no other key varies. Figs. 6-7 name their points by it; Figs. 4 and 9-10
// split their series by it (grouped), so that a pooled grid (fig6_7's, with Fig. 3's J* = ∞ and
// 10⁴ runs at T_S = 1.25 and Fig. 4's at 1.5) never joins points of two J* or T_S in one line.
std::map<std::string, std::string> otherKeys(const std::vector<sim::RunRecord>& runs,
                                             const std::vector<std::string>& leaveOut) {
  static const std::map<std::string, std::string> symbols = {
      {"inertia_scale", "J*"}, {"duration", "T#dS#u"}, {"mu", "μ"}};
  std::map<std::string, std::string> names;
  bool any = false;
  for (const sim::PointStats& p : sim::groupByPoint(runs)) {
    std::string name = sim::pointLabel(p, leaveOut, sim::LabelNumbers::Readable, symbols);
    any = any || !name.empty();
    names[sim::pointKey(p.scene)] = std::move(name);
  }
  if (!any) names.clear();
  return names;
}

}  // namespace

std::vector<std::pair<std::string, Figure>> paperFigures(const std::vector<sim::RunRecord>& runs) {
  // A point's Ψ∞ and τ are drawn only when the fit of every one of its seeds is determined
  // (docs/OBSERVABLES.md, "Over seeds"): the mean of the seeds that happened to plateau early
  // would be biased towards short τ.
  std::map<std::string, std::pair<int, int>> seedFits;  // point key: (runs, determined fits)
  for (const sim::RunRecord& r : runs) {
    auto& [count, determined] = seedFits[sim::pointKey(r.scene)];
    ++count;
    determined += sim::shownFit(r.analysis).ok();
  }
  std::vector<const sim::RunRecord*> fitted, unresolved, all;
  for (const sim::RunRecord& r : runs) {
    all.push_back(&r);
    const sim::ExponentialFit& f = sim::shownFit(r.analysis);
    const auto& [count, determined] = seedFits[sim::pointKey(r.scene)];
    if (f.ok() && determined == count) fitted.push_back(&r);
    if (f.unresolved() && f.tauLow >= 1.0) unresolved.push_back(&r);
  }
  auto mu = [](const sim::RunRecord& r) { return r.scene.contact.mu; };
  auto ts = [](const sim::RunRecord& r) { return r.scene.quake.duration; };
  auto js = [](const sim::RunRecord& r) { return r.scene.grains.inertiaScale; };
  auto psiInf = [](const sim::RunRecord& r) { return sim::shownFit(r.analysis).psiInf; };
  auto tau = [](const sim::RunRecord& r) { return sim::shownFit(r.analysis).tau; };
  const std::vector<double> muColours = keyPalette(all, mu);
  const auto& m = [](const sim::RunRecord& r) -> const sim::Mobility& {
    return r.analysis.mobility;
  };

  std::vector<std::pair<std::string, Figure>> figures;
  const bool strengthVaries =
      distinct(runs, [](const sim::RunRecord& r) { return strength(r); }) > 1;
  const bool muVaries =
      distinct(runs, [](const sim::RunRecord& r) { return r.scene.contact.mu; }) > 1;
  const bool inertiaVaries =
      distinct(runs, [](const sim::RunRecord& r) { return r.scene.grains.inertiaScale; }) > 1;
  if (strengthVaries) {  // Fig. 4
    Figure f;
    // a series per μ and per value of any other key that varies (J* in a pooled grid); not dt, a
    // numerical choice (fig9_10 zips a smaller one to J* = 10⁻², docs/results/dt_checks)
    const std::map<std::string, std::string> othersMap = otherKeys(runs, {"mu", "duration", "g", "dt"});
    Panel a = panel("Fig. 4: segregation quality", "T#dS#u √g [m#u1/2#d]", "Ψ∞");
    a.series = grouped(fitted, "μ", mu, strength, psiInf, Marker::Circle, muColours, nullptr, &othersMap);
    Panel b = panel("segregation time", "T#dS#u √g [m#u1/2#d]", "τ [quakes]");
    b.yLog = true;
    b.series = grouped(fitted, "μ", mu, strength, tau, Marker::Circle, muColours, nullptr, &othersMap);
    addTauLowerBounds(b, unresolved, mu, strength, muColours, &othersMap);
    Panel c = risePanel(all, commonLastQuake(all), "μ", mu, strength, "T#dS#u √g [m#u1/2#d]",
                        &othersMap);
    fromZero(c);
    markUndetermined(a, all, strength);
    markUndetermined(b, all, strength);
    {  // one T_S √g axis for the three panels, the data's range and 5 % on either side
      double lo = INFINITY, hi = -INFINITY;
      for (const sim::RunRecord* r : all) {
        lo = std::min(lo, strength(*r));
        hi = std::max(hi, strength(*r));
      }
      const double pad = 0.05 * (hi - lo);
      for (Panel* p : {&a, &b, &c}) {
        p->xMin = lo - pad;
        p->xMax = hi + pad;
      }
    }
    f.height = 1100;
    f.panels = {a, b, c};
    gridLayout(f, 3, 1);
    figures.emplace_back("fig4_strength.png", f);
  }
  if (muVaries) {  // Figs. 5 and 8
    Figure f;
    f.height = 1100;
    Panel a = panel("Fig. 5: mobility over the first τ quakes", "μ", "d̄#dl#u [m]");
    a.series = grouped(
        all, "T#dS#u", ts, mu, [&](const sim::RunRecord& r) { return m(r).dLarge; },
        Marker::Circle);
    Panel b = panel("", "μ", "d̄#ds#u [m]");
    b.series = grouped(
        all, "T#dS#u", ts, mu, [&](const sim::RunRecord& r) { return m(r).dSmall; },
        Marker::Square);
    Panel c = panel("", "μ", "d̄#dl#u − d̄#ds#u [m]");
    c.series = grouped(
        all, "T#dS#u", ts, mu, [&](const sim::RunRecord& r) { return m(r).dLarge - m(r).dSmall; },
        Marker::Diamond);
    f.panels = {a, b, c};
    gridLayout(f, 3, 1);
    figures.emplace_back("fig5_mobility_vs_mu.png", f);

    Figure g;
    Panel s = panel("Fig. 8: sliding contacts", "μ", "α#dS#u");
    s.series = grouped(
        all, "", [](const sim::RunRecord&) { return 0.0; }, mu,
        [](const sim::RunRecord& r) { return r.analysis.alphaS; }, Marker::Circle);
    s.series[0].line = false;
    s.series[0].label = "α#dS#u over the first τ quakes' contact-steps";
    std::vector<double> mus, alphas;
    for (const sim::RunRecord& r : runs) {
      mus.push_back(r.scene.contact.mu);
      alphas.push_back(r.analysis.alphaS);
    }
    const sim::SlidingLineFit line = sim::fitSlidingLine(mus, alphas);
    if (line.ok) {
      Series fitLine;
      // The paper's form fixes α_S(0) = 1; with several seeds per μ the F test says whether it
      // describes these points at all (sim/analysis/lack_of_fit.h).
      const sim::LackOfFit test = sim::lackOfFit(
          mus, alphas, [&](double x) { return 1.0 - x / line.mu0; }, 1);
      fitLine.label = test.rejected()
                          ? "1 − μ/μ0 does not fit (lack of fit p = " + fmt(test.pValue, "%.0e") +
                                "), best μ0 = " + fmt(line.mu0)
                          : "1 − μ/μ0, μ0 = " + fmt(line.mu0) + " ± " + fmt(line.mu0Error, "%.2g");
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
    // Pooled long runs (docs/results/fig6_7 with Fig. 3's and Fig. 4's) differ in more than μ:
    // each determined point is named by the keys that vary between the figure's points (μ is
    // left out of the names: the legend and the colour give it).
    const std::map<std::string, std::string> names = otherKeys(runs, {"mu"});
    Figure f6;
    Panel p6 = panel("Fig. 6: segregation time against mobility", "1/d̄ [1/m]", "τ [quakes]");
    p6.yLog = true;
    p6.series = grouped(
        fitted, "μ", mu, [&](const sim::RunRecord& r) { return 1.0 / m(r).dAll; }, tau,
        Marker::Circle, muColours, &names);
    for (auto& s : p6.series) s.line = false;
    addTauLowerBounds(
        p6, unresolved, mu, [&](const sim::RunRecord& r) { return 1.0 / m(r).dAll; }, muColours);
    f6.panels = {p6};
    figures.emplace_back("fig6_tau_vs_inverse_mobility.png", f6);
    Figure f7;
    Panel p7 = panel("Fig. 7: quality against mobility difference", "d̄#dl#u − d̄#ds#u [m]", "Ψ∞");
    p7.series = grouped(
        fitted, "μ", mu, [&](const sim::RunRecord& r) { return m(r).dLarge - m(r).dSmall; }, psiInf,
        Marker::Circle, muColours, &names);
    for (auto& s : p7.series) s.line = false;
    f7.panels = {p7};
    figures.emplace_back("fig7_quality_vs_mobility_difference.png", f7);
  }
  if (inertiaVaries) {  // Figs. 9 and 10
    std::vector<const sim::RunRecord*> finite, frozen;
    for (const sim::RunRecord* r : fitted) (std::isinf(js(*r)) ? frozen : finite).push_back(r);
    Figure f;
    // a series per μ and per value of any other key that varies (T_S in a pooled grid; not dt),
    // and J* = ∞ lines likewise
    const std::map<std::string, std::string> othersMap = otherKeys(runs, {"mu", "inertia_scale", "dt"});
    // "μ = 0.8" and, when other keys vary, ", T_S = 1.25": the point a J* = ∞ line belongs to
    auto frozenPoint = [&](const sim::RunRecord& r) {
      auto it = othersMap.find(sim::pointKey(r.scene));
      const std::string other = it == othersMap.end() ? "" : ", " + it->second;
      return std::make_pair(mu(r), other);
    };
    auto frozenName = [&](const std::pair<double, std::string>& point) {
      return "μ = " + fmt(point.first) + point.second;
    };
    Panel a = panel("Figs. 9-10: rotational inertia", "J*", "Ψ∞");
    a.xLog = true;
    a.series = grouped(finite, "μ", mu, js, psiInf, Marker::Circle, muColours, nullptr, &othersMap);
    Panel b = panel("", "J*", "τ [quakes]");
    b.xLog = true;
    b.series = grouped(finite, "μ", mu, js, tau, Marker::Circle, muColours, nullptr, &othersMap);
    std::vector<const sim::RunRecord*> finiteUnresolved;
    for (const sim::RunRecord* r : unresolved)
      if (!std::isinf(js(*r))) finiteUnresolved.push_back(r);
    addTauLowerBounds(b, finiteUnresolved, mu, js, muColours, &othersMap);
    // J* = ∞ as one line per point (μ and any other key) at the mean over its seeds (fitted
    // holds a point's runs only when every seed is determined), not a line per seed
    std::map<std::pair<double, std::string>, std::pair<std::vector<double>, std::vector<double>>>
        frozenFits;
    for (const sim::RunRecord* r : frozen) {
      frozenFits[frozenPoint(*r)].first.push_back(psiInf(*r));
      frozenFits[frozenPoint(*r)].second.push_back(tau(*r));
    }
    for (const auto& [point, fits] : frozenFits) {
      const sim::SeedStats ps = sim::seedStats(fits.first), ts = sim::seedStats(fits.second);
      a.references.push_back(
          {ps.mean, "J* = ∞ (rotation frozen), " + frozenName(point) + ": " + meanText(ps), 6});
      b.references.push_back({ts.mean, "J* = ∞, " + frozenName(point) + ": " + meanText(ts), 6});
    }
    // the early rise of every run, finite J* as points, J* = ∞ as a line at its mean over the
    // seeds (one line per point)
    std::vector<const sim::RunRecord*> allFinite;
    std::map<std::pair<double, std::string>, std::vector<double>> frozenRise;
    const std::int64_t last = commonLastQuake(all);
    for (const sim::RunRecord* r : all) {
      if (!std::isinf(js(*r)))
        allFinite.push_back(r);
      else if (std::isfinite(riseAt(*r, last)))
        frozenRise[frozenPoint(*r)].push_back(riseAt(*r, last));
    }
    Panel c = risePanel(allFinite, last, "μ", mu, js, "J*", &othersMap);
    markUndetermined(a, allFinite, js);
    markUndetermined(b, allFinite, js);
    c.xLog = true;
    for (const auto& [point, rises] : frozenRise) {
      const sim::SeedStats st = sim::seedStats(rises);
      c.references.push_back({st.mean, "J* = ∞, " + frozenName(point) + ": " + meanText(st), 6});
    }
    for (Panel* p : {&a, &b, &c}) fromZero(*p);
    {  // one J* axis for the three panels (an undetermined panel showed other decades than the
       // rest): the finite J* range and 5 % of its decades on either side
      double lo = INFINITY, hi = -INFINITY;
      for (const sim::RunRecord* r : allFinite)
        if (std::isfinite(js(*r)) && js(*r) > 0) {
          lo = std::min(lo, js(*r));
          hi = std::max(hi, js(*r));
        }
      if (lo <= hi) {
        // one J* alone (a pooled grid's, beside J* = ∞ lines): a decade with its points a
        // quarter in, so that the legends, split by T_S there, have the right half to themselves
        const double padLow = lo < hi ? 0.05 * std::log10(hi / lo) : 0.25;
        const double padHigh = lo < hi ? padLow : 0.75;
        for (Panel* p : {&a, &b, &c}) {
          p->xMin = lo * std::pow(10.0, -padLow);
          p->xMax = hi * std::pow(10.0, padHigh);
        }
      }
    }
    f.height = 1100;
    f.panels = {a, b, c};
    gridLayout(f, 3, 1);
    figures.emplace_back("fig9_10_inertia.png", f);
  }
  // A departure's runs must never pass for the paper's model: every figure says so on top.
  const std::string note = departureNote(runs);
  for (auto& [name, fig] : figures) fig.note = note;

  return figures;
}

}  // namespace rubble::render::plot
