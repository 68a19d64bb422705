#include "sim/io/run_import.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "sim/analysis/angular_modes.h"
#include "sim/analysis/series.h"
#include "sim/io/atomic_file.h"
#include "sim/io/scene_io.h"
#include "sim/io/series_csv.h"
#include "sim/io/trajectory.h"
#include "sim/observables.h"
#include "sim/placement.h"
#include "sim/world.h"

namespace rubble::sim {
namespace {

struct Column {
  const char* name;  // a series.csv column (sim/series.cpp)
  std::function<double(const SeriesRow&)> get;
  bool integer;
};

// series.csv with only the columns the source measured: readers take any subset of columns
// (parseSeriesCsv), and a column that is absent is never mistaken for a measured zero.
std::string subsetCsv(const std::vector<SeriesRow>& rows, const std::vector<Column>& cols) {
  std::string out;
  for (const Column& c : cols) out += (out.empty() ? "" : ",") + std::string(c.name);
  out += '\n';
  char buf[64];
  for (const SeriesRow& r : rows) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double v = cols[k].get(r);
      if (cols[k].integer)
        std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(std::llround(v)));
      else
        std::snprintf(buf, sizeof buf, "%.17g", v);
      out += (k ? "," : "") + std::string(buf);
    }
    out += '\n';
  }
  return out;
}

GrainState stateOf(const ImportedFrame& f) {
  GrainState s;
  s.resize(f.size());
  s.x = f.x;
  s.y = f.y;
  if (!f.vx.empty()) {
    s.vx = f.vx;
    s.vy = f.vy;
  }
  if (!f.omega.empty()) s.omega = f.omega;
  if (!f.angle.empty()) s.angle = f.angle;
  return s;
}

}  // namespace

Status importRun(const SceneDef& scene, const ImportSource& src, const std::string& dir) {
  if (src.frames.empty()) return Error{"nothing to import: no frame"};
  auto world = World::create(scene);
  if (!world) return world.error();
  const std::size_t n = src.frames.front().size();
  if (n != (*world)->model().size())
    return Error{"the frames hold " + std::to_string(n) + " grains, the scene " +
                 std::to_string((*world)->model().size()) + " (wrong --scene?)"};
  GrainModel model;
  for (std::size_t i = 0; i < n; ++i)
    addGrain(model, scene, src.frames.front().radius[i], src.frames.front().large[i] != 0);
  const std::int64_t S = (*world)->stepsPerPeriod();
  const double dt = (*world)->dt();

  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{"cannot create '" + dir + "': " + ec.message()};

  // Frames → trajectory.bin, on rubble's clock: step k is period k / S, k % S steps in; a
  // period end (k = (q + 1) S) belongs to quake q, as rubble records it.
  TrajectoryHeader header;
  header.pile.scene = scene.name;
  header.pile.backend = src.backend;
  header.pile.rAst = (*world)->rAst();
  header.pile.quakePeriod = scene.quake.period;
  header.pile.quakeDuration = scene.quake.duration;
  header.pile.radius = model.radius;
  header.pile.large = model.large;
  header.dt = dt;
  header.stepsPerPeriod = S;
  auto writer = TrajectoryWriter::create(dir + "/trajectory.bin", header);
  if (!writer) return writer.error();
  std::vector<SeriesRow> derived;
  const ImportedFrame* previous = nullptr;
  bool consecutive = true, velocities = true;
  for (const ImportedFrame& f : src.frames) {
    if (f.size() != n)
      return Error{"a frame at step " + std::to_string(f.step) + " holds " +
                   std::to_string(f.size()) + " grains, the first " + std::to_string(n)};
    const GrainState s = stateOf(f);
    Snapshot snap;
    snap.periodEnd = f.step > 0 && f.step % S == 0;
    snap.quake = snap.periodEnd ? f.step / S - 1 : f.step / S;
    snap.stepInPeriod = snap.periodEnd ? S : f.step % S;
    snap.time = static_cast<double>(f.step) * dt;
    snap.bigPsi = normalizedPsi(model, s);
    snap.x = f.x;
    snap.y = f.y;
    snap.angle = f.angle.empty() ? std::vector<double>(n, 0.0) : f.angle;
    for (double& a : snap.angle) a = std::fmod(std::fmod(a, 2 * M_PI) + 2 * M_PI, 2 * M_PI);
    if (auto st = writer->append(snap); !st) return st;
    if (!snap.periodEnd) continue;
    SeriesRow row;
    row.quake = snap.quake;
    row.time = snap.time;
    row.psi = segregationPsi(model, s);
    row.bigPsi = snap.bigPsi;
    velocities = velocities && !f.vx.empty();
    if (!f.vx.empty()) {
      row.kinetic = kineticEnergy(model, s);
      row.rotational = rotationalEnergy(model, s);
      row.maxSpeed = maxSpeed(s);
    }
    const CentreOfMass com = centreOfMass(model, s);
    row.comOffset = com.offset();
    row.comKinetic = com.kinetic;
    if (previous && previous->step + S == f.step) {
      double all = 0, small = 0, large = 0;
      std::size_t nl = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double d = std::hypot(f.x[i] - previous->x[i], f.y[i] - previous->y[i]);
        all += d;
        (model.large[i] ? large : small) += d;
        nl += model.large[i];
      }
      row.dAll = all / static_cast<double>(n);
      row.dSmall = n > nl ? small / static_cast<double>(n - nl) : 0.0;
      row.dLarge = nl ? large / static_cast<double>(nl) : 0.0;
    } else if (previous) {
      consecutive = false;
    }
    const AngularModes modes = surfaceLargeGrainModes(model, s);
    for (int k = 1; k <= kAngularModes; ++k) row.modes[k - 1] = modes.amplitude[k];
    row.lobes = modes.lobes;
    row.lobeSignificance = modes.significance;
    derived.push_back(row);
    previous = &f;
  }
  if (auto st = writer->sync(); !st) return st;

  std::string series;
  if (!src.seriesCsv.empty()) {
    auto rows = parseSeriesCsv(src.seriesCsv, "the series file", SeriesRows::AsWritten);
    if (!rows) return rows.error();
    std::vector<SeriesRow> kept;
    for (SeriesRow r : *rows)
      if (r.quake >= 0) {
        r.coordination = 2.0 * static_cast<double>(r.contacts) / static_cast<double>(n);
        kept.push_back(r);
      }
    series = subsetCsv(
        kept, {{"quake", [](const SeriesRow& r) { return double(r.quake); }, true},
               {"time", [](const SeriesRow& r) { return r.time; }, false},
               {"psi", [](const SeriesRow& r) { return r.psi; }, false},
               {"Psi", [](const SeriesRow& r) { return r.bigPsi; }, false},
               {"kinetic", [](const SeriesRow& r) { return r.kinetic; }, false},
               {"rotational", [](const SeriesRow& r) { return r.rotational; }, false},
               {"contacts", [](const SeriesRow& r) { return double(r.contacts); }, true},
               {"coordination", [](const SeriesRow& r) { return r.coordination; }, false}});
  } else {
    if (derived.empty()) return Error{"no period-end frame to derive a series from"};
    std::vector<Column> cols = {{"quake", [](const SeriesRow& r) { return double(r.quake); }, true},
                                {"time", [](const SeriesRow& r) { return r.time; }, false},
                                {"psi", [](const SeriesRow& r) { return r.psi; }, false},
                                {"Psi", [](const SeriesRow& r) { return r.bigPsi; }, false}};
    if (velocities) {
      cols.push_back({"kinetic", [](const SeriesRow& r) { return r.kinetic; }, false});
      cols.push_back({"rotational", [](const SeriesRow& r) { return r.rotational; }, false});
      cols.push_back({"max_speed", [](const SeriesRow& r) { return r.maxSpeed; }, false});
      cols.push_back({"com_kinetic", [](const SeriesRow& r) { return r.comKinetic; }, false});
    }
    cols.push_back({"com_offset", [](const SeriesRow& r) { return r.comOffset; }, false});
    if (consecutive && derived.size() > 1) {
      cols.push_back({"d_all", [](const SeriesRow& r) { return r.dAll; }, false});
      cols.push_back({"d_small", [](const SeriesRow& r) { return r.dSmall; }, false});
      cols.push_back({"d_large", [](const SeriesRow& r) { return r.dLarge; }, false});
    }
    static const char* kModes[] = {"mode_1", "mode_2", "mode_3", "mode_4",
                                   "mode_5", "mode_6", "mode_7", "mode_8"};
    for (int k = 0; k < kAngularModes; ++k)
      cols.push_back({kModes[k], [k](const SeriesRow& r) { return r.modes[k]; }, false});
    cols.push_back({"lobes", [](const SeriesRow& r) { return double(r.lobes); }, true});
    cols.push_back(
        {"lobe_significance", [](const SeriesRow& r) { return r.lobeSignificance; }, false});
    series = subsetCsv(derived, cols);
  }
  if (auto st = writeFileAtomic(dir + "/series.csv", series); !st) return st;
  if (auto st = writeFileAtomic(dir + "/scene.toml", formatScene(scene)); !st) return st;
  const std::string log =
      "imported by rubble import from " + src.origin + ": " + std::to_string(src.frames.size()) +
      " frames, backend label '" + src.backend + "', series " +
      (src.seriesCsv.empty() ? "derived from the frames" : "from the series file") + "\n";
  return writeFileAtomic(dir + "/log.txt", log);
}

}  // namespace rubble::sim
