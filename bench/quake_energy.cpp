// Report (not a benchmark): the energy one quake injects, against the field's prediction and the
// paper's prefactor. Prints a markdown table for docs/PHYSICS.md.
// Run: build/bench/quake_energy [scene.toml]   (default: assets/scenes/reference.toml)
//
// Grains at rest and out of contact gain ΔE = Σ m_i (g/R_ast) r_i² sinh²(T_S √(g/R_ast))
// (r = r0 cosh ωt during the quake); a uniform disk has Σ m r² = M R_ast²/2, so ΔE = ½ M g R_ast
// sinh², where the paper prints 3/2. The settled pile is measured too: its energy just before
// quake 1 and at the end of the quake (contacts dissipate a little during the quake).

#include <cmath>
#include <cstdio>

#include "sim/io/scene_io.h"
#include "sim/world.h"

int main(int argc, char** argv) {
  using namespace rubble::sim;
  const std::string path = argc > 1 ? argv[1] : RUBBLE_SOURCE_DIR "/assets/scenes/reference.toml";
  auto scene = loadScene(path);
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().message.c_str());
    return 2;
  }
  auto created = World::create(*scene);
  if (!created) {
    std::fprintf(stderr, "%s\n", created.error().message.c_str());
    return 2;
  }
  World& w = **created;
  while (w.step() != StepOutcome::PeriodEnd) {
  }
  const double g = scene->field.g, rAst = w.rAst(), omega = std::sqrt(g / rAst);
  const double sinh2 = std::pow(std::sinh(scene->quake.duration * omega), 2);
  double mass = 0.0, sumMr2 = 0.0;
  for (std::size_t i = 0; i < w.model().size(); ++i) {
    mass += w.model().mass[i];
    sumMr2 +=
        w.model().mass[i] * (w.state().x[i] * w.state().x[i] + w.state().y[i] * w.state().y[i]);
  }
  const double before = w.energies().total();
  while (w.time() < scene->quake.period + scene->quake.duration - 1e-9) w.step();
  // At the quake's end the field flips back: evaluate the energy in the normal field.
  Energies e = w.energies();
  const double fieldNormal = 0.5 * (g / rAst) * [&] {
    double s = 0.0;
    for (std::size_t i = 0; i < w.model().size(); ++i)
      s += w.model().mass[i] * (w.state().x[i] * w.state().x[i] + w.state().y[i] * w.state().y[i]);
    return s;
  }();
  const double after = e.kinetic() + e.contact + fieldNormal;
  std::printf("| quantity | value [J] |\n|---|---|\n");
  std::printf("| Σ m_i (g/R_ast) r_i² sinh²(T_S√(g/R_ast)), the settled pile's grains | %.2f |\n",
              (g / rAst) * sumMr2 * sinh2);
  std::printf("| ½ M g R_ast sinh² (uniform disk of radius R_ast) | %.2f |\n",
              0.5 * mass * g * rAst * sinh2);
  std::printf("| 3/2 M g R_ast sinh² (paper's prefactor) | %.2f |\n",
              1.5 * mass * g * rAst * sinh2);
  std::printf("| measured: E(end of quake 1) − E(just before it), settled pile | %.2f |\n",
              after - before);
  std::printf("\nR_ast = %.3f (%s), M = %.2f, Σ m r² / (M R_ast²) = %.3f (uniform disk: 0.5)\n",
              rAst, w.rAstRule().c_str(), mass, sumMr2 / (mass * rAst * rAst));
  return 0;
}
