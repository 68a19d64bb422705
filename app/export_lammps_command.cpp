// rubble export-lammps SCENE --out DIR [--quakes N] [--dump-every K] [--set key=value ...]
// [--force]: the scene as a LAMMPS deck (in.rubble, grains.data, scene.toml) that runs rubble's
// soft model in stock LAMMPS; `rubble import DIR` reads what LAMMPS writes back.

#include <cstdio>
#include <filesystem>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/scene_args.h"
#include "sim/io/atomic_file.h"
#include "sim/io/lammps_deck.h"
#include "sim/io/scene_io.h"
#include "sim/world.h"

namespace rubble::app {
namespace {

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "rubble export-lammps: %s\n", message.c_str());
  return code;
}

}  // namespace

int exportLammpsCommand(const std::vector<std::string>& argv) {
  const std::vector<OptionSpec> specs = {
      {"out", true, false, "deck directory (created)"},
      {"quakes", true, false, "quakes after the collapse (default 100; lmp -var quakes N later)"},
      {"dump-every", true, false, "dump the grains every K periods (default 1)"},
      {"set", true, true, "override a scene key (repeatable)"},
      {"force", false, false, "replace a deck already in DIR"},
      {"help", false, false, "show this help"},
  };
  Args args;
  if (auto exit = parseCommand("export-lammps", specs, argv,
                               "usage: rubble export-lammps SCENE --out DIR [options]\n", args))
    return *exit;
  if (args.positional.size() != 1) return fail("expected one SCENE file (see --help)", kExitUsage);
  if (!args.has("out")) return fail("--out DIR is required", kExitUsage);
  auto quakes = args.getInt("quakes", 100, 0, 1LL << 30);
  auto every = args.getInt("dump-every", 1, 1, 1LL << 30);
  if (!quakes || !every) return fail((!quakes ? quakes : every).error().message, kExitUsage);
  auto scene = loadSceneWithOverrides(args.positional[0], args.all("set"));
  if (!scene) return fail(scene.error().message, kExitUsage);
  if (std::string why = sim::lammpsRefusal(*scene); !why.empty()) return fail(why, kExitUsage);
  if (scene->backend != "soft") {
    std::printf("note: the deck runs the soft model (backend '%s' ignored)\n",
                scene->backend.c_str());
    scene->backend = "soft";
  }
  if (scene->rest.detect)
    std::printf("note: LAMMPS steps every period to its end (rest.detect has no LAMMPS form)\n");
  const std::string dir = args.get("out");
  namespace fs = std::filesystem;
  if (fs::exists(fs::path(dir) / sim::kLammpsInput) && !args.has("force"))
    return fail("'" + dir + "' already holds a deck (use --force to replace it)", kExitUsage);
  auto world = sim::World::create(*scene);
  if (!world) return fail(world.error().message, kExitUsage);
  auto deck = sim::makeLammpsDeck(*scene, **world, *quakes, *every);
  if (!deck) return fail(deck.error().message, kExitUsage);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fail("cannot create '" + dir + "': " + ec.message(), kExitFailure);
  for (const auto& [name, text] :
       {std::pair<std::string, const std::string*>{sim::kLammpsData, &deck->data},
        {"scene.toml", nullptr},
        {sim::kLammpsInput, &deck->input}}) {
    const std::string body = text ? *text : sim::formatScene(*scene);
    if (auto s = sim::writeFileAtomic(dir + "/" + name, body); !s)
      return fail(s.error().message, kExitFailure);
  }
  std::printf(
      "wrote %s/{%s,%s,scene.toml}: %zu grains, %lld quakes, R_ast = %.6g m\n"
      "run:   (cd %s && lmp -in %s)       more ranks: mpirun -np 2 lmp -in %s\n"
      "then:  rubble import %s --out RUN\n",
      dir.c_str(), sim::kLammpsInput, sim::kLammpsData, (*world)->model().size(),
      static_cast<long long>(*quakes), (*world)->rAst(), dir.c_str(), sim::kLammpsInput,
      sim::kLammpsInput, dir.c_str());
  return kExitOk;
}

}  // namespace rubble::app
