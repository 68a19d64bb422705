// The explicit backend table: name → factory. No static self-registration.

#include <string>

#include "sim/backend.h"
#include "sim/backends/soft/soft_backend.h"
#ifdef RUBBLE_HAVE_BOX2D
#include "sim/backends/box2d/box2d_backend.h"
#endif

namespace rubble::sim {

const std::vector<BackendInfo>& backendTable() {
  static const std::vector<BackendInfo> table = {
      {"soft", "soft-sphere DEM, the paper's model (velocity Verlet at dt)",
       &soft::createSoftBackend, [](const SceneDef& s) { return s.dt; }, &velocityVerletLimits, ""},
#ifdef RUBBLE_HAVE_BOX2D
      {"box2d", "Box2D 2.4 rigid contacts, cross-check (step box2d.dt)", &box2d::createBox2dBackend,
       [](const SceneDef& s) { return s.box2d.dt; }, nullptr, ""},
#else
      {"box2d", "Box2D 2.4 rigid contacts, cross-check (step box2d.dt)", nullptr,
       [](const SceneDef& s) { return s.box2d.dt; }, nullptr,
       "this rubble was built without Box2D (install libbox2d-dev and rebuild with "
       "-DRUBBLE_WITH_BOX2D=ON)"},
#endif
  };
  return table;
}

const BackendInfo* findBackend(std::string_view name) {
  for (const BackendInfo& b : backendTable())
    if (name == b.name) return &b;
  return nullptr;
}

Result<std::unique_ptr<Backend>> createBackend(const SceneDef& scene) {
  const BackendInfo* info = findBackend(scene.backend);
  if (!info) {
    std::string names;
    for (const BackendInfo& b : backendTable())
      names += (names.empty() ? "" : ", ") + std::string(b.name);
    return Error{"unknown backend '" + scene.backend + "' (known: " + names + ")"};
  }
  if (!info->create)
    return Error{"backend '" + scene.backend + "' is not available: " + info->missingReason};
  return info->create(scene);
}

}  // namespace rubble::sim
