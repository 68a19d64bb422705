// rubble shell [SCENE]: an interactive session around one World (app/shell_session.h). Reads
// commands from stdin (a terminal, or a script piped in), so everything it does can also be
// replayed in batch.

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "app/command.h"
#include "app/options.h"
#include "app/shell_session.h"
#include "app/shell_views.h"
#include "sim/io/scene_io.h"
#include "sim/stability.h"
#include "sim/state_hash.h"

namespace rubble::app {
namespace {

const char* kHelp =
    "commands:\n"
    "  load SCENE          start a new world from a scene file\n"
    "  set key=value       change a scene key; the pile, its clock and its contact history carry\n"
    "                      over (grain keys need load; dt and quake.period a period end)\n"
    "  run N               advance N quakes, printing Psi after each (Ctrl-C: back here)\n"
    "  step N              advance N time steps\n"
    "  status              time, quake, Psi, energies, contacts, centre of mass\n"
    "  hash                FNV-1a of the grain state (bit-level reproducibility checks)\n"
    "  check               time-step limits of the current scene\n"
    "  fit                 fit Psi(n) so far\n"
    "  plot FILE           plot Psi(n) so far (.png, .svg, .pdf)\n"
    "  snap FILE [marks] [chains]\n"
    "                      picture of the pile now (orientation marks, force chains)\n"
    "  keys                every scene key and its current value\n"
    "  help, quit\n";

bool advance(ShellSession& s, const std::string& cmd, const std::string& arg) {
  char* end = nullptr;
  const long n = std::strtol(arg.c_str(), &end, 10);
  if (arg.empty() || *end != '\0' || n < 0)
    return error(cmd + " needs a non-negative count, got '" + arg + "'");
  InterruptGuard interrupt;  // Ctrl-C stops the stepping, not the shell
  sim::Status st = cmd == "run"
                       ? s.runQuakes(n, &InterruptGuard::stop(),
                                     [](const sim::SeriesRow& row) {
                                       std::printf(
                                           "quake %lld  t = %.1f s  Psi = %.4f  kinetic = %.3g J  "
                                           "contacts = %lld\n",
                                           static_cast<long long>(row.quake), row.time, row.bigPsi,
                                           row.kinetic, static_cast<long long>(row.contacts));
                                       std::fflush(stdout);
                                     })
                       : s.steps(n, &InterruptGuard::stop());
  if (!st) return error(st.error().message);
  return cmd == "run" || status(s);
}

bool dispatch(ShellSession& s, const std::string& cmd, const std::string& arg) {
  auto world = [&]() -> bool { return s.hasWorld() || error("no world: load a scene first"); };
  if (cmd == "help") return std::fputs(kHelp, stdout) >= 0;
  if (cmd == "load") {
    if (sim::Status st = s.load(arg); !st) return error(st.error().message);
    const sim::World& w = s.world();
    std::printf("world: %zu grains, dt = %g s, R_ast = %.3f (%s)\n", w.model().size(), w.dt(),
                w.rAst(), w.rAstRule().c_str());
    return true;
  }
  if (cmd == "set") {
    if (sim::Status st = s.set(arg); !st) return error(st.error().message);
    return true;
  }
  if (cmd == "run" || cmd == "step") return advance(s, cmd, arg);
  if (cmd == "status") return status(s);
  if (cmd == "hash") {
    if (!world()) return false;
    std::printf("%016llx\n", static_cast<unsigned long long>(sim::stateHash(s.world().state())));
    return true;
  }
  if (cmd == "check") {
    if (!world()) return false;
    const auto r = sim::analyzeStability(s.world().scene(), s.world().model(), s.world().rAst());
    std::printf("%s%s\n", r.table().c_str(), r.verdict().c_str());
    return true;
  }
  if (cmd == "fit") return fit(s);
  if (cmd == "plot") return plot(s, arg.empty() ? "psi.png" : arg);
  if (cmd == "keys")
    return world() && std::fputs(sim::formatScene(s.world().scene()).c_str(), stdout) >= 0;
  if (cmd == "snap") return snap(s, arg);
  return error("unknown command '" + cmd + "' (type help)");
}

int execute(const std::string& scene) {
  const bool tty = ::isatty(STDIN_FILENO) == 1;
  ShellSession session;
  int errors = 0;
  if (!scene.empty() && !dispatch(session, "load", scene)) ++errors;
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
    if (cmd == "quit" || cmd == "exit") break;
    if (!dispatch(session, cmd, arg)) ++errors;
    std::fflush(stdout);
  }
  // In batch (a script on stdin), any failed command makes the exit code say so.
  return !tty && errors > 0 ? kExitFailure : kExitOk;
}

}  // namespace

Action defineShell(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  app.footer("usage: rubble shell [SCENE]   (then type help)");
  app.add_option("SCENE", *scene, "scene file to load first");
  return [scene] { return execute(*scene); };
}

}  // namespace rubble::app
