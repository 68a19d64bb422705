#include "app/shell_views.h"

#include <cstdio>
#include <sstream>

#include "app/look_options.h"
#include "render/plot/psi_figure.h"
#include "sim/analysis/run_analysis.h"
#include "sim/observables.h"

namespace rubble::app {

bool error(const std::string& why) {
  std::printf("error: %s\n", why.c_str());
  return false;
}

bool status(const ShellSession& s) {
  if (!s.hasWorld()) return error("no world: load a scene first");
  const sim::World& w = s.world();
  const sim::Energies e = w.energies();
  const sim::CentreOfMass c = sim::centreOfMass(w.model(), w.state());
  std::printf(
      "scene '%s' (%s), t = %.4f s, period %lld, step %lld/%lld\n"
      "Psi = %.4f, psi = %.4f, translational = %.4g J, rotational = %.4g J, field = %.6g J, "
      "contact = %.4g J\ncontacts = %lld, centre of mass offset = %.3g m\n",
      w.scene().name.c_str(), w.scene().backend.c_str(), w.time(),
      static_cast<long long>(w.period()), static_cast<long long>(w.stepInPeriod()),
      static_cast<long long>(w.stepsPerPeriod()), sim::normalizedPsi(w.model(), w.state()),
      sim::segregationPsi(w.model(), w.state()), e.translational, e.rotational, e.field, e.contact,
      static_cast<long long>(w.backend().totals().contacts), c.offset());
  return true;
}

bool fit(const ShellSession& s) {
  if (s.series().empty()) return error("no quakes recorded yet: run some");
  const sim::RunAnalysis a = sim::analyzeSeries(s.series());
  for (const sim::ExponentialFit* f : {&a.fit, &a.offsetFit}) {
    std::printf("%s: %s: %s\n", f->withOffset ? "free Psi0 " : "paper form", f->status.c_str(),
                sim::describeFit(*f).c_str());
  }
  return true;
}

bool plot(const ShellSession& s, const std::string& path) {
  if (s.series().empty()) return error("no quakes recorded yet: run some");
  sim::RunRecord run;
  run.label = s.world().scene().name;
  run.scene = s.world().scene();
  run.series = s.series();
  run.analysis = sim::analyzeSeries(run.series);
  if (sim::Status st =
          render::plot::savePlot(render::plot::psiFigure({run}, true, 1200, 800), path);
      !st)
    return error(st.error().message);
  std::printf("wrote %s\n", path.c_str());
  return true;
}

bool snap(const ShellSession& s, const std::string& arg) {
  if (!s.hasWorld()) return error("no world: load a scene first");
  std::istringstream in(arg);
  std::string path, word;
  in >> path;
  bool marks = false, chains = false;
  while (in >> word) {
    if (word == "marks")
      marks = true;
    else if (word == "chains")
      chains = true;
    else
      return error("snap: unknown option '" + word + "' (marks, chains)");
  }
  if (path.empty()) return error("snap needs a file name: snap pile.png");
  auto size = snapWorldPng(s.world(), path, marks, chains);
  if (!size) return error(size.error().message);
  std::printf("wrote %s (%s px)\n", path.c_str(), size->c_str());
  return true;
}

}  // namespace rubble::app
