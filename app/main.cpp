// rubble: simulate a 2D rubble-pile asteroid shaken by quakes, measure size segregation, render it.

#include <cstdio>
#include <exception>
#include <map>
#include <new>

#include "app/command.h"

namespace {

using namespace rubble::app;

const CommandDef kCommands[] = {
    {"run", "simulate a scene into a run directory", &defineRun},
    {"snap", "picture a run: a grid of snapshots (paper Fig. 2)", &defineSnap},
    {"movie", "movie of a run: H.264 MP4 or a PNG sequence", &defineMovie},
    {"check", "time-step limits of a scene and the margin of its dt", &defineCheck},
    {"plot", "plot Psi against quakes with its fit (paper Fig. 3)", &definePlot},
    {"report", "the paper's cross-run figures (Figs. 4-10) and a table", &defineReport},
    {"refit", "recompute runs' summary.json analysis with this build's fit rule", &defineRefit},
    {"export", "frames as extended XYZ, LAMMPS dump or VTK (ASE, OVITO, ParaView)", &defineExport},
    {"export-lammps", "a scene as a LAMMPS deck running rubble's model (lmp, mpirun)",
     &defineExportLammps},
    {"import", "a LAMMPS deck's output or a dump/XYZ back into a run directory", &defineImport},
    {"sweep", "parameters x seeds: local pool (--jobs N) or a Slurm array (--slurm)", &defineSweep},
    {"shell", "interactive session: load, set, run, status, fit, plot", &defineShell},
    {"keys", "list every scene key with its default and range", &defineKeys},
    {"columns", "list the series.csv columns (markdown)", &defineColumns},
    {"compare", "run backends from the same grains and compare them", &defineCompare},
    {"view", "browser view of runs or a live world (local server, token URL)", &defineView},
};

}  // namespace

int main(int argc, char** argv) {
  setInvocation(argc, argv);
  CLI::App app{
      "rubble: a 2D rubble-pile asteroid shaken by quakes, its size segregation, "
      "pictures and movies"};
  app.set_version_flag("--version", "rubble " RUBBLE_VERSION);
  app.require_subcommand(1);
  std::map<const CLI::App*, Action> actions;
  for (const CommandDef& c : kCommands) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    actions[sub] = c.define(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Every bad command line is a usage error (exit 2), named by its command.
    std::string where = "rubble";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    std::fprintf(stderr, "%s: %s (see %s --help)\n", where.c_str(), e.what(), where.c_str());
    return kExitUsage;
  }
  const CLI::App* command = app.get_subcommands().front();
  // The last line of defence: every input a user controls is checked and answered with a
  // message, but an exception that still escapes (a bug, or memory running out) must end as a
  // message and exit 1, never as an abort with a core dump.
  try {
    return actions.at(command)();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "rubble %s: out of memory (rubble check SCENE estimates what a run needs)\n",
                 command->get_name().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rubble %s: internal error: %s (please report it with the command line)\n",
                 command->get_name().c_str(), e.what());
  }
  return kExitFailure;
}
