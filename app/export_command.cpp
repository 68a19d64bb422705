// rubble export RUN --out FILE [--format xyz|lammps] [--from Q --to Q] [--every K]: a run's
// recorded frames as extended XYZ or a LAMMPS dump, for OVITO, ParaView and other tools.

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/progress.h"
#include "app/run_trajectory.h"
#include "sim/io/export_formats.h"

namespace rubble::app {
namespace {

const std::vector<OptionSpec> kExportOptions = {
    {"out", true, false, "output file (.xyz: extended XYZ; .dump or .lammpstrj: LAMMPS dump)"},
    {"format", true, false, "xyz or lammps (default: from the extension)"},
    {"from", true, false, "first quake to export (default 0)"},
    {"to", true, false, "last quake to export (default the last recorded)"},
    {"every", true, false, "every K-th frame (default 1)"},
    {"help", false, false, "show this help"},
};

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "rubble export: %s\n", message.c_str());
  return code;
}

}  // namespace

int exportCommand(const std::vector<std::string>& argv) {
  Args parsed;
  if (auto exit =
          parseCommand("export", kExportOptions, argv,
                       "usage: rubble export RUN --out FILE.xyz|FILE.dump [options]\n", parsed))
    return *exit;
  const Args* args = &parsed;
  if (args->positional.size() != 1)
    return fail("expected one RUN directory (see --help)", kExitUsage);
  if (!args->has("out")) return fail("--out FILE is required", kExitUsage);
  const std::string out = args->get("out");
  const std::string ext = std::filesystem::path(out).extension().string();
  std::string format = args->get("format", ext == ".xyz"                             ? "xyz"
                                           : (ext == ".dump" || ext == ".lammpstrj") ? "lammps"
                                                                                     : "");
  if (format != "xyz" && format != "lammps")
    return fail("--format must be xyz or lammps (or use a .xyz, .dump or .lammpstrj file)",
                kExitUsage);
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
    // LAMMPS wants an integer timestep per frame: quake × 10⁶ + steps into the period orders the
    // frames (periods hold far fewer than 10⁶ steps at any sensible dt).
    const sim::FrameInfo& f = reader->frames()[frames[n]];
    const long long steps = static_cast<long long>(f.stepInPeriod);
    file << (format == "xyz"
                 ? sim::toExtendedXyz(*snap)
                 : sim::toLammpsDump(*snap, static_cast<long long>(f.quake) * 1000000LL + steps));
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
              format == "xyz" ? "extended XYZ" : "LAMMPS dump");
  return kExitOk;
}

}  // namespace rubble::app
