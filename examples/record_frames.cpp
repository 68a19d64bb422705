// record_frames: the rubble library from C++ in one file, after MuJoCo's sample/record.cc: load
// a scene, step its World, render the pile off-screen (OSMesa, no display), write PNGs.
//
//   record_frames SCENE OUT_DIR [QUAKES] [SIZE]
//
// writes OUT_DIR/frame_000.png (the collapsed pile) … frame_QQQ.png (after QUAKES quakes), SIZE
// pixels a side. Built and run by ctest (examples.record_frames), which compares the last frame
// of the paper's reference scene after one quake with record_frames.png beside this file.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/pictures.h"
#include "sim/io/scene_io.h"
#include "sim/world.h"

using namespace rubble;

namespace {

int die(const std::string& message) {
  std::fprintf(stderr, "record_frames: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return die("usage: record_frames SCENE OUT_DIR [QUAKES] [SIZE]");
  const std::string outDir = argv[2];
  const long quakes = argc > 3 ? std::strtol(argv[3], nullptr, 10) : 2;
  const int size = argc > 4 ? static_cast<int>(std::strtol(argv[4], nullptr, 10)) : 512;

  // 1. The scene (every default filled in) and its World on the paper's rings.
  auto scene = sim::loadScene(argv[1]);
  if (!scene) return die(scene.error().message);
  auto world = sim::World::create(*scene);
  if (!world) return die(world.error().message);

  // 2. The off-screen renderer and the look of the pictures (colormap, colour bar, overlays).
  auto renderer = render::Renderer::create();
  if (!renderer) return die(renderer.error().message);
  auto look = render::defaultLook();
  if (!look) return die(look.error().message);
  look->style.panelSize = size;
  std::filesystem::create_directories(outDir);

  // 3. Step; at every period end (just before the next quake) draw the pile and write it.
  while (true) {
    const sim::StepOutcome r = (*world)->step();
    if (r == sim::StepOutcome::Failed) return die((*world)->failure());
    if (r != sim::StepOutcome::PeriodEnd) continue;
    if (sim::Status s = render::renderWorld(**renderer, **world, *look); !s)
      return die(s.error().message);
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%03lld.png",
                  static_cast<long long>((*world)->period()));
    if (sim::Status s = render::writePng(outDir + name, (*renderer)->image(), look->png); !s)
      return die(s.error().message);
    std::printf("%s%s  t = %.1f s\n", outDir.c_str(), name, (*world)->time());
    if ((*world)->period() >= quakes) return 0;
  }
}
