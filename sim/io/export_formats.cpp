#include "sim/io/export_formats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/io/atomic_file.h"
#include "sim/io/checkpoint.h"
#include "sim/io/vtk_export.h"
#include "sim/world.h"

namespace rubble::sim {
namespace {

// Half the side of a square centred on O holding every grain, rounded up to a whole metre.
double boxHalf(const PileModel& m, const Snapshot& s) {
  double h = 1.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    h = std::max(h, std::max(std::abs(s.x[i]), std::abs(s.y[i])) + m.radius[i]);
  return std::ceil(h);
}

void append(std::string& out, const char* fmt, auto... args) {
  char buf[256];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  out.append(buf, static_cast<std::size_t>(std::max(0, std::min(n, 255))));
}

}  // namespace

std::int64_t absoluteStep(const Snapshot& s, std::int64_t stepsPerPeriod) {
  return s.quake * stepsPerPeriod + s.stepInPeriod;
}

std::string toExtendedXyz(const PileModel& m, const Snapshot& s, std::int64_t step) {
  std::string out;
  const double h = boxHalf(m, s);
  append(out, "%zu\n", s.size());
  append(out,
         "Lattice=\"%.17g 0 0 0 %.17g 0 0 0 1\" Origin=\"%.17g %.17g -0.5\" "
         "Properties=species:S:1:pos:R:3:radius:R:1:size_class:I:1:angle:R:1 Step=%lld "
         "Time=%.17g Quake=%lld Psi=%.17g pbc=\"F F F\"\n",
         2 * h, 2 * h, -h, -h, static_cast<long long>(step), s.time,
         static_cast<long long>(s.quake), s.bigPsi);
  for (std::size_t i = 0; i < s.size(); ++i)
    append(out, "%s %.9g %.9g 0 %.9g %d %.9g\n", m.large[i] ? "He" : "H", s.x[i], s.y[i],
           m.radius[i], m.large[i] ? 2 : 1, s.angle[i]);
  return out;
}

std::string toLammpsDump(const PileModel& m, const Snapshot& s, std::int64_t step) {
  std::string out;
  const double h = boxHalf(m, s);
  append(out, "ITEM: TIMESTEP\n%lld\nITEM: NUMBER OF ATOMS\n%zu\n", static_cast<long long>(step),
         s.size());
  append(out, "ITEM: BOX BOUNDS ff ff pp\n%.17g %.17g\n%.17g %.17g\n-0.5 0.5\n", -h, h, -h, h);
  out += "ITEM: ATOMS id type x y z radius angle\n";
  for (std::size_t i = 0; i < s.size(); ++i)
    append(out, "%zu %d %.9g %.9g 0 %.9g %.9g\n", i + 1, m.large[i] ? 2 : 1, s.x[i], s.y[i],
           m.radius[i], s.angle[i]);
  return out;
}

Status exportFrames(const TrajectoryReader& run, const std::vector<std::size_t>& frames,
                    ExportFormat format, const std::string& path,
                    const std::function<void(std::size_t, std::size_t)>& progress) {
  if (format == ExportFormat::Vtp && frames.size() != 1)
    return Error{"a .vtp holds one frame and " + std::to_string(frames.size()) +
                 " are selected: pick one with --from Q --to Q, or write a .pvd collection"};
  auto file = AtomicFile::open(path);
  if (!file) return file.error();
  const PileModel& model = run.header().pile;
  for (std::size_t n = 0; n < frames.size(); ++n) {
    auto snap = run.read(frames[n]);
    if (!snap) return snap.error();
    const std::int64_t step = absoluteStep(*snap, run.header().stepsPerPeriod);
    const std::string text = format == ExportFormat::Xyz   ? toExtendedXyz(model, *snap, step)
                             : format == ExportFormat::Vtp ? toVtkPolyData(model, *snap, step)
                                                           : toLammpsDump(model, *snap, step);
    if (Status s = file->write(text); !s) return s;
    if (progress) progress(n + 1, frames.size());
  }
  return file->commit();
}

Status exportCheckpointState(const std::string& runDir, ExportFormat format,
                             const std::string& path, std::int64_t& quake, std::int64_t& step) {
  const std::string source = runDir + "/checkpoint.bin";
  auto bytes = readFile(source);
  if (!bytes) return Error{"run '" + runDir + "' has no readable checkpoint.bin"};
  auto cp = decodeCheckpoint(*bytes, source);
  if (!cp) return cp.error();
  const World& world = *cp->world;
  const PileModel model = pileModelOf(world);
  const Snapshot snap = takeSnapshot(world, false);
  const GrainVelocities v{world.state().vx, world.state().vy, world.state().omega};
  quake = snap.quake;
  step = absoluteStep(snap, world.stepsPerPeriod());
  const std::string text = format == ExportFormat::Xyz   ? toExtendedXyz(model, snap, step)
                           : format == ExportFormat::Vtp ? toVtkPolyData(model, snap, step, &v)
                                                         : toLammpsDump(model, snap, step);
  return writeFileAtomic(path, text);
}

}  // namespace rubble::sim
