#include "render/plot/compare_figures.h"

#include <algorithm>
#include <cmath>

namespace rubble::render::plot {

Figure comparePsiFigure(const std::vector<sim::CompareRun>& runs,
                                      const std::vector<std::string>& backends, std::int64_t quakes,
                                      const std::string& title) {
  Figure fig;
  fig.width = 1200;
  fig.height = 900;
  Panel psi;
  psi.title = title;
  psi.xLabel = "quakes n";
  psi.yLabel = "segregation Ψ";
  psi.legendTopLeft = true;
  Panel diff;
  diff.xLabel = "quakes n";
  diff.yLabel = "Δ mean Ψ";
  diff.legendTopLeft = true;
  // Per-quake statistics over the seeds of each backend, one slot per seed (NaN where a run is
  // missing or ended early) so that the backends pair seed by seed.
  std::vector<std::uint64_t> seeds;
  for (const sim::CompareRun& r : runs)
    if (std::find(seeds.begin(), seeds.end(), r.seed) == seeds.end()) seeds.push_back(r.seed);
  std::sort(seeds.begin(), seeds.end());
  std::vector<std::vector<sim::SeedStats>> stats(backends.size());
  for (std::size_t b = 0; b < backends.size(); ++b)
    for (std::int64_t q = 0; q <= quakes; ++q) {
      std::vector<double> v(seeds.size(), std::nan(""));
      for (const sim::CompareRun& r : runs) {
        if (r.backend != backends[b]) continue;
        const std::size_t k =
            static_cast<std::size_t>(std::find(seeds.begin(), seeds.end(), r.seed) - seeds.begin());
        for (const auto& row : r.series)
          if (row.quake == q) v[k] = row.bigPsi;
      }
      stats[b].push_back(sim::seedStats(v));
    }
  for (std::size_t b = 0; b < backends.size(); ++b) {
    const int colour = static_cast<int>(b);
    int seeds = 0;
    for (const sim::CompareRun& r : runs) {
      if (r.backend != backends[b] || r.series.empty()) continue;
      Series s;
      s.colour = colour;
      s.width = 0.7;
      for (const auto& row : r.series) {
        s.x.push_back(static_cast<double>(row.quake));
        s.y.push_back(row.bigPsi);
      }
      psi.series.push_back(s);
      ++seeds;
    }
    Series mean;
    mean.colour = colour;
    mean.width = 3.0;
    mean.band = true;
    mean.label = backends[b] + ": mean ± sd of " + std::to_string(seeds) + " seeds (thin: each)";
    for (std::int64_t q = 0; q <= quakes; ++q) {
      const sim::SeedStats& s = stats[b][static_cast<std::size_t>(q)];
      if (s.n == 0) continue;
      mean.x.push_back(static_cast<double>(q));
      mean.y.push_back(s.mean);
      mean.yLow.push_back(s.mean - s.sd);
      mean.yHigh.push_back(s.mean + s.sd);
    }
    if (!mean.x.empty()) psi.series.push_back(mean);
    if (b == 0) continue;
    Series d;
    d.colour = colour;
    d.width = 2.0;
    d.band = true;
    d.label =
        backends[b] + " − " + backends.front() + ", paired by seed (band: ±2 standard errors)";
    for (std::int64_t q = 0; q <= quakes; ++q) {
      const sim::Difference dq =
          sim::difference(stats[0][static_cast<std::size_t>(q)], stats[b][static_cast<std::size_t>(q)]);
      if (dq.n == 0) continue;
      const double se = dq.n >= 2 ? dq.sd / std::sqrt(static_cast<double>(dq.n)) : 0.0;
      d.x.push_back(static_cast<double>(q));
      d.y.push_back(dq.delta);
      d.yLow.push_back(dq.delta - 2.0 * se);
      d.yHigh.push_back(dq.delta + 2.0 * se);
    }
    if (!d.x.empty()) diff.series.push_back(d);
  }
  diff.references.push_back({0.0, "", 7});
  fig.panels.push_back(psi);
  if (!diff.series.empty()) fig.panels.push_back(diff);
  // Ψ on top (two thirds of the page), the difference below.
  Panel& top = fig.panels.front();
  top.left = 0.13;
  top.right = 0.97;
  top.top = 0.94;
  top.bottom = fig.panels.size() > 1 ? 0.42 : 0.1;
  if (fig.panels.size() > 1) {
    Panel& bottom = fig.panels.back();
    bottom.left = 0.13;
    bottom.right = 0.97;
    bottom.top = 0.33;
    bottom.bottom = 0.08;
    bottom.textScale = 0.9;
  }
  return fig;
}

}  // namespace rubble::render::plot
