// rubble export RUN --out FILE [--format xyz|lammps] [--from Q --to Q] [--every K]: a run's
// recorded frames as extended XYZ or a LAMMPS dump, for OVITO, ParaView and other tools.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/command.h"
#include "app/options.h"
#include "app/progress.h"
#include "sim/io/export_formats.h"
#include "sim/io/frame_select.h"
#include "sim/io/run_directory.h"

namespace rubble::app {
namespace {

struct ExportArgs {
  std::string run, out, format;
  long long from = 0, to = 1LL << 40, every = 1;
};

int execute(const ExportArgs& a) {
  const std::string ext = std::filesystem::path(a.out).extension().string();
  std::string format = a.format;
  if (format.empty())
    format = ext == ".xyz" ? "xyz" : (ext == ".dump" || ext == ".lammpstrj") ? "lammps" : "";
  if (format != "xyz" && format != "lammps")
    return fail("export",
                "--format must be xyz or lammps (or use a .xyz, .dump or .lammpstrj file)",
                kExitUsage);
  auto reader = sim::openTrajectory(a.run);
  if (!reader) return fail("export", reader.error().message, kExitUsage);
  const auto frames = sim::framesInRange(*reader, a.from, a.to, a.every);
  if (frames.empty())
    return fail("export",
                "no recorded frame between quakes " + std::to_string(a.from) + " and " +
                    std::to_string(a.to),
                kExitUsage);
  Progress bar("export", static_cast<double>(frames.size()), "frames");
  const sim::Status s = sim::exportFrames(
      *reader, frames, format == "xyz" ? sim::ExportFormat::Xyz : sim::ExportFormat::LammpsDump,
      a.out, [&](std::size_t done, std::size_t) { bar.update(static_cast<double>(done)); });
  bar.finish();
  if (!s) return fail("export", s.error().message, kExitFailure);
  std::printf("wrote %s (%zu frames, %s)\n", a.out.c_str(), frames.size(),
              format == "xyz" ? "extended XYZ" : "LAMMPS dump");
  return kExitOk;
}

}  // namespace

Action defineExport(CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  app.add_option("RUN", a->run, "run directory")->required();
  app.add_option("--out", a->out,
                 "output file (.xyz: extended XYZ; .dump or .lammpstrj: LAMMPS dump)")
      ->required();
  app.add_option("--format", a->format, "xyz or lammps (default: from the extension)");
  app.add_option("--from", a->from, "first quake to export (default 0)")
      ->check(wholeIn(0LL, 1LL << 40));
  app.add_option("--to", a->to, "last quake to export (default the last recorded)")
      ->check(wholeIn(0LL, 1LL << 40));
  app.add_option("--every", a->every, "every K-th frame (default 1)")
      ->check(wholeIn(1LL, 1LL << 30));
  return [a] { return execute(*a); };
}

}  // namespace rubble::app
