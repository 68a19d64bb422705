// libFuzzer target: the scene parser (sim/io/scene_io.h) on arbitrary text. Every input is
// either refused with a message or read into a scene that writes out (formatScene) and reads
// back as the same scene: the round trip a resumed run relies on (the checkpoint embeds the
// written scene). Anything else, or any crash, sanitizer report or exception, is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "sim/io/scene_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rubble::sim;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto scene = parseScene(text, "<fuzz>");
  if (!scene) {
    if (scene.error().message.empty()) std::abort();  // every refusal says why
    return 0;
  }
  auto again = parseScene(formatScene(*scene), "<written>");
  if (!again || !sceneDifferences(*scene, *again).empty()) std::abort();
  // The same text as a --set value: refused or applied, never a crash.
  SceneDef copy = *scene;
  (void)applyOverride(copy, std::string("name=") + std::string(text.substr(0, 200)));
  return 0;
}
