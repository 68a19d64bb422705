// rubble plot RUN [RUN ...] --out psi.png: Ψ against quakes with the exponential fit and a
// semilogarithmic inset of Ψ∞ - Ψ (paper Fig. 3); several runs overlaid with a legend.

#include <cmath>
#include <cstdio>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/psi_figure.h"
#include "app/run_data.h"
#include "render/plot/plot.h"

namespace rubble::app {
namespace {

const std::vector<OptionSpec> kPlotOptions = {
    {"out", true, false, "output file: .png, .svg or .pdf (default psi.png)"},
    {"width", true, false, "width in pixels (default 1200)"},
    {"height", true, false, "height in pixels (default 800)"},
    {"no-inset", false, false, "leave out the semilog inset"},
    {"help", false, false, "show this help"},
};

std::string fitLabel(const RunData& r) {
  const sim::ExponentialFit& f = shownFit(r);
  if (!f.ok()) return r.label + " (fit: " + f.status + ", " + f.reason + ")";
  char buf[256];
  if (f.withOffset)
    std::snprintf(buf, sizeof buf, "%s: Ψ₀ = %.3f, Ψ∞ = %.3f ± %.3f, τ = %.0f ± %.0f",
                  r.label.c_str(), f.psi0, f.psiInf, f.psiInfError, f.tau, f.tauError);
  else
    std::snprintf(buf, sizeof buf, "%s: Ψ∞ = %.3f ± %.3f, τ = %.0f ± %.0f", r.label.c_str(),
                  f.psiInf, f.psiInfError, f.tau, f.tauError);
  return buf;
}

}  // namespace

render::plot::Figure psiFigure(const std::vector<RunData>& runs, bool inset, int width,
                               int height) {
  using namespace render::plot;
  Figure fig;
  fig.width = width;
  fig.height = height;
  Panel main;
  main.xLabel = "quakes n";
  main.yLabel = "segregation Ψ";
  main.title = runs.size() == 1 ? "Ψ(n) of " + runs[0].label : "Ψ(n)";
  main.legendTopLeft = true;
  main.left = 0.12;
  main.right = 0.97;
  main.bottom = 0.11;
  main.top = 0.92;
  Panel semilog;
  semilog.xLabel = "n";
  semilog.yLabel = "Ψ∞ − Ψ";
  semilog.yLog = true;
  semilog.legend = false;
  semilog.textScale = 0.7;
  semilog.left = 0.64;
  semilog.right = 0.95;
  semilog.bottom = 0.2;
  semilog.top = 0.5;
  int colour = 0;
  for (const RunData& r : runs) {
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
    const sim::ExponentialFit& f = shownFit(r);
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

int plotCommand(const std::vector<std::string>& argv) {
  Args parsed;
  if (auto exit = parseCommand("plot", kPlotOptions, argv,
                               "usage: rubble plot RUN [RUN ...] [options]\n", parsed))
    return *exit;
  const Args* args = &parsed;
  if (args->positional.empty()) {
    std::fprintf(stderr, "rubble plot: expected at least one RUN directory (see --help)\n");
    return kExitUsage;
  }
  auto width = args->getInt("width", 1200, 200, 10000);
  auto height = args->getInt("height", 800, 200, 10000);
  if (!width || !height) {
    std::fprintf(stderr, "rubble plot: %s\n", (!width ? width : height).error().message.c_str());
    return kExitUsage;
  }
  auto runs = loadRuns(args->positional);
  if (!runs) {
    std::fprintf(stderr, "rubble plot: %s\n", runs.error().message.c_str());
    return kExitUsage;
  }
  const std::string out = args->get("out", "psi.png");
  const auto fig =
      psiFigure(*runs, !args->has("no-inset"), static_cast<int>(*width), static_cast<int>(*height));
  if (sim::Status s = render::plot::savePlot(fig, out); !s) {
    std::fprintf(stderr, "rubble plot: %s\n", s.error().message.c_str());
    return kExitFailure;
  }
  for (const RunData& r : *runs) std::printf("%s\n", fitLabel(r).c_str());
  std::printf("wrote %s\n", out.c_str());
  return kExitOk;
}

}  // namespace rubble::app
