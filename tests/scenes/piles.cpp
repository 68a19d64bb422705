#include "scenes/piles.h"

#include "sim/io/scene_io.h"

namespace rubble::scenes {

sim::SceneDef smallPileScene(int n, const std::string& backend) {
  sim::SceneDef s;
  s.backend = backend;
  s.grains.nLarge = n / 5;
  s.grains.nSmall = n - n / 5;
  s.quake.period = 2.0;
  s.quake.duration = 0.2;
  s.grains.inertiaScale = 1.0;
  s.contact.mu = 0.5;
  return s;
}

sim::SceneDef quakePileScene(int n, const std::string& backend) {
  sim::SceneDef s = smallPileScene(n, backend);
  s.field.g = 9.0;
  s.quake.period = 3.0;
  s.quake.duration = 2.5;
  return s;
}

sim::Result<std::unique_ptr<sim::World>> smallPile(int n, const std::string& backend) {
  return sim::World::create(smallPileScene(n, backend));
}

sim::Result<std::unique_ptr<sim::World>> settledPile(const sim::SceneDef& scene) {
  auto world = sim::World::create(scene);
  if (!world) return world;
  for (;;) {
    const sim::StepOutcome r = (*world)->step();
    if (r == sim::StepOutcome::Failed) return sim::Error{(*world)->failure()};
    if (r == sim::StepOutcome::PeriodEnd) return world;
  }
}

sim::Result<sim::SceneDef> referenceScene() {
  return sim::loadScene(RUBBLE_SOURCE_DIR "/assets/scenes/reference.toml");
}

sim::Result<std::unique_ptr<sim::World>> referencePile(const std::string& backend) {
  auto scene = referenceScene();
  if (!scene) return scene.error();
  scene->backend = backend;
  return sim::World::create(*scene);
}

sim::Result<std::unique_ptr<sim::World>> squeezedRings(int n, double squeeze,
                                                       const std::string& backend) {
  auto scene = referenceScene();
  if (!scene) return scene.error();
  scene->backend = backend;
  scene->grains.nLarge = n / 5;
  scene->grains.nSmall = n - n / 5;
  scene->init.gap = 0.0;
  auto world = sim::World::create(*scene);
  if (!world) return world;
  sim::GrainState& s = (*world)->mutableState();
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.x[i] *= squeeze;
    s.y[i] *= squeeze;
  }
  (*world)->stateChanged();
  return world;
}

}  // namespace rubble::scenes
