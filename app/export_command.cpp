// rubble export RUN --out FILE [--format xyz|lammps|vtp|pvd] [--from Q --to Q] [--every K]
// [--state]: a run's recorded frames (or, with --state, its checkpoint with velocities) as
// extended XYZ, a LAMMPS dump, one VTK .vtp or a ParaView .pvd collection of .vtp files.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/command.h"
#include "app/options.h"
#include "app/progress.h"
#include "sim/io/export_formats.h"
#include "sim/io/frame_select.h"
#include "sim/io/run_directory.h"
#include "sim/io/vtk_export.h"

namespace rubble::app {
namespace {

struct ExportArgs {
  std::string run, out, format;
  long long from = 0, to = 1LL << 40, every = 1;
  bool state = false;
};

std::string formatFor(const std::string& ext) {
  if (ext == ".xyz") return "xyz";
  if (ext == ".dump" || ext == ".lammpstrj") return "lammps";
  if (ext == ".vtp") return "vtp";
  if (ext == ".pvd") return "pvd";
  return "";
}

int execute(const ExportArgs& a) {
  std::string format = a.format;
  if (format.empty()) format = formatFor(std::filesystem::path(a.out).extension().string());
  if (format != "xyz" && format != "lammps" && format != "vtp" && format != "pvd")
    return fail("export",
                "--format must be xyz, lammps, vtp or pvd (or use a .xyz, .dump, .lammpstrj, "
                ".vtp or .pvd file)",
                kExitUsage);
  const sim::ExportFormat kind = format == "xyz"      ? sim::ExportFormat::Xyz
                                 : format == "lammps" ? sim::ExportFormat::LammpsDump
                                                      : sim::ExportFormat::Vtp;
  if (a.state) {
    if (format == "pvd")
      return fail("export", "--state is one frame: write .vtp, .xyz or .dump", kExitUsage);
    std::int64_t quake = 0, step = 0;
    if (sim::Status s = sim::exportCheckpointState(a.run, kind, a.out, quake, step); !s)
      return fail("export", s.error().message, kExitUsage);
    std::printf("wrote %s (the checkpoint at quake %lld, step %lld)\n", a.out.c_str(),
                static_cast<long long>(quake), static_cast<long long>(step));
    return kExitOk;
  }
  auto reader = sim::openTrajectory(a.run);
  if (!reader) return fail("export", reader.error().message, kExitUsage);
  const auto frames = sim::framesInRange(*reader, a.from, a.to, a.every);
  if (frames.empty())
    return fail("export",
                "no recorded frame between quakes " + std::to_string(a.from) + " and " +
                    std::to_string(a.to),
                kExitUsage);
  if (format == "vtp" && frames.size() != 1)
    return fail("export",
                "a .vtp holds one frame and " + std::to_string(frames.size()) +
                    " are selected: pick one with --from Q --to Q, or write a .pvd collection",
                kExitUsage);
  Progress bar("export", static_cast<double>(frames.size()), "frames");
  auto tick = [&](std::size_t done, std::size_t) { bar.update(static_cast<double>(done)); };
  std::string folder;
  const sim::Status s = format == "pvd"
                            ? sim::exportVtkCollection(*reader, frames, a.out, folder, tick)
                            : sim::exportFrames(*reader, frames, kind, a.out, tick);
  bar.finish();
  if (!s) return fail("export", s.error().message, kExitFailure);
  if (format == "pvd")
    std::printf("wrote %s (%zu frames in %s/)\n", a.out.c_str(), frames.size(), folder.c_str());
  else
    std::printf("wrote %s (%zu frames, %s)\n", a.out.c_str(), frames.size(),
                format == "xyz"      ? "extended XYZ"
                : format == "lammps" ? "LAMMPS dump"
                                     : "VTK PolyData");
  return kExitOk;
}

}  // namespace

Action defineExport(CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  app.add_option("RUN", a->run, "run directory")->required();
  app.add_option("--out", a->out,
                 "output file (.xyz extended XYZ; .dump/.lammpstrj LAMMPS dump; .vtp one VTK "
                 "frame; .pvd a ParaView collection, its frames in NAME_vtp/ beside it)")
      ->required();
  app.add_option("--format", a->format, "xyz, lammps, vtp or pvd (default: from the extension)");
  app.add_option("--from", a->from, "first quake to export (default 0)")
      ->check(wholeIn(0LL, 1LL << 40));
  app.add_option("--to", a->to, "last quake to export (default the last recorded)")
      ->check(wholeIn(0LL, 1LL << 40));
  app.add_option("--every", a->every, "every K-th frame (default 1)")
      ->check(wholeIn(1LL, 1LL << 30));
  app.add_flag("--state", a->state,
               "export the run's checkpoint (its last period end) instead: exact positions, "
               "with velocity and angular velocity in .vtp");
  return [a] { return execute(*a); };
}

}  // namespace rubble::app
