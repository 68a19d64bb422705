#include "sim/io/export_formats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rubble::sim {
namespace {

// Half the side of a square centred on O holding every grain, rounded up to a whole metre.
double boxHalf(const Snapshot& s) {
  double h = 1.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    h = std::max(h, std::max(std::abs(s.x[i]), std::abs(s.y[i])) + s.radius[i]);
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

std::string toExtendedXyz(const Snapshot& s, std::int64_t step) {
  std::string out;
  const double h = boxHalf(s);
  append(out, "%zu\n", s.size());
  append(out,
         "Lattice=\"%.17g 0 0 0 %.17g 0 0 0 1\" Origin=\"%.17g %.17g -0.5\" "
         "Properties=species:S:1:pos:R:3:radius:R:1:size_class:I:1:angle:R:1 Step=%lld "
         "Time=%.17g Quake=%lld Psi=%.17g pbc=\"F F F\"\n",
         2 * h, 2 * h, -h, -h, static_cast<long long>(step), s.time,
         static_cast<long long>(s.quake), s.bigPsi);
  for (std::size_t i = 0; i < s.size(); ++i)
    append(out, "%s %.9g %.9g 0 %.9g %d %.9g\n", s.large[i] ? "He" : "H", s.x[i], s.y[i],
           s.radius[i], sizeClass(s, i), s.angle[i]);
  return out;
}

std::string toLammpsDump(const Snapshot& s, std::int64_t step) {
  std::string out;
  const double h = boxHalf(s);
  append(out, "ITEM: TIMESTEP\n%lld\nITEM: NUMBER OF ATOMS\n%zu\n", static_cast<long long>(step),
         s.size());
  append(out, "ITEM: BOX BOUNDS ff ff pp\n%.17g %.17g\n%.17g %.17g\n-0.5 0.5\n", -h, h, -h, h);
  out += "ITEM: ATOMS id type x y z radius angle\n";
  for (std::size_t i = 0; i < s.size(); ++i)
    append(out, "%zu %d %.9g %.9g 0 %.9g %.9g\n", i + 1, sizeClass(s, i), s.x[i], s.y[i],
           s.radius[i], s.angle[i]);
  return out;
}

}  // namespace rubble::sim
