#include "sim/io/frame_import.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

namespace rubble::sim {
namespace {

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool number(const std::string& s, double& v) {
  const char* b = s.data();
  auto r = std::from_chars(b, b + s.size(), v);
  return r.ec == std::errc() && r.ptr == b + s.size();
}

// Puts a frame's grains in id order (dumps of several MPI ranks come unsorted).
void sortById(ImportedFrame& f, const std::vector<long long>& id) {
  std::vector<std::size_t> order(id.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
  auto apply = [&](auto& v) {
    if (v.empty()) return;
    auto copy = v;
    for (std::size_t k = 0; k < order.size(); ++k) v[k] = copy[order[k]];
  };
  apply(f.x);
  apply(f.y);
  apply(f.radius);
  apply(f.large);
  apply(f.angle);
  apply(f.vx);
  apply(f.vy);
  apply(f.omega);
}

}  // namespace

Result<std::vector<ImportedFrame>> readLammpsDump(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{"cannot read '" + path + "'"};
  std::vector<ImportedFrame> frames;
  std::string line;
  int lineNo = 0;
  auto where = [&] { return path + ":" + std::to_string(lineNo) + ": "; };
  auto next = [&](std::string& l) {
    ++lineNo;
    return static_cast<bool>(std::getline(in, l));
  };
  std::int64_t step = -1;
  std::size_t atoms = 0;
  while (next(line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      if (!next(line)) return Error{where() + "TIMESTEP without a value"};
      double v;
      if (!number(words(line).empty() ? "" : words(line)[0], v))
        return Error{where() + "TIMESTEP '" + line + "' is not a number"};
      step = static_cast<std::int64_t>(v);
    } else if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      double v;
      if (!next(line) || words(line).empty() || !number(words(line)[0], v))
        return Error{where() + "NUMBER OF ATOMS without a count"};
      atoms = static_cast<std::size_t>(v);
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      if (step < 0) return Error{where() + "ATOMS before any TIMESTEP"};
      const std::vector<std::string> names = [&] {
        auto w = words(line);
        return std::vector<std::string>(w.begin() + 2, w.end());
      }();
      std::map<std::string, std::size_t> col;
      for (std::size_t c = 0; c < names.size(); ++c) col[names[c]] = c;
      for (const char* need : {"id", "type", "x", "y", "radius"})
        if (!col.count(need))
          return Error{where() + "the dump has no '" + need +
                       "' column (rubble needs id, type, x, y, radius)"};
      auto has = [&](const char* n) { return col.count(n) > 0; };
      ImportedFrame f;
      f.step = step;
      std::vector<long long> id;
      for (std::size_t a = 0; a < atoms; ++a) {
        if (!next(line))
          return Error{where() + "the frame ends after " + std::to_string(a) + " of " +
                       std::to_string(atoms) + " atoms"};
        const auto w = words(line);
        if (w.size() != names.size())
          return Error{where() + "has " + std::to_string(w.size()) + " values, ATOMS names " +
                       std::to_string(names.size())};
        std::vector<double> v(w.size());
        for (std::size_t c = 0; c < w.size(); ++c)
          if (!number(w[c], v[c]))
            return Error{where() + "column '" + names[c] + "' holds '" + w[c] + "', not a number"};
        id.push_back(static_cast<long long>(v[col["id"]]));
        const int type = static_cast<int>(v[col["type"]]);
        if (type != 1 && type != 2)
          return Error{where() + "atom type " + std::to_string(type) +
                       " (rubble's decks use 1 small, 2 large)"};
        f.large.push_back(type == 2 ? 1 : 0);
        f.x.push_back(v[col["x"]]);
        f.y.push_back(v[col["y"]]);
        f.radius.push_back(v[col["radius"]]);
        if (has("angle")) f.angle.push_back(v[col["angle"]]);
        if (has("vx") && has("vy")) {
          f.vx.push_back(v[col["vx"]]);
          f.vy.push_back(v[col["vy"]]);
        }
        if (has("omegaz")) f.omega.push_back(v[col["omegaz"]]);
      }
      sortById(f, id);
      frames.push_back(std::move(f));
      step = -1;
    }
  }
  if (frames.empty()) return Error{path + ": no complete frame (not a LAMMPS dump?)"};
  return frames;
}

Result<std::vector<ImportedFrame>> readExtendedXyz(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{"cannot read '" + path + "'"};
  std::vector<ImportedFrame> frames;
  std::string line;
  int lineNo = 0;
  while (true) {
    ++lineNo;
    if (!std::getline(in, line)) break;
    if (words(line).empty()) continue;
    double count;
    if (!number(words(line)[0], count))
      return Error{path + ":" + std::to_string(lineNo) + ": expected a grain count"};
    std::string comment;
    ++lineNo;
    if (!std::getline(in, comment)) return Error{path + ": frame without a comment line"};
    // Properties=name:type:cols:... gives each column's position.
    const std::size_t p = comment.find("Properties=");
    if (p == std::string::npos)
      return Error{path + ":" + std::to_string(lineNo) + ": no Properties= (not extended XYZ)"};
    std::string props = comment.substr(p + 11, comment.find(' ', p) - p - 11);
    std::map<std::string, std::size_t> col;
    std::size_t at = 0;
    {
      std::istringstream ps(props);
      std::vector<std::string> parts;
      for (std::string s; std::getline(ps, s, ':');) parts.push_back(s);
      for (std::size_t k = 0; k + 2 < parts.size(); k += 3) {
        col[parts[k]] = at;
        at += static_cast<std::size_t>(std::stoi(parts[k + 2]));
      }
    }
    for (const char* need : {"pos", "radius"})
      if (!col.count(need))
        return Error{path + ":" + std::to_string(lineNo) + ": Properties has no '" + need + "'"};
    if (!col.count("species") && !col.count("size_class"))
      return Error{path + ":" + std::to_string(lineNo) +
                   ": Properties has no species or size_class"};
    const std::size_t s = comment.find("Step=");
    if (s == std::string::npos)
      return Error{path + ":" + std::to_string(lineNo) +
                   ": no Step= (written by an older rubble export: export again)"};
    ImportedFrame f;
    f.step = std::stoll(comment.substr(s + 5));
    for (std::size_t a = 0; a < static_cast<std::size_t>(count); ++a) {
      ++lineNo;
      if (!std::getline(in, line)) return Error{path + ": the frame ends early"};
      const auto w = words(line);
      if (w.size() < at) return Error{path + ":" + std::to_string(lineNo) + ": too few columns"};
      auto val = [&](const char* name, std::size_t k = 0) {
        double v = 0.0;
        number(w[col[name] + k], v);
        return v;
      };
      f.x.push_back(val("pos"));
      f.y.push_back(val("pos", 1));
      f.radius.push_back(val("radius"));
      if (col.count("size_class"))
        f.large.push_back(val("size_class") == 2.0 ? 1 : 0);
      else
        f.large.push_back(w[col["species"]] == "He" ? 1 : 0);
      if (col.count("angle")) f.angle.push_back(val("angle"));
    }
    frames.push_back(std::move(f));
  }
  if (frames.empty()) return Error{path + ": no frame"};
  return frames;
}

}  // namespace rubble::sim
