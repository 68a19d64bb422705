// rubble export-lammps SCENE --out DIR [--quakes N] [--dump-every K] [--set key=value ...]
// [--force]: the scene as a LAMMPS deck (in.rubble, grains.data, scene.toml) that runs rubble's
// soft model in stock LAMMPS; `rubble import DIR` reads what LAMMPS writes back.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/command.h"
#include "app/options.h"
#include "sim/io/atomic_file.h"
#include "sim/io/lammps_deck.h"
#include "sim/io/path_status.h"
#include "sim/io/scene_io.h"
#include "sim/world.h"

namespace rubble::app {
namespace {

struct ExportLammpsArgs {
  SceneArgs scene;
  std::string out;
  long long quakes = 100, dumpEvery = 1;
  bool force = false;
};

int execute(const ExportLammpsArgs& a) {
  auto scene = loadScene(a.scene);
  if (!scene) return fail("export-lammps", scene.error().message, kExitUsage);
  if (std::string why = sim::lammpsRefusal(*scene); !why.empty())
    return fail("export-lammps", why, kExitUsage);
  if (scene->backend != "soft") {
    std::printf("note: the deck runs the soft model (backend '%s' ignored)\n",
                scene->backend.c_str());
    scene->backend = "soft";
  }
  if (scene->rest.detect)
    std::printf("note: LAMMPS steps every period to its end (rest.detect has no LAMMPS form)\n");
  namespace fs = std::filesystem;
  auto existing = sim::pathKind(a.out + "/" + sim::kLammpsInput);
  if (!existing) return fail("export-lammps", existing.error());
  if (*existing != sim::PathKind::Missing && !a.force)
    return fail("export-lammps", "'" + a.out + "' already holds a deck (--force replaces it)",
                kExitUsage);
  auto world = sim::World::create(*scene);
  if (!world) return fail("export-lammps", world.error().message, kExitUsage);
  auto deck = sim::makeLammpsDeck(*scene, **world, a.quakes, a.dumpEvery);
  if (!deck) return fail("export-lammps", deck.error().message, kExitUsage);
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec)
    return fail("export-lammps", "cannot create '" + a.out + "': " + ec.message(), kExitFailure);
  const std::pair<std::string, std::string> files[] = {{sim::kLammpsData, deck->data},
                                                       {"scene.toml", sim::formatScene(*scene)},
                                                       {sim::kLammpsInput, deck->input}};
  for (const auto& [name, text] : files)
    if (auto s = sim::writeFileAtomic(a.out + "/" + name, text); !s)
      return fail("export-lammps", s.error().message, kExitFailure);
  std::printf(
      "wrote %s/{%s,%s,scene.toml}: %zu grains, %lld quakes, R_ast = %.6g m\n"
      "run:   (cd %s && lmp -in %s)       more ranks: mpirun -np 2 lmp -in %s\n"
      "then:  rubble import %s --out RUN\n",
      a.out.c_str(), sim::kLammpsInput, sim::kLammpsData, (*world)->model().size(), a.quakes,
      (*world)->rAst(), a.out.c_str(), sim::kLammpsInput, sim::kLammpsInput, a.out.c_str());
  return kExitOk;
}

}  // namespace

Action defineExportLammps(CLI::App& app) {
  auto a = std::make_shared<ExportLammpsArgs>();
  addSceneOptions(app, a->scene, false);
  app.add_option("--out", a->out, "deck directory (created)")->required();
  app.add_option("--quakes", a->quakes,
                 "quakes after the collapse (default 100; lmp -var quakes N)")
      ->check(wholeIn(0, 1LL << 30));
  app.add_option("--dump-every", a->dumpEvery, "dump the grains every K periods (default 1)")
      ->check(wholeIn(1, 1LL << 20));
  app.add_flag("--force", a->force, "replace a deck already in DIR");
  return [a] { return execute(*a); };
}

}  // namespace rubble::app
