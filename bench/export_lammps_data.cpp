// Writes a scene's initial grains (the ring placement rubble starts from) as a LAMMPS data file
// for atom_style sphere, so that LAMMPS can run the same pile side by side (bench/lammps/).
// Run: build/bench/export_lammps_data SCENE OUT.data   (prints R_ast and the field gain)

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/io/scene_io.h"
#include "sim/world.h"

int main(int argc, char** argv) {
  using namespace rubble::sim;
  if (argc != 3) {
    std::fprintf(stderr, "usage: export_lammps_data SCENE OUT.data\n");
    return 2;
  }
  auto scene = loadScene(argv[1]);
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().message.c_str());
    return 2;
  }
  auto world = World::create(*scene);
  if (!world) {
    std::fprintf(stderr, "%s\n", world.error().message.c_str());
    return 2;
  }
  const GrainModel& m = (*world)->model();
  const GrainState& s = (*world)->state();
  double extent = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i)
    extent = std::max(extent, std::hypot(s.x[i], s.y[i]) + m.radius[i]);
  FILE* out = std::fopen(argv[2], "w");
  if (!out) {
    std::perror(argv[2]);
    return 1;
  }
  std::fprintf(out, "rubble initial grains of scene '%s'\n\n%zu atoms\n1 atom types\n\n",
               scene->name.c_str(), m.size());
  const double box = 4.0 * extent;  // room for the quakes; LAMMPS boundary s s p shrink-wraps
  std::fprintf(out,
               "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n",
               -box, box, -box, box);
  // atom-ID atom-type diameter density x y z; density as mass per disc area (LAMMPS 2d discs).
  for (std::size_t i = 0; i < m.size(); ++i)
    std::fprintf(out, "%zu 1 %.17g %.17g %.17g %.17g 0\n", i + 1, 2.0 * m.radius[i],
                 m.mass[i] / (std::numbers::pi * m.radius[i] * m.radius[i]), s.x[i], s.y[i]);
  std::fclose(out);
  std::printf("r_ast %.17g\ng %.17g\n", (*world)->rAst(), scene->field.g);
  return 0;
}
