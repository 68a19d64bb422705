// rubble export RUN --out FILE [--format xyz|lammps|vtp|pvd] [--from Q --to Q] [--every K]
// [--state]: a run's recorded frames (or, with --state, its checkpoint with velocities) as
// extended XYZ, a LAMMPS dump, a VTK .vtp or a ParaView .pvd collection of .vtp files.

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/progress.h"
#include "app/run_trajectory.h"
#include "sim/io/atomic_file.h"
#include "sim/io/checkpoint.h"
#include "sim/io/export_formats.h"
#include "sim/io/vtk_export.h"

namespace rubble::app {
namespace {

namespace fs = std::filesystem;

const std::vector<OptionSpec> kExportOptions = {
    {"out", true, false,
     "output file (.xyz extended XYZ; .dump/.lammpstrj LAMMPS dump; .vtp one VTK frame; .pvd a "
     "ParaView collection, its frames in a folder beside it)"},
    {"format", true, false, "xyz, lammps, vtp or pvd (default: from the extension)"},
    {"from", true, false, "first quake to export (default 0)"},
    {"to", true, false, "last quake to export (default the last recorded)"},
    {"every", true, false, "every K-th frame (default 1)"},
    {"state", false, false,
     "export the run's checkpoint (its last period end) instead: exact positions, with "
     "velocity and angular velocity in .vtp"},
    {"help", false, false, "show this help"},
};

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "rubble export: %s\n", message.c_str());
  return code;
}

std::string formatFor(const std::string& ext) {
  if (ext == ".xyz") return "xyz";
  if (ext == ".dump" || ext == ".lammpstrj") return "lammps";
  if (ext == ".vtp") return "vtp";
  if (ext == ".pvd") return "pvd";
  return "";
}

// One frame in `format` (xyz, lammps or vtp).
std::string encode(const std::string& format, const sim::Snapshot& snap, std::int64_t step,
                   const sim::GrainVelocities* v) {
  if (format == "xyz") return sim::toExtendedXyz(snap, step);
  if (format == "lammps") return sim::toLammpsDump(snap, step);
  return sim::toVtkPolyData(snap, step, v);
}

// --state: the checkpoint's world as one frame with its velocities.
int exportState(const std::string& run, const std::string& out, const std::string& format) {
  if (format == "pvd") return fail("--state is one frame: write .vtp, .xyz or .dump", kExitUsage);
  auto bytes = sim::readFile(run + "/checkpoint.bin");
  if (!bytes) return fail("run '" + run + "' has no readable checkpoint.bin", kExitUsage);
  auto cp = sim::decodeCheckpoint(*bytes, run + "/checkpoint.bin");
  if (!cp) return fail(cp.error().message, kExitUsage);
  const sim::World& world = *cp->world;
  const sim::Snapshot snap = sim::takeSnapshot(world, false);
  const sim::GrainVelocities v{world.state().vx, world.state().vy, world.state().omega};
  const std::int64_t step = sim::absoluteStep(snap, world.stepsPerPeriod());
  if (auto s = sim::writeFileAtomic(out, encode(format, snap, step, &v)); !s)
    return fail(s.error().message, kExitFailure);
  std::printf("wrote %s (the checkpoint at quake %lld, step %lld)\n", out.c_str(),
              static_cast<long long>(snap.quake), static_cast<long long>(step));
  return kExitOk;
}

// .pvd: one .vtp per frame in NAME_vtp/ beside NAME.pvd (never NAME/, which may be the run
// directory itself), the collection written last.
int exportCollection(const sim::TrajectoryReader& reader, const std::vector<std::size_t>& frames,
                     const std::string& out) {
  const fs::path pvd(out);
  const std::string folderName = pvd.stem().string() + "_vtp";
  const fs::path folder = pvd.parent_path() / folderName;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return fail("cannot create '" + folder.string() + "'", kExitFailure);
  std::vector<sim::VtkCollectionEntry> entries;
  Progress bar("export", static_cast<double>(frames.size()), "frames");
  for (std::size_t n = 0; n < frames.size(); ++n) {
    auto snap = reader.read(frames[n]);
    if (!snap) return fail(snap.error().message, kExitFailure);
    const std::int64_t step = sim::absoluteStep(*snap, reader.header().stepsPerPeriod);
    char name[64];
    std::snprintf(name, sizeof name, "step_%012lld.vtp", static_cast<long long>(step));
    const fs::path file = folder / name;
    if (auto s = sim::writeFileAtomic(file.string(), sim::toVtkPolyData(*snap, step)); !s)
      return fail(s.error().message, kExitFailure);
    entries.push_back({snap->time, (fs::path(folderName) / name).string()});
    bar.update(static_cast<double>(n + 1));
  }
  bar.finish();
  if (auto s = sim::writeFileAtomic(out, sim::toVtkCollection(entries)); !s)
    return fail(s.error().message, kExitFailure);
  std::printf("wrote %s (%zu frames in %s/)\n", out.c_str(), frames.size(),
              folder.string().c_str());
  return kExitOk;
}

}  // namespace

int exportCommand(const std::vector<std::string>& argv) {
  Args parsed;
  if (auto exit = parseCommand(
          "export", kExportOptions, argv,
          "usage: rubble export RUN --out FILE.xyz|.dump|.vtp|.pvd [options]\n", parsed))
    return *exit;
  const Args* args = &parsed;
  if (args->positional.size() != 1)
    return fail("expected one RUN directory (see --help)", kExitUsage);
  if (!args->has("out")) return fail("--out FILE is required", kExitUsage);
  const std::string out = args->get("out");
  const std::string format = args->get("format", formatFor(fs::path(out).extension().string()));
  if (format != "xyz" && format != "lammps" && format != "vtp" && format != "pvd")
    return fail(
        "--format must be xyz, lammps, vtp or pvd (or use a .xyz, .dump, .lammpstrj, .vtp or "
        ".pvd file)",
        kExitUsage);
  if (args->has("state")) return exportState(args->positional[0], out, format);
  auto from = args->getInt("from", 0, 0, 1LL << 40);
  auto to = args->getInt("to", 1LL << 40, 0, 1LL << 40);
  auto every = args->getInt("every", 1, 1, 1LL << 30);
  if (!from || !to || !every)
    return fail((!from ? from : !to ? to : every).error().message, kExitUsage);
  auto reader = openTrajectory(args->positional[0]);
  if (!reader) return fail(reader.error().message, kExitUsage);

  std::vector<std::size_t> chosen;
  for (std::size_t k = 0; k < reader->frames().size(); ++k) {
    const std::int64_t q = reader->frames()[k].quake;
    if (q >= *from && q <= *to) chosen.push_back(k);
  }
  std::vector<std::size_t> frames;
  for (std::size_t k = 0; k < chosen.size(); k += static_cast<std::size_t>(*every))
    frames.push_back(chosen[k]);
  if (frames.empty())
    return fail(
        "no recorded frame between quakes " + std::to_string(*from) + " and " + std::to_string(*to),
        kExitUsage);
  if (format == "vtp" && frames.size() != 1)
    return fail("a .vtp holds one frame and " + std::to_string(frames.size()) +
                    " are selected: pick one with --from Q --to Q, or write a .pvd collection",
                kExitUsage);
  if (format == "pvd") return exportCollection(*reader, frames, out);

  // Streamed to a temporary beside the target and renamed at the end: a long export that is
  // killed leaves no half file under the asked name.
  const std::string tmp = out + ".tmp";
  std::ofstream file(tmp, std::ios::binary | std::ios::trunc);
  if (!file) return fail("cannot write '" + tmp + "'", kExitFailure);
  Progress bar("export", static_cast<double>(frames.size()), "frames");
  for (std::size_t n = 0; n < frames.size(); ++n) {
    auto snap = reader->read(frames[n]);
    if (!snap) {
      std::filesystem::remove(tmp);
      return fail(snap.error().message, kExitFailure);
    }
    file << encode(format, *snap, sim::absoluteStep(*snap, reader->header().stepsPerPeriod),
                   nullptr);
    bar.update(static_cast<double>(n + 1));
  }
  bar.finish();
  file.close();
  std::error_code ec;
  if (!file || (std::filesystem::rename(tmp, out, ec), ec)) {
    std::filesystem::remove(tmp);
    return fail("cannot write '" + out + "'", kExitFailure);
  }
  std::printf("wrote %s (%zu frames, %s)\n", out.c_str(), frames.size(),
              format == "xyz"      ? "extended XYZ"
              : format == "lammps" ? "LAMMPS dump"
                                   : "VTK PolyData");
  return kExitOk;
}

}  // namespace rubble::app
