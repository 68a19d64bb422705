#include "sim/io/vtk_export.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "sim/io/atomic_file.h"
#include "sim/io/export_formats.h"

namespace rubble::sim {
namespace {

void append(std::string& out, const char* fmt, auto... args) {
  char buf[256];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  out.append(buf, static_cast<std::size_t>(std::max(0, std::min(n, 255))));
}

// One DataArray of n values per tuple, written by `value(i, out)`; ten tuples a line.
template <typename Write>
void dataArray(std::string& out, const char* type, const char* name, int components, std::size_t n,
               Write value) {
  append(out, "        <DataArray type=\"%s\"", type);
  if (name) append(out, " Name=\"%s\"", name);
  append(out, " NumberOfComponents=\"%d\" format=\"ascii\">\n", components);
  for (std::size_t i = 0; i < n; ++i) {
    out += (i % 10 == 0) ? "          " : " ";
    value(i, out);
    if (i % 10 == 9 || i + 1 == n) out += '\n';
  }
  out += "        </DataArray>\n";
}

}  // namespace

std::string toVtkPolyData(const PileModel& m, const Snapshot& s, std::int64_t step,
                          const GrainVelocities* v) {
  const std::size_t n = s.size();
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <PolyData>\n"
      "    <FieldData>\n";
  // TimeValue is the name ParaView reads a dataset's time from.
  append(out,
         "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
         "format=\"ascii\">%.17g</DataArray>\n",
         s.time);
  append(out,
         "      <DataArray type=\"Int64\" Name=\"Step\" NumberOfTuples=\"1\" "
         "format=\"ascii\">%lld</DataArray>\n",
         static_cast<long long>(step));
  append(out,
         "      <DataArray type=\"Int64\" Name=\"Quake\" NumberOfTuples=\"1\" "
         "format=\"ascii\">%lld</DataArray>\n",
         static_cast<long long>(s.quake));
  append(out,
         "      <DataArray type=\"Float64\" Name=\"Psi\" NumberOfTuples=\"1\" "
         "format=\"ascii\">%.17g</DataArray>\n",
         s.bigPsi);
  out += "    </FieldData>\n";
  append(out,
         "    <Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"%zu\" NumberOfLines=\"0\" "
         "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
         n, n);
  out += "      <PointData Scalars=\"radius\">\n";
  dataArray(out, "Float64", "radius", 1, n,
            [&](std::size_t i, std::string& o) { append(o, "%.9g", m.radius[i]); });
  dataArray(out, "Int32", "size_class", 1, n,
            [&](std::size_t i, std::string& o) { append(o, "%d", m.large[i] ? 2 : 1); });
  dataArray(out, "Float64", "angle", 1, n,
            [&](std::size_t i, std::string& o) { append(o, "%.9g", s.angle[i]); });
  if (v) {
    dataArray(out, "Float64", "velocity", 3, n,
              [&](std::size_t i, std::string& o) { append(o, "%.9g %.9g 0", v->vx[i], v->vy[i]); });
    dataArray(out, "Float64", "angular_velocity", 1, n,
              [&](std::size_t i, std::string& o) { append(o, "%.9g", v->omega[i]); });
  }
  out += "      </PointData>\n      <Points>\n";
  dataArray(out, "Float64", nullptr, 3, n,
            [&](std::size_t i, std::string& o) { append(o, "%.9g %.9g 0", s.x[i], s.y[i]); });
  out += "      </Points>\n      <Verts>\n";
  dataArray(out, "Int64", "connectivity", 1, n,
            [](std::size_t i, std::string& o) { append(o, "%zu", i); });
  dataArray(out, "Int64", "offsets", 1, n,
            [](std::size_t i, std::string& o) { append(o, "%zu", i + 1); });
  out += "      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out;
}

std::string toVtkCollection(const std::vector<VtkCollectionEntry>& entries) {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const VtkCollectionEntry& e : entries)
    append(out, "    <DataSet timestep=\"%.17g\" part=\"0\" file=\"%s\"/>\n", e.time,
           e.file.c_str());
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

Status exportVtkCollection(const TrajectoryReader& run, const std::vector<std::size_t>& frames,
                           const std::string& pvdPath, std::string& folder,
                           const std::function<void(std::size_t, std::size_t)>& progress) {
  namespace fs = std::filesystem;
  const fs::path pvd(pvdPath);
  const std::string folderName = pvd.stem().string() + "_vtp";
  folder = (pvd.parent_path() / folderName).string();
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return Error{"cannot create '" + folder + "': " + ec.message()};
  std::vector<VtkCollectionEntry> entries;
  for (std::size_t n = 0; n < frames.size(); ++n) {
    auto snap = run.read(frames[n]);
    if (!snap) return snap.error();
    const std::int64_t step = absoluteStep(*snap, run.header().stepsPerPeriod);
    char name[64];
    std::snprintf(name, sizeof name, "step_%012lld.vtp", static_cast<long long>(step));
    if (Status s = writeFileAtomic((fs::path(folder) / name).string(),
                                   toVtkPolyData(run.header().pile, *snap, step));
        !s)
      return s;
    entries.push_back({snap->time, (fs::path(folderName) / name).string()});
    if (progress) progress(n + 1, frames.size());
  }
  // The collection last: a .pvd that exists lists only frames that are all there.
  return writeFileAtomic(pvdPath, toVtkCollection(entries));
}

}  // namespace rubble::sim
