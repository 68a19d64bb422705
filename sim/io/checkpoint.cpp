#include "sim/io/checkpoint.h"

#include <cstring>

#include "sim/io/scene_io.h"

namespace rubble::sim {
namespace {

constexpr char kMagic[8] = {'R', 'U', 'B', 'B', 'L', 'E', 'C', 'K'};

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void putBytes(const void* p, std::size_t n) {
    put<std::uint64_t>(n);
    out.append(static_cast<const char*>(p), n);
  }
  template <class T>
  void putVector(const std::vector<T>& v) {
    putBytes(v.data(), v.size() * sizeof(T));
  }
  std::string out;
};

class Reader {
 public:
  explicit Reader(const std::string& s) : s_(s) {}
  template <class T>
  bool get(T& v) {
    if (pos_ + sizeof v > s_.size()) return false;
    std::memcpy(&v, s_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return true;
  }
  bool getString(std::string& v) {
    std::uint64_t n;
    if (!get(n) || n > s_.size() - pos_) return false;
    v.assign(s_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  template <class T>
  bool getVector(std::vector<T>& v, std::size_t expect) {
    std::uint64_t n;
    if (!get(n) || n != expect * sizeof(T) || n > s_.size() - pos_) return false;
    v.resize(expect);
    std::memcpy(v.data(), s_.data() + pos_, n);
    pos_ += n;
    return true;
  }

 private:
  const std::string& s_;
  std::size_t pos_ = 0;
};

std::vector<std::vector<double>*> stateArrays(GrainState& s) {
  return {&s.x, &s.y, &s.vx, &s.vy, &s.angle, &s.omega, &s.fx, &s.fy, &s.torque};
}

}  // namespace

std::string encodeCheckpoint(const World& world, std::int64_t seriesRows) {
  Writer w;
  w.out.append(kMagic, sizeof kMagic);
  w.put(kCheckpointVersion);
  const std::string scene = formatScene(world.scene());
  w.putBytes(scene.data(), scene.size());
  w.put<std::int64_t>(world.period());
  w.put<std::int64_t>(world.stepInPeriod());
  w.put<std::int64_t>(world.stepsTaken());
  w.put<std::int64_t>(seriesRows);
  const std::uint64_t n = world.model().size();
  w.put(n);
  w.putVector(world.model().radius);
  w.putVector(world.model().large);
  GrainState copy = world.state();
  for (auto* v : stateArrays(copy)) w.putVector(*v);
  const std::string backend(world.backend().name());
  w.putBytes(backend.data(), backend.size());
  w.putVector(world.backend().saveHistory());
  w.put(fnv1a(w.out.data(), w.out.size()));
  return w.out;
}

Result<Checkpoint> decodeCheckpoint(const std::string& bytes, const std::string& source) {
  auto bad = [&](const std::string& why) {
    return Error{"checkpoint '" + source + "' " + why + "; delete it to start the run afresh"};
  };
  if (bytes.size() < sizeof kMagic + 12 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    return bad("is not a rubble checkpoint");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  if (fnv1a(bytes.data(), bytes.size() - sizeof stored) != stored)
    return bad("is damaged (checksum mismatch)");
  const std::string body =
      bytes.substr(sizeof kMagic, bytes.size() - sizeof kMagic - sizeof stored);
  Reader r(body);
  std::uint32_t version = 0;
  if (!r.get(version) || version != kCheckpointVersion)
    return bad("has format version " + std::to_string(version) + ", this rubble reads " +
               std::to_string(kCheckpointVersion));
  std::string sceneText, backendName;
  std::int64_t period, stepInPeriod, stepsTaken, rows;
  std::uint64_t n;
  if (!r.getString(sceneText) || !r.get(period) || !r.get(stepInPeriod) || !r.get(stepsTaken) ||
      !r.get(rows) || !r.get(n))
    return bad("is truncated");
  auto scene = parseScene(sceneText, source + " (embedded scene)");
  if (!scene) return scene.error();
  std::vector<double> radius;
  std::vector<std::uint8_t> large;
  if (!r.getVector(radius, n) || !r.getVector(large, n)) return bad("is truncated");
  GrainModel model;
  for (std::size_t i = 0; i < n; ++i)
    model.add(radius[i], large[i] != 0, scene->grains.massScale, scene->grains.inertiaScale);
  GrainState state;
  for (auto* v : stateArrays(state))
    if (!r.getVector(*v, n)) return bad("is truncated");
  const GrainState saved = state;
  std::uint64_t historySize;
  if (!r.getString(backendName) || !r.get(historySize)) return bad("is truncated");
  if (backendName != scene->backend)
    return bad("was written by backend '" + backendName + "' but its scene names '" +
               scene->backend + "'");
  // historySize was read as the length prefix; read the bytes that follow it.
  std::vector<std::uint8_t> history(historySize);
  for (auto& b : history)
    if (!r.get(b)) return bad("is truncated");
  auto world = World::create(*scene, std::move(model), std::move(state));
  if (!world) return world.error();
  Status s = (*world)->backend().restoreHistory(history);
  if (!s) return bad(s.error().message);
  GrainState& live = (*world)->mutableState();
  live.fx = saved.fx;  // the forces Verlet's next half-kick uses, exactly as they were
  live.fy = saved.fy;
  live.torque = saved.torque;
  (*world)->setClock(period, stepInPeriod, stepsTaken);
  return Checkpoint{std::move(*world), rows};
}

}  // namespace rubble::sim
