// rubble shell [SCENE]: an interactive session around one World. Reads commands from stdin (a
// terminal, or a script piped in), so everything it does can also be replayed in batch.

#include <unistd.h>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "app/commands.h"
#include "app/psi_figure.h"
#include "app/run_data.h"
#include "app/scene_args.h"
#include "app/snap_world.h"
#include "render/plot/plot.h"
#include "sim/observables.h"
#include "sim/analysis/run_analysis.h"
#include "sim/io/scene_io.h"
#include "sim/analysis/series.h"
#include "sim/stability.h"
#include "sim/world.h"

namespace rubble::app {
namespace {

const char* kHelp =
    "commands:\n"
    "  load SCENE          start a new world from a scene file\n"
    "  set key=value       change a scene key (restarts the world from its current grains;\n"
    "                      contact history restarts)\n"
    "  run N               advance N quakes, printing Psi after each\n"
    "  step N              advance N time steps\n"
    "  status              time, quake, Psi, energies, contacts, centre of mass\n"
    "  check               time-step limits of the current scene\n"
    "  fit                 fit Psi(n) so far\n"
    "  plot FILE           plot Psi(n) so far (.png, .svg, .pdf)\n"
    "  snap FILE [marks] [chains]\n"
    "                      picture of the pile now (orientation marks, force chains)\n"
    "  keys                every scene key and its current value\n"
    "  help, quit\n";

class Session {
 public:
  bool load(const std::string& path) {
    auto scene = loadSceneWithOverrides(path, {});
    if (!scene) return fail(scene.error().message);
    return start(*scene, nullptr, nullptr);
  }
  bool set(const std::string& assignment) {
    if (!world_) return fail("no world: load a scene first");
    sim::SceneDef scene = world_->scene();
    if (sim::Status s = sim::applyOverride(scene, assignment); !s) return fail(s.error().message);
    const sim::GrainModel model = world_->model();
    const sim::GrainState state = world_->state();
    const std::int64_t period = world_->period(), step = world_->stepInPeriod();
    if (!start(scene, &model, &state)) return false;
    world_->setClock(period, step, 0);
    return true;
  }
  bool runQuakes(long n) {
    if (!world_) return fail("no world: load a scene first");
    for (long q = 0; q < n;) {
      const sim::StepOutcome r = world_->step();
      if (r == sim::StepOutcome::Failed) return fail(world_->failure());
      if (r != sim::StepOutcome::PeriodEnd) continue;
      record();
      ++q;
      const sim::SeriesRow& row = series_.back();
      std::printf("quake %lld  t = %.1f s  Psi = %.4f  kinetic = %.3g J  contacts = %lld\n",
                  static_cast<long long>(row.quake), row.time, row.bigPsi, row.kinetic,
                  static_cast<long long>(row.contacts));
    }
    return true;
  }
  bool steps(long n) {
    if (!world_) return fail("no world: load a scene first");
    for (long k = 0; k < n; ++k) {
      const sim::StepOutcome r = world_->step();
      if (r == sim::StepOutcome::Failed) return fail(world_->failure());
      if (r == sim::StepOutcome::PeriodEnd) record();
    }
    return status();
  }
  bool status() const {
    if (!world_) return fail("no world: load a scene first");
    const sim::Energies e = world_->energies();
    const sim::CentreOfMass c = sim::centreOfMass(world_->model(), world_->state());
    std::printf(
        "scene '%s' (%s), t = %.4f s, period %lld, step %lld/%lld\n"
        "Psi = %.4f, psi = %.4f, kinetic = %.4g J (rotation %.4g), field = %.6g J, "
        "contact = %.4g J\ncontacts = %lld, centre of mass offset = %.3g m\n",
        world_->scene().name.c_str(), world_->scene().backend.c_str(), world_->time(),
        static_cast<long long>(world_->period()), static_cast<long long>(world_->stepInPeriod()),
        static_cast<long long>(world_->stepsPerPeriod()),
        sim::normalizedPsi(world_->model(), world_->state()),
        sim::segregationPsi(world_->model(), world_->state()), e.kinetic, e.rotational, e.field,
        e.contact, static_cast<long long>(world_->backend().totals().contacts), c.offset());
    return true;
  }
  bool check() const {
    if (!world_) return fail("no world: load a scene first");
    const auto r = sim::analyzeStability(world_->scene(), world_->model(), world_->rAst());
    std::printf("%s%s\n", r.table().c_str(), r.verdict().c_str());
    return true;
  }
  bool fit() const {
    if (series_.empty()) return fail("no quakes recorded yet: run some");
    const sim::RunAnalysis a = sim::analyzeSeries(series_);
    for (const sim::ExponentialFit* f : {&a.fit, &a.offsetFit}) {
      std::printf("%s: %s", f->withOffset ? "free Psi0 " : "paper form", f->status.c_str());
      if (f->ok())
        std::printf(" Psi_inf = %.4f +- %.4f, tau = %.1f +- %.1f", f->psiInf, f->psiInfError,
                    f->tau, f->tauError);
      else
        std::printf(" (%s)", f->reason.c_str());
      std::printf("\n");
    }
    return true;
  }
  bool plot(const std::string& path) const {
    if (series_.empty()) return fail("no quakes recorded yet: run some");
    RunData run;
    run.label = world_->scene().name;
    run.scene = world_->scene();
    run.series = series_;
    run.analysis = sim::analyzeSeries(series_);
    if (sim::Status s = render::plot::savePlot(psiFigure({run}, true, 1200, 800), path); !s)
      return fail(s.error().message);
    std::printf("wrote %s\n", path.c_str());
    return true;
  }
  bool snap(const std::string& arg) const {
    if (!world_) return fail("no world: load a scene first");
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
        return fail("snap: unknown option '" + word + "' (marks, chains)");
    }
    if (path.empty()) return fail("snap needs a file name: snap pile.png");
    auto size = snapWorld(*world_, path, marks, chains);
    if (!size) return fail(size.error().message);
    std::printf("wrote %s (%s px)\n", path.c_str(), size->c_str());
    return true;
  }
  bool keys() const {
    if (!world_) return fail("no world: load a scene first");
    std::fputs(sim::formatScene(world_->scene()).c_str(), stdout);
    return true;
  }

 private:
  bool start(const sim::SceneDef& scene, const sim::GrainModel* model,
             const sim::GrainState* state) {
    auto w = model ? sim::World::create(scene, *model, *state) : sim::World::create(scene);
    if (!w) return fail(w.error().message);
    world_ = std::move(*w);
    if (!model) {
      series_.clear();
      previous_ = world_->state();
    }
    std::printf("world: %zu grains, dt = %g s, R_ast = %.3f (%s)\n", world_->model().size(),
                world_->dt(), world_->rAst(), world_->rAstRule().c_str());
    return true;
  }
  void record() {
    series_.push_back(sim::observePeriodEnd(*world_, series_.empty() ? nullptr : &previous_));
    previous_ = world_->state();
  }
  static bool fail(const std::string& why) {
    std::printf("error: %s\n", why.c_str());
    return false;
  }
  std::unique_ptr<sim::World> world_;
  std::vector<sim::SeriesRow> series_;
  sim::GrainState previous_;
};

}  // namespace

int shellCommand(const std::vector<std::string>& argv) {
  if (argv.size() > 1 || (argv.size() == 1 && argv[0].rfind("--", 0) == 0)) {
    std::printf("usage: rubble shell [SCENE]   (then type help)\n");
    return argv.size() == 1 && argv[0] == "--help" ? kExitOk : kExitUsage;
  }
  const bool tty = ::isatty(STDIN_FILENO) == 1;
  Session session;
  int errors = 0;
  if (argv.size() == 1 && !session.load(argv[0])) ++errors;
  if (tty) std::printf("rubble shell: type help for the commands\n");
  std::string line;
  while (true) {
    if (tty) {
      std::printf("rubble> ");
      std::fflush(stdout);
    }
    if (!std::getline(std::cin, line)) break;
    std::istringstream in(line);
    std::string cmd, arg;
    in >> cmd;
    std::getline(in >> std::ws, arg);
    if (cmd.empty() || cmd[0] == '#') continue;
    bool ok = true;
    if (cmd == "quit" || cmd == "exit")
      break;
    else if (cmd == "help")
      std::fputs(kHelp, stdout);
    else if (cmd == "load")
      ok = session.load(arg);
    else if (cmd == "set")
      ok = session.set(arg);
    else if (cmd == "run" || cmd == "step") {
      char* end = nullptr;
      const long n = std::strtol(arg.c_str(), &end, 10);
      if (arg.empty() || *end != '\0' || n < 0) {
        std::printf("error: %s needs a non-negative count, got '%s'\n", cmd.c_str(), arg.c_str());
        ok = false;
      } else {
        ok = cmd == "run" ? session.runQuakes(n) : session.steps(n);
      }
    } else if (cmd == "status")
      ok = session.status();
    else if (cmd == "check")
      ok = session.check();
    else if (cmd == "fit")
      ok = session.fit();
    else if (cmd == "plot")
      ok = session.plot(arg.empty() ? "psi.png" : arg);
    else if (cmd == "keys")
      ok = session.keys();
    else if (cmd == "snap")
      ok = session.snap(arg);
    else {
      std::printf("error: unknown command '%s' (type help)\n", cmd.c_str());
      ok = false;
    }
    if (!ok) ++errors;
    std::fflush(stdout);
  }
  // In batch (a script on stdin), any failed command makes the exit code say so.
  return !tty && errors > 0 ? kExitFailure : kExitOk;
}

}  // namespace rubble::app
