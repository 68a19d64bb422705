#include "sim/io/sweep_spec.h"

#ifdef RUBBLE_FUZZ_TOML
// The fuzz build compiles toml++ in (sim/io/CMakeLists.txt) the way Debian builds the library
// rubble links: without its debug asserts, whose preconditions malformed input breaks before
// toml++ reports it as a parse error anyway (e.g. "[[[[}": upstream marzer/tomlplusplus#301).
// What is undefined behaviour there too (an "unreachable" reached) is still caught by UBSan.
#define TOML_ASSERT(expr) static_cast<void>(0)
#endif
#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>

#include "sim/io/scene_io.h"
#include "sim/io/toml_text.h"

namespace rubble::sim {
namespace {

std::string at(const std::string& source, const toml::node& node) {
  const auto line = node.source().begin.line;
  return line > 0 ? source + ":" + std::to_string(line) : source;
}

// A TOML scalar as the text --set takes: numbers in their shortest exact form, strings as is.
Result<std::string> scalarText(const toml::node& node, const std::string& where) {
  if (auto i = node.as_integer()) return std::to_string(i->get());
  if (auto f = node.as_floating_point()) {
    const double v = f->get();
    if (std::isinf(v)) return std::string(v > 0 ? "inf" : "-inf");
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  }
  if (auto b = node.as_boolean()) return std::string(b->get() ? "true" : "false");
  if (auto s = node.as_string()) return s->get();
  return Error{where + ": expected a number, a string or a boolean"};
}

// The short name of a key in directory names: its last component ("contact.mu" → "mu").
std::string shortName(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// Characters that are safe in a directory name on every file system rubble meets.
std::string safe(const std::string& s) {
  std::string out;
  for (char c : s)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ||
            c == '+')
               ? c
               : '_';
  return out;
}

}  // namespace

Result<SweepSpec> parseSweepSpec(std::string_view text, const std::string& source) {
  auto ascii = asciiToml(text, source);
  if (!ascii) return ascii.error();
  toml::table table;
  try {
    table = toml::parse(*ascii, source);
  } catch (const toml::parse_error& e) {
    return Error{source + ":" + std::to_string(e.source().begin.line) + ": " +
                 std::string(e.description())};
  }
  static const std::set<std::string> kKeys = {
      "name", "scene", "quakes", "seeds", "backends", "combine", "frames", "parameters", "set"};
  for (const auto& [k, node] : table)
    if (!kKeys.count(std::string(k.str())))
      return Error{at(source, node) + ": unknown key '" + std::string(k.str()) +
                   "' (a sweep file holds name, scene, quakes, seeds, backends, combine, frames, "
                   "[parameters] and [set])"};
  SweepSpec spec;
  spec.name = table["name"].value_or(std::filesystem::path(source).stem().string());

  const auto scene = table["scene"].value<std::string>();
  if (!scene) return Error{source + ": 'scene' (the base scene file) is required"};
  const std::filesystem::path base = std::filesystem::path(source).parent_path();
  spec.scenePath = std::filesystem::path(*scene).is_absolute() ? *scene : (base / *scene).string();

  const auto quakes = table["quakes"].value<std::int64_t>();
  if (!quakes || *quakes < 0)
    return Error{source + ": 'quakes' (quakes per job, an integer >= 0) is required"};
  spec.quakes = *quakes;

  if (const toml::node* seeds = table.get("seeds")) {
    if (auto n = seeds->as_integer()) {
      if (n->get() < 1) return Error{at(source, *seeds) + ": seeds = N needs N >= 1"};
      for (std::int64_t s = 1; s <= n->get(); ++s)
        spec.seeds.push_back(static_cast<std::uint64_t>(s));
    } else if (auto list = seeds->as_array()) {
      if (list->empty()) return Error{at(source, *seeds) + ": 'seeds' is an empty list"};
      for (const toml::node& s : *list) {
        auto v = s.value<std::int64_t>();
        if (!v || *v < 0) return Error{at(source, s) + ": a seed is an integer >= 0"};
        spec.seeds.push_back(static_cast<std::uint64_t>(*v));
      }
      if (std::set<std::uint64_t>(spec.seeds.begin(), spec.seeds.end()).size() != spec.seeds.size())
        return Error{at(source, *seeds) + ": 'seeds' repeats a seed"};
    } else {
      return Error{at(source, *seeds) + ": 'seeds' is a list of integers or a count"};
    }
  } else {
    spec.seeds = {1};
  }

  if (const toml::node* b = table.get("backends")) {
    const toml::array* list = b->as_array();
    if (!list) return Error{at(source, *b) + ": 'backends' is a list of names"};
    if (list->empty()) return Error{at(source, *b) + ": 'backends' is an empty list"};
    for (const toml::node& n : *list) {
      auto v = n.value<std::string>();
      if (!v) return Error{at(source, n) + ": a backend is a name (\"soft\", \"box2d\")"};
      spec.backends.push_back(*v);
    }
  }

  const std::string combine = table["combine"].value_or(std::string("grid"));
  if (combine != "grid" && combine != "zip")
    return Error{source + ": combine = '" + combine + "' (grid or zip)"};
  spec.zip = combine == "zip";
  spec.frames = table["frames"].value_or(false);

  const std::vector<std::string> keys = sceneKeys();
  auto isSceneKey = [&](const std::string& k) {
    return std::find(keys.begin(), keys.end(), k) != keys.end();
  };
  if (const toml::node* p = table.get("parameters")) {
    const toml::table* params = p->as_table();
    if (!params) return Error{at(source, *p) + ": [parameters] is a table of key = [values]"};
    for (const auto& [k, node] : *params) {
      const std::string key(k.str());
      if (key == "init.seed") return Error{at(source, node) + ": vary the seed with 'seeds'"};
      if (key == "backend") return Error{at(source, node) + ": vary the backend with 'backends'"};
      if (!isSceneKey(key))
        return Error{at(source, node) + ": '" + key +
                     "' is not a scene key (rubble keys lists them; quote dotted keys: "
                     "\"contact.mu\" = [...])"};
      SweepParameter param{key, {}};
      if (const toml::array* list = node.as_array()) {
        if (list->empty()) return Error{at(source, node) + ": '" + key + "' is an empty list"};
        for (const toml::node& v : *list) {
          auto t = scalarText(v, at(source, v));
          if (!t) return t.error();
          param.values.push_back(*t);
        }
      } else {
        return Error{at(source, node) + ": '" + key + "' must be a list of values"};
      }
      spec.parameters.push_back(std::move(param));
    }
  }
  std::sort(spec.parameters.begin(), spec.parameters.end(),
            [](const SweepParameter& a, const SweepParameter& b) { return a.key < b.key; });
  if (spec.zip)
    for (const SweepParameter& p : spec.parameters)
      if (p.values.size() != spec.parameters.front().values.size())
        return Error{source + ": combine = \"zip\" needs lists of one length ('" +
                     spec.parameters.front().key + "' has " +
                     std::to_string(spec.parameters.front().values.size()) + ", '" + p.key + "' " +
                     std::to_string(p.values.size()) + ")"};

  if (const toml::node* s = table.get("set")) {
    const toml::table* sets = s->as_table();
    if (!sets) return Error{at(source, *s) + ": [set] is a table of key = value"};
    for (const auto& [k, node] : *sets) {
      const std::string key(k.str());
      if (!isSceneKey(key))
        return Error{at(source, node) + ": '" + key +
                     "' is not a scene key (rubble keys lists them)"};
      for (const SweepParameter& p : spec.parameters)
        if (p.key == key) return Error{at(source, node) + ": '" + key + "' is both set and varied"};
      auto t = scalarText(node, at(source, node));
      if (!t) return t.error();
      spec.fixed.emplace_back(key, *t);
    }
  }
  return spec;
}

std::size_t sweepJobCount(const SweepSpec& spec) {
  std::size_t points = 1;
  if (spec.zip) {
    points = spec.parameters.empty() ? 1 : spec.parameters.front().values.size();
  } else {
    for (const SweepParameter& p : spec.parameters) {
      // Saturate instead of overflowing: only "more than the limit" matters past it.
      points = points > kMaxSweepJobs * 1000 ? points : points * p.values.size();
    }
  }
  return points * std::max<std::size_t>(1, spec.backends.size()) * spec.seeds.size();
}

Result<SceneDef> jobScene(const SceneDef& base, const SweepJob& job) {
  SceneDef scene = base;
  for (const std::string& s : job.sets)
    if (Status st = applyOverride(scene, s); !st)
      return Error{"job " + std::to_string(job.index) + " (" + job.id + "): " + st.error().message};
  return scene;
}

Result<std::vector<SweepJob>> expandSweep(const SweepSpec& spec, const SceneDef& base) {
  std::vector<std::vector<std::pair<std::string, std::string>>> points;
  if (spec.parameters.empty()) {
    points.emplace_back();
  } else if (spec.zip) {
    for (std::size_t i = 0; i < spec.parameters.front().values.size(); ++i) {
      points.emplace_back();
      for (const SweepParameter& p : spec.parameters)
        points.back().emplace_back(p.key, p.values[i]);
    }
  } else {
    points.emplace_back();
    for (const SweepParameter& p : spec.parameters) {
      std::vector<std::vector<std::pair<std::string, std::string>>> next;
      for (const auto& partial : points)
        for (const std::string& v : p.values) {
          next.push_back(partial);
          next.back().emplace_back(p.key, v);
        }
      points = std::move(next);
    }
  }
  const std::vector<std::string> backends =
      spec.backends.empty() ? std::vector<std::string>{base.backend} : spec.backends;
  const std::size_t total = points.size() * backends.size() * spec.seeds.size();
  const int width = std::max<int>(3, static_cast<int>(std::to_string(total - 1).size()));
  std::vector<SweepJob> jobs;
  for (const auto& point : points)
    for (const std::string& backend : backends)
      for (std::uint64_t seed : spec.seeds) {
        SweepJob job;
        job.index = jobs.size();
        job.point = point;
        job.backend = backend;
        job.seed = seed;
        std::string id = std::to_string(job.index);
        id = std::string(
                 static_cast<std::size_t>(std::max<int>(0, width - static_cast<int>(id.size()))),
                 '0') +
             id;
        for (const auto& [k, v] : point) id += "-" + shortName(k) + v;
        if (backends.size() > 1) id += "-" + backend;
        id += "-seed" + std::to_string(seed);
        job.id = safe(id);
        for (const auto& [k, v] : spec.fixed) job.sets.push_back(k + "=" + v);
        for (const auto& [k, v] : point) job.sets.push_back(k + "=" + v);
        job.sets.push_back("backend=" + backend);
        job.sets.push_back("init.seed=" + std::to_string(seed));
        if (auto scene = jobScene(base, job); !scene) return scene.error();
        jobs.push_back(std::move(job));
      }
  return jobs;
}

std::string sweepJobsCsv(const SweepSpec& spec, const std::vector<SweepJob>& jobs) {
  std::string out = "job,id,backend,seed";
  for (const SweepParameter& p : spec.parameters) out += "," + p.key;
  out += ",quakes\n";
  for (const SweepJob& j : jobs) {
    out += std::to_string(j.index) + "," + j.id + "," + j.backend + "," + std::to_string(j.seed);
    for (const auto& [k, v] : j.point) out += "," + v;
    out += "," + std::to_string(spec.quakes) + "\n";
  }
  return out;
}

}  // namespace rubble::sim
