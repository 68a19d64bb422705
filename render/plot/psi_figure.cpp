#include "render/plot/psi_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rubble::render::plot {

std::string fitLabel(const sim::RunRecord& r) {
  return r.label + ": " + sim::describeFit(sim::shownFit(r.analysis));
}

Figure psiFigure(const std::vector<sim::RunRecord>& runs, bool inset, int width, int height) {
  Figure fig;
  fig.width = width;
  Panel main;
  main.xLabel = "quakes n";
  main.yLabel = "segregation Ψ";
  main.title = runs.size() == 1 ? "Ψ(n) of " + runs[0].label : "Ψ(n)";
  main.left = std::min(0.25, 0.12 * textGrowth(width, height) * 1200.0 / width);  // room for the y label
  main.right = 0.97;
  // A few runs: the legend in the top left corner, where Ψ starts low. More: under the axes,
  // where it hides no curve, the axes giving up the room it needs.
  const int entries = static_cast<int>(runs.size());
  fig.height = height;
  main.legendBelow = entries > kLegendInsideMax;
  main.legendTopLeft = !main.legendBelow;
  main.bottom = main.legendBelow ? std::min(0.6, legendBelowShare(entries, width, height)) : 0.11;
  main.top = 0.92;
  Panel semilog;
  semilog.xLabel = "n";
  semilog.yLabel = "Ψ∞ − Ψ";
  semilog.yLog = true;
  semilog.legend = false;
  semilog.textScale = 0.7;
  semilog.left = 0.64;
  semilog.right = 0.95;
  semilog.bottom = main.bottom + (main.legendBelow ? 0.2 : 0.11) * (main.top - main.bottom);  // lower right, above the x ticks
  semilog.top = main.bottom + (main.legendBelow ? 0.58 : 0.48) * (main.top - main.bottom);
  int colour = 0;
  for (const sim::RunRecord& r : runs) {
    Series data;
    data.label = fitLabel(r);
    data.colour = colour;
    data.line = r.series.size() > 200;
    data.marker = r.series.size() > 200 ? Marker::None : Marker::Circle;
    data.width = 1.5;
    for (const sim::SeriesRow& row : r.series) {
      data.x.push_back(static_cast<double>(row.quake));
      data.y.push_back(row.bigPsi);
    }
    main.series.push_back(data);
    // The curve only where the series determines it: an unresolved rise has no Ψ∞ to draw to.
    const sim::ExponentialFit& f = sim::shownFit(r.analysis);
    if (f.ok()) {
      Series fit;
      fit.colour = colour;
      fit.dashed = true;
      fit.width = 2.5;
      Series tail, tailFit;
      tail.colour = tailFit.colour = colour;
      tail.line = false;
      tail.marker = Marker::Circle;
      tailFit.dashed = true;
      const double last = data.x.back();
      for (int k = 0; k <= 200; ++k) {
        const double n = last * k / 200.0;
        fit.x.push_back(n);
        fit.y.push_back(f.at(n));
        tailFit.x.push_back(n);
        tailFit.y.push_back((f.psiInf - f.psi0) * std::exp(-n / f.tau));  // Ψ∞ - Ψ_fit
      }
      main.series.push_back(fit);
      const std::size_t stride = std::max<std::size_t>(1, data.x.size() / 60);
      for (std::size_t i = 0; i < data.x.size(); i += stride) {
        const double gap = f.psiInf - data.y[i];
        if (gap > 0) {
          tail.x.push_back(data.x[i]);
          tail.y.push_back(gap);
        }
      }
      if (!tail.x.empty()) semilog.series.push_back(tail);
      semilog.series.push_back(tailFit);
    }
    ++colour;
  }
  fig.panels.push_back(main);
  if (inset && !semilog.series.empty()) fig.panels.push_back(semilog);
  return fig;
}

}  // namespace rubble::render::plot
