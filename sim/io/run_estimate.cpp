#include "sim/io/run_estimate.h"

#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "sim/backend.h"
#include "sim/io/trajectory.h"
#include "sim/world.h"

namespace rubble::sim {
namespace {

// Measured rates (run_estimate.h says how).
constexpr double kBaseMemory = 78e6;            // the program with its libraries [B]
constexpr double kSoftBytesPerGrain = 600.0;    // grain arrays, neighbour list, checkpoint copy
constexpr double kBox2dBytesPerGrain = 2000.0;  // 1.9 kB measured on 20 000 grains, collapsed
constexpr double kSoftSecondsPerGrainStep = 18e-9;
constexpr double kBox2dSecondsPerGrainStep = 690e-9;  // at 1000 grains; more per grain above
// Touching pairs per grain in a settled pile (coordination 2.6-2.7, docs/BACKENDS.md), rounded
// up: the contact history of checkpoints and the contact lists of frames.
constexpr double kContactsPerGrain = 1.5;
constexpr double kSceneTextBytes = 6000.0;  // the resolved scene, embedded in each checkpoint
constexpr double kSeriesRowBytes = 600.0;   // one series.csv line (30 columns)

std::uint64_t bytes(double v) { return v > 0.0 ? static_cast<std::uint64_t>(std::ceil(v)) : 0; }

// Reads "Key:   123 kB" from /proc/meminfo.
std::uint64_t meminfo(const char* key) {
  std::ifstream in("/proc/meminfo");
  std::string name, unit;
  std::uint64_t value = 0;
  while (in >> name >> value >> unit)
    if (name == std::string(key) + ":") return value * 1024;
  return 0;
}

// The cgroup v2 limit minus what the group uses, or 0 when there is none.
std::uint64_t cgroupRoom() {
  std::ifstream self("/proc/self/cgroup");
  std::string line, path;
  while (std::getline(self, line))
    if (line.rfind("0::", 0) == 0) path = line.substr(3);
  if (path.empty()) return 0;
  const std::string dir = "/sys/fs/cgroup" + path;
  std::ifstream maxFile(dir + "/memory.max"), currentFile(dir + "/memory.current");
  std::string max;
  std::uint64_t current = 0;
  if (!(maxFile >> max) || max == "max" || !(currentFile >> current)) return 0;
  const std::uint64_t limit = std::stoull(max);
  return limit > current ? limit - current : 1;
}

std::uint64_t rlimitOf(int resource) {
  struct rlimit r {};
  if (::getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return UINT64_MAX;
  return static_cast<std::uint64_t>(r.rlim_cur);
}

// The directory itself, or its nearest existing parent (a new run's directory is made later).
std::string existingAncestor(std::string dir) {
  if (dir.empty()) dir = ".";
  while (::access(dir.c_str(), F_OK) != 0) {
    const auto slash = dir.find_last_of('/');
    if (slash == std::string::npos) return ".";
    dir = slash == 0 ? "/" : dir.substr(0, slash);
  }
  return dir;
}

}  // namespace

RunEstimate estimateRun(const SceneDef& scene, std::int64_t quakes, const FramePlan& plan,
                        std::int64_t periodsDone) {
  RunEstimate e;
  e.grains = scene.grainCount();
  const double n = static_cast<double>(e.grains);
  const bool box2d = scene.backend == "box2d";
  const std::int64_t perPeriod = stepsPerPeriodOf(scene);
  // Periods 0..quakes in all (period q ends with row q); those done are not run again.
  const std::int64_t periods = std::max<std::int64_t>(0, quakes + 1 - periodsDone);
  e.steps = periods * perPeriod;
  e.memoryBytes = bytes(kBaseMemory + n * (box2d ? kBox2dBytesPerGrain : kSoftBytesPerGrain));
  // checkpoint.bin (docs/FORMATS.md): 11 arrays of n values (radius, large, 9 state arrays) and
  // 16 B per soft contact of history, around the scene text.
  e.checkpointBytes =
      bytes(kSceneTextBytes + 81.0 * n + (box2d ? 0.0 : 16.0 * kContactsPerGrain * n));
  if (plan.enabled) {
    e.frameBytes = trajectoryFrameBytes(static_cast<std::uint64_t>(e.grains),
                                        plan.contacts ? bytes(kContactsPerGrain * n) : 0);
    std::int64_t frames = periods;  // one per period end
    const double dt = scene.quake.period / static_cast<double>(perPeriod);
    if (plan.everySeconds > 0.0) {
      const std::int64_t stride = std::max<std::int64_t>(1, std::llround(plan.everySeconds / dt));
      for (std::int64_t q : plan.quakes)
        if (q >= periodsDone && q <= quakes) frames += perPeriod / stride;
    }
    e.trajectoryBytes = e.frameBytes * static_cast<std::uint64_t>(frames) +
                        (periodsDone ? 0 : bytes(1000.0 + 5.0 * n));  // the header, once
  }
  // At its largest the directory holds two checkpoints (the temporary and the one it
  // replaces), the trajectory, the series and a few kB of scene, summary and log.
  e.diskBytes = 2 * e.checkpointBytes + e.trajectoryBytes +
                bytes(kSeriesRowBytes * static_cast<double>(periods) + 20000.0);
  e.secondsPerStep = n * (box2d ? kBox2dSecondsPerGrainStep : kSoftSecondsPerGrainStep);
  return e;
}

std::string formatBytes(std::uint64_t b) {
  char buf[32];
  const double v = static_cast<double>(b);
  if (v < 1e3)
    std::snprintf(buf, sizeof buf, "%llu B", static_cast<unsigned long long>(b));
  else if (v < 1e6)
    std::snprintf(buf, sizeof buf, "%.0f kB", v / 1e3);
  else if (v < 1e9)
    std::snprintf(buf, sizeof buf, "%.0f MB", v / 1e6);
  else if (v < 1e12)
    std::snprintf(buf, sizeof buf, "%.1f GB", v / 1e9);
  else
    std::snprintf(buf, sizeof buf, "%.1f TB", v / 1e12);
  return buf;
}

std::string RunEstimate::text() const {
  std::ostringstream os;
  const double s = seconds();
  char when[64];
  if (s < 120)
    std::snprintf(when, sizeof when, "%.0f s", s);
  else if (s < 7200)
    std::snprintf(when, sizeof when, "%.0f min", s / 60);
  else if (s < 172800)
    std::snprintf(when, sizeof when, "%.1f h", s / 3600);
  else
    std::snprintf(when, sizeof when, "%.1f days", s / 86400);
  os << "estimate for " << grains << " grains, " << steps << " steps:\n"
     << "  memory  ~" << formatBytes(memoryBytes) << "\n"
     << "  disk    ~" << formatBytes(diskBytes) << " (checkpoint " << formatBytes(checkpointBytes);
  if (frameBytes)
    os << ", trajectory " << formatBytes(trajectoryBytes) << " at " << formatBytes(frameBytes)
       << " per frame";
  os << ")\n"
     << "  time    ~" << when << " on one core (" << secondsPerStep * 1e6
     << " us per step; measured rates, docs/PERFORMANCE.md)\n";
  return os.str();
}

MachineLimits probeMachine(const std::string& dir) {
  MachineLimits m;
  m.memoryBytes = meminfo("MemAvailable");
  m.memorySource = "MemAvailable in /proc/meminfo";
  if (m.memoryBytes == 0) {
    m.memoryBytes = static_cast<std::uint64_t>(::sysconf(_SC_AVPHYS_PAGES)) *
                    static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
    m.memorySource = "free pages";
  }
  if (const std::uint64_t room = cgroupRoom(); room && room < m.memoryBytes) {
    m.memoryBytes = room;
    m.memorySource = "this cgroup's memory.max";
  }
  for (auto [resource, name] :
       {std::pair{RLIMIT_AS, "ulimit -v"}, std::pair{RLIMIT_DATA, "ulimit -d"}})
    if (const std::uint64_t cap = rlimitOf(resource); cap < m.memoryBytes) {
      m.memoryBytes = cap;
      m.memorySource = name;
    }
  struct statvfs fs {};
  m.diskBytes = ::statvfs(existingAncestor(dir).c_str(), &fs) == 0
                    ? static_cast<std::uint64_t>(fs.f_bavail) * fs.f_frsize
                    : UINT64_MAX;
  m.fileBytes = rlimitOf(RLIMIT_FSIZE);
  return m;
}

std::string whyItDoesNotFit(const RunEstimate& e, const MachineLimits& m) {
  std::string why;
  auto add = [&](const std::string& s) { why += (why.empty() ? "" : "; ") + s; };
  if (e.memoryBytes > m.memoryBytes)
    add("it needs ~" + formatBytes(e.memoryBytes) + " of memory and " + formatBytes(m.memoryBytes) +
        " is available (" + m.memorySource + ")");
  if (e.diskBytes > m.diskBytes)
    add("it writes ~" + formatBytes(e.diskBytes) + " and the disk has " + formatBytes(m.diskBytes) +
        " free");
  const std::uint64_t largest = std::max(e.trajectoryBytes, e.checkpointBytes);
  if (largest > m.fileBytes)
    add(std::string(e.trajectoryBytes >= e.checkpointBytes ? "trajectory.bin" : "checkpoint.bin") +
        " would reach ~" + formatBytes(largest) + ", past this process's file-size limit of " +
        formatBytes(m.fileBytes) + " (ulimit -f)");
  if (why.empty()) return why;
  return "this run does not fit this machine: " + why +
         " (rubble check SCENE shows the estimate; fewer grains, --no-frames or fewer slow-motion "
         "quakes make it smaller; --force runs it anyway)";
}

}  // namespace rubble::sim
