// rubble import SOURCE --out RUN [--scene FILE] [--label NAME] [--force]: frames written by
// another program back into a run directory (snap, movie, plot, report work on it). SOURCE is a
// deck directory from `rubble export-lammps` after LAMMPS ran it, or a .dump/.lammpstrj/.xyz.

#include <cstdio>
#include <filesystem>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/scene_args.h"
#include "sim/io/atomic_file.h"
#include "sim/io/lammps_deck.h"
#include "sim/io/run_import.h"

namespace rubble::app {
namespace {

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "rubble import: %s\n", message.c_str());
  return code;
}

}  // namespace

int importCommand(const std::vector<std::string>& argv) {
  const std::vector<OptionSpec> specs = {
      {"out", true, false, "run directory to write"},
      {"scene", true, false, "scene of the frames (default: SOURCE/scene.toml of a deck)"},
      {"set", true, true, "override a key of that scene (repeatable)"},
      {"label", true, false, "backend label in pictures (default lammps for a deck, else import)"},
      {"force", false, false, "replace a run already in RUN"},
      {"help", false, false, "show this help"},
  };
  Args args;
  if (auto exit = parseCommand("import", specs, argv,
                               "usage: rubble import DECK_DIR|FILE.dump|FILE.xyz --out RUN "
                               "[--scene FILE]\n",
                               args))
    return *exit;
  if (args.positional.size() != 1)
    return fail("expected one SOURCE: a deck directory or a dump/XYZ file", kExitUsage);
  if (!args.has("out")) return fail("--out RUN is required", kExitUsage);
  namespace fs = std::filesystem;
  const std::string source = args.positional[0];
  const std::string out = args.get("out");
  if (fs::exists(fs::path(out) / "series.csv") && !args.has("force"))
    return fail("'" + out + "' already holds a run (use --force to replace it)", kExitUsage);
  const bool deck = fs::is_directory(source);
  std::string framesPath = source, scenePath = args.get("scene");
  sim::ImportSource src;
  src.backend = args.get("label", deck ? "lammps" : "import");
  src.origin = source;
  if (deck) {
    framesPath = source + "/" + sim::kLammpsDump;
    if (scenePath.empty()) scenePath = source + "/scene.toml";
    if (!fs::exists(framesPath))
      return fail("'" + source + "' has no " + sim::kLammpsDump +
                      " (has LAMMPS run the deck? cd there and run lmp -in in.rubble)",
                  kExitUsage);
    if (auto text = sim::readFile(source + "/" + sim::kLammpsSeries)) src.seriesCsv = *text;
  }
  if (scenePath.empty())
    return fail("--scene FILE is required for a file (the frames do not carry dt, T, T_S)",
                kExitUsage);
  auto scene = loadSceneWithOverrides(scenePath, args.all("set"));
  if (!scene) return fail(scene.error().message, kExitUsage);
  const std::string ext = fs::path(framesPath).extension().string();
  auto frames = ext == ".xyz" ? sim::readExtendedXyz(framesPath) : sim::readLammpsDump(framesPath);
  if (!frames) return fail(frames.error().message, kExitUsage);
  src.frames = std::move(*frames);
  if (auto s = sim::importRun(*scene, src, out); !s) return fail(s.error().message, kExitFailure);
  std::printf("wrote %s: %zu frames (backend label '%s'), series %s\n", out.c_str(),
              src.frames.size(), src.backend.c_str(),
              src.seriesCsv.empty() ? "derived from the frames" : "from the deck's series file");
  return kExitOk;
}

}  // namespace rubble::app
