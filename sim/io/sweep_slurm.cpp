#include "sim/io/sweep_slurm.h"

#include <filesystem>

#include "sim/io/atomic_file.h"

namespace rubble::sim {
namespace {

// Single-quoted for the shell.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string arrayRanges(const std::vector<std::size_t>& k) {
  std::string out;
  for (std::size_t i = 0; i < k.size();) {
    std::size_t j = i;
    while (j + 1 < k.size() && k[j + 1] == k[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += std::to_string(k[i]);
    if (j > i) out += "-" + std::to_string(k[j]);
    i = j + 1;
  }
  return out;
}

std::string slurmArrayScript(const std::string& name, const std::string& dir,
                             const std::string& rubble, const std::vector<std::size_t>& indices,
                             const SlurmOptions& o) {
  std::string s =
      "#!/bin/bash\n# Written by `rubble sweep --slurm`: one array task per unfinished job of\n# " +
      dir +
      " (jobs.csv lists them). Resubmit with `rubble sweep --resume --slurm`:\n"
      "# it writes a new array of what is still unfinished.\n";
  s += "#SBATCH --job-name=rubble-" + name + "\n";
  s += "#SBATCH --array=" + arrayRanges(indices) + "\n";
  s += "#SBATCH --output=" + dir + "/logs/%a.log\n";
  s += "#SBATCH --open-mode=append\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(o.cpusPerTask) + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) s += "#SBATCH --time=" + o.time + "\n";
  if (!o.mem.empty()) s += "#SBATCH --mem=" + o.mem + "\n";
  if (!o.account.empty()) s += "#SBATCH --account=" + o.account + "\n";
  if (!o.qos.empty()) s += "#SBATCH --qos=" + o.qos + "\n";
  // One thread per job (determinism is promised for a fixed thread count).
  s += "export OMP_NUM_THREADS=1\n";
  s += "exec " + quoted(rubble) + " sweep --task \"$SLURM_ARRAY_TASK_ID\" " + quoted(dir) + "\n";
  return s;
}

Result<std::string> writeSlurmArray(const std::string& name, const std::string& sweepDir,
                                    const std::string& rubble,
                                    const std::vector<std::size_t>& indices,
                                    const SlurmOptions& options) {
  namespace fs = std::filesystem;
  const std::string dir = fs::absolute(sweepDir).lexically_normal().string();
  std::error_code ec;
  fs::create_directories(dir + "/slurm", ec);
  const std::string script = dir + "/slurm/array.sh";
  if (Status s = writeFileAtomic(script, slurmArrayScript(name, dir, rubble, indices, options)); !s)
    return s.error();
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  return script;
}

}  // namespace rubble::sim
