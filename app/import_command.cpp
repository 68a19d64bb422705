// rubble import SOURCE --out RUN [--scene FILE [--set key=value ...]] [--label NAME] [--force]:
// frames written by another program back into a run directory (snap, movie, plot, report work
// on it). SOURCE is a deck directory from `rubble export-lammps` after LAMMPS ran it, or a
// .dump/.lammpstrj/.xyz file.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/command.h"
#include "app/options.h"
#include "sim/io/atomic_file.h"
#include "sim/io/lammps_deck.h"
#include "sim/io/path_status.h"
#include "sim/io/run_import.h"

namespace rubble::app {
namespace {

struct ImportArgs {
  std::string source, out, scene, label;
  std::vector<std::string> sets;
  bool force = false;
};

int execute(const ImportArgs& a) {
  namespace fs = std::filesystem;
  auto existing = sim::pathKind(a.out + "/series.csv");
  if (!existing) return fail("import", existing.error());
  if (*existing != sim::PathKind::Missing && !a.force)
    return fail("import", "'" + a.out + "' already holds a run (--force replaces it)", kExitUsage);
  auto source = sim::pathKind(a.source);
  if (!source) return fail("import", source.error());
  const bool deck = *source == sim::PathKind::Directory;
  std::string frames = a.source, scenePath = a.scene;
  sim::ImportSource src;
  src.backend = a.label.empty() ? (deck ? "lammps" : "import") : a.label;
  src.origin = a.source;
  if (deck) {
    frames = a.source + "/" + sim::kLammpsDump;
    if (scenePath.empty()) scenePath = a.source + "/scene.toml";
    auto dump = sim::pathKind(frames);
    if (!dump) return fail("import", dump.error());
    if (*dump == sim::PathKind::Missing)
      return fail("import",
                  "'" + a.source + "' has no " + sim::kLammpsDump +
                      " (has LAMMPS run the deck? cd there and run lmp -in " + sim::kLammpsInput +
                      ")",
                  kExitUsage);
    if (auto text = sim::readFile(a.source + "/" + sim::kLammpsSeries)) src.seriesCsv = *text;
  }
  if (scenePath.empty())
    return fail("import", "--scene FILE is required for a file (frames carry no dt, T, T_S)",
                kExitUsage);
  auto scene = loadScene(SceneArgs{scenePath, a.sets, ""});
  if (!scene) return fail("import", scene.error().message, kExitUsage);
  auto read = fs::path(frames).extension() == ".xyz" ? sim::readExtendedXyz(frames)
                                                     : sim::readLammpsDump(frames);
  if (!read) return fail("import", read.error().message, kExitUsage);
  src.frames = std::move(*read);
  if (auto s = sim::importRun(*scene, src, a.out); !s)
    return fail("import", s.error().message, kExitFailure);
  std::printf("wrote %s: %zu frames (backend label '%s'), series %s\n", a.out.c_str(),
              src.frames.size(), src.backend.c_str(),
              src.seriesCsv.empty() ? "derived from the frames" : "from the deck's series file");
  return kExitOk;
}

}  // namespace

Action defineImport(CLI::App& app) {
  auto a = std::make_shared<ImportArgs>();
  app.add_option("SOURCE", a->source, "deck directory, or a .dump/.lammpstrj/.xyz file")
      ->required();
  app.add_option("--out", a->out, "run directory to write")->required();
  app.add_option("--scene", a->scene, "scene of the frames (default: SOURCE/scene.toml of a deck)");
  app.add_option("--set", a->sets, "override a key of that scene (repeatable)");
  app.add_option("--label", a->label,
                 "backend label in pictures (default lammps for a deck, else import)");
  app.add_flag("--force", a->force, "replace a run already in RUN");
  return [a] { return execute(*a); };
}

}  // namespace rubble::app
