// rubble shell [SCENE]: an interactive session around one World (app/shell_session.h). On a
// terminal it is a readline prompt (editing, history, Tab completion: app/line_editor.h); else
// it reads commands from stdin (a script piped in), so everything it does can be replayed in
// batch.

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "app/command.h"
#include "app/line_editor.h"
#include "app/options.h"
#include "app/shell_session.h"
#include "app/shell_views.h"
#include "app/view_attach.h"
#include "app/world_movie.h"
#include "sim/io/scene_io.h"
#include "sim/stability.h"
#include "sim/state_hash.h"

namespace rubble::app {
namespace {

const char* kHelp =
    "commands (Tab completes commands, scene keys and file names; Up/Down recall history):\n"
    "  load SCENE          start a new world from a scene file\n"
    "  set key=value       change a scene key; the pile, its clock and its contact history carry\n"
    "                      over (grain keys need load; dt and quake.period a period end)\n"
    "  backend soft|box2d  the same grains under another backend (at a period start or end)\n"
    "  run N               advance N quakes, printing Psi after each (Ctrl-C: back here, the\n"
    "                      pile as it was then)\n"
    "  step N              advance N time steps\n"
    "  status              time, quake, Psi, energies, contacts, centre of mass\n"
    "  hash                FNV-1a of the grain state (bit-level reproducibility checks)\n"
    "  check               time-step limits of the current scene\n"
    "  fit                 fit Psi(n) so far\n"
    "  plot FILE           plot Psi(n) so far (.png, .svg, .pdf)\n"
    "  snap FILE [marks] [chains]\n"
    "                      picture of the pile now (orientation marks, force chains)\n"
    "  record start FILE.mp4 [FPS] | record stop\n"
    "                      a movie frame at every period end (and after every step) meanwhile;\n"
    "                      without FPS, 10/s, slower for a short one (each frame seen)\n"
    "  checkpoint FILE     the state now as a checkpoint file\n"
    "  save DIR            a run directory (at a period end) for rubble run --resume --out DIR\n"
    "  view [PORT]         serve the world to a browser (rubble view's page), updated as it runs\n"
    "  keys                every scene key and its current value\n"
    "  help, quit\n";

// What the session has attached: a browser view, a movie being recorded.
struct Attached {
  std::unique_ptr<ShellView> view;
  std::unique_ptr<WorldMovie> movie;
  std::string moviePath;

  // After the world moved: the page and the movie see it.
  bool show(const ShellSession& s, const sim::SeriesRow* row) {
    if (view) view->publish(s.world(), row);
    if (!movie) return true;
    if (sim::Status st = movie->add(s.world()); !st) {
      movie.reset();
      return error("record: " + st.error().message + " (recording stopped)");
    }
    return true;
  }
};

bool advance(ShellSession& s, Attached& a, const std::string& cmd, const std::string& arg) {
  char* end = nullptr;
  const long n = std::strtol(arg.c_str(), &end, 10);
  if (arg.empty() || *end != '\0' || n < 0)
    return error(cmd + " needs a non-negative count, got '" + arg + "'");
  InterruptGuard interrupt;  // Ctrl-C stops the stepping, not the shell
  bool shown = true;
  sim::Status st = cmd == "run"
                       ? s.runQuakes(n, &InterruptGuard::stop(),
                                     [&](const sim::SeriesRow& row) {
                                       std::printf(
                                           "quake %lld  t = %.1f s  Psi = %.4f  kinetic = %.3g J  "
                                           "contacts = %lld\n",
                                           static_cast<long long>(row.quake), row.time, row.bigPsi,
                                           row.kinetic, static_cast<long long>(row.contacts));
                                       std::fflush(stdout);
                                       shown = a.show(s, &row) && shown;
                                     })
                       : s.steps(n, &InterruptGuard::stop());
  const bool interrupted = InterruptGuard::stop().load();
  InterruptGuard::clear();
  if (cmd == "step" && s.hasWorld()) shown = a.show(s, nullptr) && shown;
  if (!st) {
    if (interrupted) {
      std::printf("interrupted at t = %.3f s (quake %lld); the pile is as it was then\n",
                  s.world().time(), static_cast<long long>(s.world().period()));
      return true;  // the user asked for it: not a failed command
    }
    return error(st.error().message);
  }
  return (cmd == "run" || status(s)) && shown;
}

bool record(ShellSession& s, Attached& a, const std::string& arg) {
  std::istringstream in(arg);
  std::string verb, path;
  int fps = 0;  // chosen at the end: a short recording holds its frames (startWorldMovie)
  in >> verb >> path;
  if (verb == "stop") {
    if (!a.movie) return error("record: not recording");
    const std::int64_t frames = a.movie->frames();
    const sim::Status st = a.movie->finish();
    const int fps = a.movie->fps();
    a.movie.reset();
    if (!st) return error("record: " + st.error().message);
    std::printf("wrote %s (%lld frames at %d frames/s: %.1f s)\n", a.moviePath.c_str(),
                static_cast<long long>(frames), fps, static_cast<double>(frames) / fps);
    return true;
  }
  if (verb != "start" || path.empty())
    return error("record start FILE.mp4 [FPS] | record stop, got '" + arg + "'");
  if (in >> fps) {
    if (fps < 1 || fps > 240) return error("record: FPS must be 1..240");
  } else {
    fps = 0;
  }
  if (a.movie) return error("record: already recording " + a.moviePath + " (record stop first)");
  if (!s.hasWorld()) return error("no world: load a scene first");
  auto movie = startWorldMovie(path, 1280, 720, fps);
  if (!movie) return error("record: " + movie.error().message);
  a.movie = std::move(*movie);
  a.moviePath = path;
  std::printf("recording %s: a frame at every period end and after every step\n", path.c_str());
  return a.show(s, nullptr);
}

bool attachView(ShellSession& s, Attached& a, const std::string& arg) {
  if (a.view) {
    std::printf("%s\n", a.view->url().c_str());
    return true;
  }
  ViewListen listen;
  if (!arg.empty()) {
    char* end = nullptr;
    listen.port = static_cast<int>(std::strtol(arg.c_str(), &end, 10));
    if (*end != '\0' || listen.port < 0 || listen.port > 65535)
      return error("view [PORT]: a port 0..65535, got '" + arg + "'");
  }
  auto v = startShellView(listen);
  if (!v) return error("view: " + v.error().message);
  a.view = std::move(*v);
  const std::string url = a.view->url();
  const std::size_t colon = url.rfind(':');
  std::printf("%s", viewBanner(url, listen.host, std::stoi(url.substr(colon + 1))).c_str());
  std::printf("the page follows this shell's world: run and step here, watch there\n");
  return !s.hasWorld() || a.show(s, nullptr);
}

bool dispatch(ShellSession& s, Attached& a, const std::string& cmd, const std::string& arg) {
  auto world = [&]() -> bool { return s.hasWorld() || error("no world: load a scene first"); };
  if (cmd == "help") return std::fputs(kHelp, stdout) >= 0;
  if (cmd == "load") {
    if (sim::Status st = s.load(arg); !st) return error(st.error().message);
    const sim::World& w = s.world();
    std::printf("world: %zu grains, dt = %g s, R_ast = %.3f (%s)\n", w.model().size(), w.dt(),
                w.rAst(), w.rAstRule().c_str());
    if (a.view) a.view->reset();
    return a.show(s, nullptr);
  }
  if (cmd == "set" || cmd == "backend") {
    if (sim::Status st = s.set(cmd == "set" ? arg : "backend=" + arg); !st)
      return error(st.error().message);
    if (cmd == "backend") std::printf("backend %s, same grains\n", arg.c_str());
    return true;
  }
  if (cmd == "run" || cmd == "step") return advance(s, a, cmd, arg);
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
  if (cmd == "record") return record(s, a, arg);
  if (cmd == "checkpoint" || cmd == "save") {
    if (arg.empty()) return error(cmd + " needs a " + (cmd == "save" ? "DIR" : "FILE"));
    const sim::Status st = cmd == "save" ? s.save(arg) : s.checkpoint(arg);
    if (!st) return error(st.error().message);
    std::printf("wrote %s%s\n", arg.c_str(),
                cmd == "save" ? " (continue with rubble run --resume --out DIR --quakes N)" : "");
    return true;
  }
  if (cmd == "view") return attachView(s, a, arg);
  return error("unknown command '" + cmd + "' (type help)");
}

int execute(const std::string& scene) {
  const bool tty = ::isatty(STDIN_FILENO) == 1;
  ShellSession session;
  Attached attached;
  int errors = 0;
  if (!scene.empty() && !dispatch(session, attached, "load", scene)) ++errors;
  std::unique_ptr<LineEditor> editor;
  if (tty) {
    editor = std::make_unique<LineEditor>(defaultHistoryFile());
    std::printf("rubble shell: type help for the commands\n");
  }
  while (true) {
    std::string line;
    if (editor) {
      auto got = editor->read("rubble> ");
      if (!got) {
        std::printf("\n");
        break;
      }
      line = *got;
    } else if (!std::getline(std::cin, line)) {
      break;
    }
    std::istringstream in(line);
    std::string cmd, arg;
    in >> cmd;
    std::getline(in >> std::ws, arg);
    while (!arg.empty() && (arg.back() == ' ' || arg.back() == '\t')) arg.pop_back();
    if (cmd.empty() || cmd[0] == '#') continue;
    if (cmd == "quit" || cmd == "exit") break;
    if (!dispatch(session, attached, cmd, arg)) ++errors;
    std::fflush(stdout);
  }
  if (attached.movie) dispatch(session, attached, "record", "stop");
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
