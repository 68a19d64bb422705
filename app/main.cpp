// rubble: simulate a 2D rubble-pile asteroid shaken by quakes, measure size segregation, render it.

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/commands.h"

namespace {

struct Command {
  const char* name;
  rubble::app::CommandFn fn;
  const char* summary;
};

const Command kCommands[] = {
    {"run", &rubble::app::runCommand, "simulate a scene into a run directory"},
    {"snap", &rubble::app::snapCommand, "picture a run: a grid of snapshots (paper Fig. 2)"},
    {"movie", &rubble::app::movieCommand, "movie of a run: H.264 MP4 or a PNG sequence"},
    {"check", &rubble::app::checkCommand, "time-step limits of a scene and the margin of its dt"},
    {"plot", &rubble::app::plotCommand, "plot Psi against quakes with its fit (paper Fig. 3)"},
    {"report", &rubble::app::reportCommand,
     "the paper's cross-run figures (Figs. 4-10) and a table"},
    {"export", &rubble::app::exportCommand,
     "frames as extended XYZ, LAMMPS dump or VTK (ASE, OVITO, ParaView)"},
    {"export-lammps", &rubble::app::exportLammpsCommand,
     "a scene as a LAMMPS deck running rubble's model (lmp, mpirun)"},
    {"import", &rubble::app::importCommand,
     "a LAMMPS deck's output or a dump/XYZ back into a run directory"},
    {"sweep", &rubble::app::sweepCommand,
     "parameters x seeds: local pool (--jobs N) or a Slurm array (--slurm)"},
    {"shell", &rubble::app::shellCommand, "interactive session: load, set, run, status, fit, plot"},
    {"keys", &rubble::app::keysCommand, "list every scene key with its default and range"},
    {"columns", &rubble::app::columnsCommand, "list the series.csv columns (markdown)"},
    {"compare", &rubble::app::compareCommand, "run backends from the same grains and compare them"},
};

void usage(std::FILE* out) {
  std::fprintf(out, "usage: rubble COMMAND [args]   (rubble COMMAND --help for its options)\n\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %-13s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "help")) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? rubble::app::kExitUsage : rubble::app::kExitOk;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("rubble %s\n", RUBBLE_VERSION);
    return 0;
  }
  const std::vector<std::string> rest(argv + 2, argv + argc);
  for (const Command& c : kCommands)
    if (!std::strcmp(argv[1], c.name)) return c.fn(rest);
  std::fprintf(stderr, "rubble: unknown command '%s'\n\n", argv[1]);
  usage(stderr);
  return rubble::app::kExitUsage;
}
