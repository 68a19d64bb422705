#include "sim/io/checkpoint.h"

#include <cstring>

#include "sim/io/binary_codec.h"
#include "sim/io/scene_io.h"
#include "sim/placement.h"
#include "sim/state_hash.h"

namespace rubble::sim {
namespace {

constexpr char kMagic[8] = {'R', 'U', 'B', 'B', 'L', 'E', 'C', 'K'};
constexpr std::size_t kContactBytes = 2 * sizeof(std::uint32_t) + sizeof(double);

std::vector<std::vector<double>*> stateArrays(GrainState& s) {
  return {&s.x, &s.y, &s.vx, &s.vy, &s.angle, &s.omega, &s.fx, &s.fy, &s.torque};
}

void putCounters(ByteWriter& w, const ContactTotals& t) {
  w.put(t.contacts);
  w.put(t.sliding);
  w.put(t.contactSteps);
  w.put(t.slidingSteps);
  w.put(t.maxOverlapRatio);
  w.put(t.worstI);
  w.put(t.worstJ);
}

bool getCounters(ByteReader& r, ContactTotals& t) {
  return r.get(t.contacts) && r.get(t.sliding) && r.get(t.contactSteps) && r.get(t.slidingSteps) &&
         r.get(t.maxOverlapRatio) && r.get(t.worstI) && r.get(t.worstJ);
}

}  // namespace

std::string encodeCheckpoint(const World& world, std::int64_t seriesRows) {
  WorldState state = world.save();
  ByteWriter w;
  w.putRaw(kMagic, sizeof kMagic);
  w.put(kCheckpointVersion);
  w.putBlob(formatScene(world.scene()));
  w.put(seriesRows);
  const WorldClock& c = state.clock;
  w.put(c.period);
  w.put(c.stepInPeriod);
  w.put(c.stepsTaken);
  w.put(c.integratedInPeriod);
  w.put<std::uint8_t>(c.skippedRest ? 1 : 0);
  const std::uint64_t n = world.model().size();
  w.put(n);
  w.putArray(world.model().radius);
  w.putArray(world.model().large);
  for (auto* v : stateArrays(state.grains)) w.putArray(*v);
  w.putBlob(std::string(world.backend().name()));
  w.put<std::uint64_t>(state.contacts.size());
  for (const ContactHistoryEntry& e : state.contacts) {
    w.put(e.i);
    w.put(e.j);
    w.put(e.xi);
  }
  putCounters(w, state.counters);
  w.putChecksum();
  return std::move(w.bytes());
}

Result<Checkpoint> decodeCheckpoint(const std::string& bytes, const std::string& source) {
  auto bad = [&](const std::string& why) {
    return Error{"checkpoint '" + source + "' " + why + "; delete it to start the run afresh"};
  };
  constexpr std::size_t kChecksum = sizeof(std::uint64_t);
  if (bytes.size() < sizeof kMagic + sizeof kCheckpointVersion + kChecksum ||
      std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    return bad("is not a rubble checkpoint");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - kChecksum, kChecksum);
  if (fnv1a(bytes.data(), bytes.size() - kChecksum) != stored)
    return bad("is damaged (checksum mismatch)");
  ByteReader r(bytes.data() + sizeof kMagic, bytes.size() - sizeof kMagic - kChecksum);
  std::uint32_t version = 0;
  if (!r.get(version) || version != kCheckpointVersion)
    return bad("has format version " + std::to_string(version) + ", this rubble reads " +
               std::to_string(kCheckpointVersion));
  std::string sceneText, backendName;
  std::int64_t rows = 0;
  WorldState state;
  WorldClock& c = state.clock;
  std::uint8_t skipped = 0;
  std::uint64_t n = 0;
  if (!r.getBlob(sceneText) || !r.get(rows) || !r.get(c.period) || !r.get(c.stepInPeriod) ||
      !r.get(c.stepsTaken) || !r.get(c.integratedInPeriod) || !r.get(skipped) || !r.get(n))
    return bad("is truncated");
  c.skippedRest = skipped != 0;
  auto scene = parseScene(sceneText, source + " (embedded scene)");
  if (!scene) return scene.error();
  std::vector<double> radius;
  std::vector<std::uint8_t> large;
  if (!r.getArray(radius, n) || !r.getArray(large, n)) return bad("is truncated");
  GrainModel model;
  for (std::size_t i = 0; i < n; ++i)
    addGrain(model, *scene, radius[i], large[i] != 0);
  for (auto* v : stateArrays(state.grains))
    if (!r.getArray(*v, n)) return bad("is truncated");
  std::uint64_t contacts = 0;
  if (!r.getBlob(backendName, 64) || !r.get(contacts)) return bad("is truncated");
  if (backendName != scene->backend)
    return bad("was written by backend '" + backendName + "' but its scene names '" +
               scene->backend + "'");
  if (contacts > r.remaining() / kContactBytes) return bad("is truncated");
  state.contacts.resize(contacts);
  for (ContactHistoryEntry& e : state.contacts)
    if (!r.get(e.i) || !r.get(e.j) || !r.get(e.xi)) return bad("is truncated");
  if (!getCounters(r, state.counters)) return bad("is truncated");
  auto world = World::fromState(*scene, std::move(model), state);
  if (!world) return bad(world.error().message);
  return Checkpoint{std::move(*world), rows};
}

}  // namespace rubble::sim
