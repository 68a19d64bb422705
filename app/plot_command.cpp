// rubble plot RUN [RUN ...] --out psi.png: Ψ against quakes with the exponential fit and a
// semilogarithmic inset of Ψ∞ - Ψ (paper Fig. 3); several runs overlaid with a legend.

#include <cstdio>
#include <memory>

#include "app/command.h"
#include "app/options.h"
#include "render/plot/psi_figure.h"
#include "sim/io/run_directory.h"

namespace rubble::app {
namespace {

struct PlotArgs {
  std::vector<std::string> runs;
  std::string out = "psi.png";
  int width = 1200, height = 800;
  bool noInset = false;
};

int execute(const PlotArgs& a) {
  auto runs = sim::loadRuns(a.runs);
  if (!runs) return fail("plot", runs.error());
  const auto fig = render::plot::psiFigure(*runs, !a.noInset, a.width, a.height);
  if (sim::Status s = render::plot::savePlot(fig, a.out); !s)
    return fail("plot", s.error().message, kExitFailure);
  for (const sim::RunRecord& r : *runs) std::printf("%s\n", render::plot::fitLabel(r).c_str());
  std::printf("wrote %s\n", a.out.c_str());
  return kExitOk;
}

}  // namespace

Action definePlot(CLI::App& app) {
  auto a = std::make_shared<PlotArgs>();
  app.add_option("RUN", a->runs, "run directories")->required();
  app.add_option("--out", a->out, "output file: .png, .svg or .pdf (default psi.png)");
  app.add_option("--width", a->width, "width in pixels (default 1200)")->check(wholeIn(200, 10000));
  app.add_option("--height", a->height, "height in pixels (default 800)")
      ->check(wholeIn(200, 10000));
  app.add_flag("--no-inset", a->noInset, "leave out the semilog inset");
  return [a] { return execute(*a); };
}

}  // namespace rubble::app
