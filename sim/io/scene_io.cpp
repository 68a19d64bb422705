#include "sim/io/scene_io.h"

#include <cstdio>

#ifdef RUBBLE_FUZZ_TOML
// The fuzz build compiles toml++ in (sim/io/CMakeLists.txt) the way Debian builds the library
// rubble links: without its debug asserts, whose preconditions malformed input breaks before
// toml++ reports it as a parse error anyway (e.g. "[[[[}": upstream marzer/tomlplusplus#301).
// What is undefined behaviour there too (an "unreachable" reached) is still caught by UBSan.
#define TOML_ASSERT(expr) static_cast<void>(0)
#endif
#include <toml++/toml.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sim/io/atomic_file.h"
#include "sim/io/scene_params.h"
#include "sim/io/toml_text.h"

namespace rubble::sim {
namespace {

std::string formatNumber(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back exactly
  std::string s(buf, res.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

// A TOML basic string that reads back as `v`: quotes, backslashes and every control character
// escaped (TOML forbids them raw; a name with a newline once made an unresumable checkpoint).
std::string quoted(const std::string& v) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out = "\"";
  for (char c : v) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += "\\u00";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string rangeText(const Param& p) {
  return "[" + formatNumber(p.lo) + ", " + formatNumber(p.hi) + "]";
}

std::string where(std::string_view source, const toml::node& node) {
  std::ostringstream os;
  os << source;
  if (node.source().begin.line > 0) os << ":" << node.source().begin.line;
  return os.str();
}

// The value as the message quotes it (abbreviated: a 100 kB value is not echoed whole).
// Arrays and tables are written element by element: toml++ 3.3's own printer of an array
// reaches undefined behaviour for a double below 1 in it (log10 < 0 cast to size_t, found by the
// scene fuzzer: seed regress-array-small-double).
std::string valueText(const toml::node& node) {
  std::ostringstream os;
  if (const toml::array* a = node.as_array()) {
    os << "[";
    for (std::size_t i = 0; i < a->size(); ++i) os << (i ? ", " : "") << valueText(*a->get(i));
    os << "]";
  } else if (node.is_table()) {
    os << "{…}";
  } else {
    node.visit([&](auto&& v) { os << v; });
  }
  return abbreviate(os.str());
}

// True when some key lives under `prefix` ("grains" for grains.n_large): a table of that name
// is a section of the scene.
bool isSection(const std::string& prefix) {
  for (const Param& p : sceneParams())
    if (std::string_view(p.key).starts_with(prefix + ".")) return true;
  return false;
}

std::string sectionNames() {
  std::string names;
  for (const Param& p : sceneParams()) {
    const std::string_view key = p.key;
    const auto dot = key.find('.');
    if (dot == std::string_view::npos) continue;
    const std::string section(key.substr(0, dot));
    if (names.find("[" + section + "]") == std::string::npos)
      names += (names.empty() ? "[" : ", [") + section + "]";
  }
  return names;
}

// Assigns one TOML value to the parameter, checking type and range.
Status assign(const Param& p, const toml::node& node, SceneDef& scene, const std::string& at) {
  void* ref = p.ref(scene);
  auto bad = [&](const std::string& why) {
    return Error{at + ": " + p.key + " = " + valueText(node) + " " + why + " (" + p.doc + ")"};
  };
  switch (p.kind) {
    case ParamKind::Bool:
      if (!node.is_boolean()) return bad("must be true or false");
      *static_cast<bool*>(ref) = node.as_boolean()->get();
      return okStatus();
    case ParamKind::String: {
      if (!node.is_string()) return bad("must be a string");
      std::string v = node.as_string()->get();
      if (p.choices) {
        std::string all = p.choices, item;
        std::istringstream is(all);
        bool found = false;
        while (std::getline(is, item, '|')) found = found || item == v;
        if (!found) return bad("is not one of " + all);
      }
      *static_cast<std::string*>(ref) = v;
      return okStatus();
    }
    case ParamKind::Int:
    case ParamKind::Seed: {
      if (!node.is_integer()) return bad("must be an integer");
      const std::int64_t v = node.as_integer()->get();
      if (v < p.lo || v > p.hi) return bad("is out of range " + rangeText(p));
      if (p.kind == ParamKind::Int)
        *static_cast<int*>(ref) = static_cast<int>(v);
      else
        *static_cast<std::uint64_t*>(ref) = static_cast<std::uint64_t>(v);
      return okStatus();
    }
    case ParamKind::Double: {
      double v;
      if (p.zeroMeansAuto && node.is_string() && node.as_string()->get() == "auto") {
        v = 0.0;
      } else if (node.is_integer()) {
        v = static_cast<double>(node.as_integer()->get());
      } else if (node.is_floating_point()) {
        v = node.as_floating_point()->get();
      } else {
        return bad(p.zeroMeansAuto ? "must be a number or \"auto\"" : "must be a number");
      }
      if (std::isnan(v)) return bad("is not a number");
      if (!(p.zeroMeansAuto && v == 0.0) && (v < p.lo || v > p.hi))
        return bad("is out of range " + rangeText(p) +
                   (p.unit[0] ? std::string(" ") + p.unit : ""));
      *static_cast<double*>(ref) = v;
      return okStatus();
    }
  }
  return bad("has an unsupported type");
}

Status readTable(const toml::table& table, const std::string& prefix, SceneDef& scene,
                 std::string_view source) {
  for (auto&& [k, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    const Param* p = findParam(key.c_str());
    const std::string at = where(source, node);
    if (const toml::table* sub = node.as_table()) {
      // A table is a section or nothing: [contact.mu] and dt = {} would otherwise be read as
      // empty sections and leave the key at its default without a word.
      if (p) return Error{at + ": " + key + " is a value (" + p->doc + "), not a table"};
      if (!isSection(key))
        return Error{at + ": unknown table [" + abbreviate(key) + "] (the tables are " +
                     sectionNames() + ")"};
      Status s = readTable(*sub, key, scene, source);
      if (!s) return s;
      continue;
    }
    if (!p) {
      std::string known;
      for (const Param& q : sceneParams()) {
        const std::string qk = q.key;
        if (qk.rfind(prefix, 0) == 0) known += (known.empty() ? "" : ", ") + qk;
      }
      return Error{at + ": unknown key '" + abbreviate(key) + "'" +
                   (known.empty() ? "" : " (keys here: " + known + ")")};
    }
    Status s = assign(*p, node, scene, at);
    if (!s) return s;
  }
  return okStatus();
}

}  // namespace

Result<SceneDef> parseScene(std::string_view text, std::string_view source) {
  auto ascii = asciiToml(text, source);
  if (!ascii) return ascii.error();
  toml::table table;
  try {
    table = toml::parse(*ascii, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ":" << e.source().begin.line << ": not valid TOML: " << e.description();
    return Error{os.str()};
  }
  SceneDef scene;
  Status s = readTable(table, "", scene, source);
  if (!s) return s.error();
  s = validateScene(scene);
  if (!s) return Error{std::string(source) + ": " + s.error().message};
  return scene;
}

Result<SceneDef> loadScene(const std::string& path) {
  constexpr std::size_t kMaxSceneBytes = 1 << 20;  // a resolved scene is ~4 kB
  auto text = readFile(path, kMaxSceneBytes);
  if (!text) return Error{"scene file: " + text.error().message};
  return parseScene(*text, path);
}

Status applyOverride(SceneDef& scene, std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    return Error{"--set '" + abbreviate(assignment) + "' must have the form section.key=value"};
  const std::string key(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  const Param* p = findParam(key.c_str());
  if (!p) return Error{"--set: unknown key '" + abbreviate(key) + "' (rubble keys lists them)"};
  toml::table parsed;
  bool isToml = false;
  if (auto line = asciiToml("v = " + value, "--set")) {
    try {
      parsed = toml::parse(*line);
      isToml = true;
    } catch (const toml::parse_error&) {
    }
  }
  if (!isToml) {
    // A bare word is a string (--set backend=box2d), if it is printable text: control bytes or
    // broken UTF-8 would be written into scene.toml and the checkpoint, which could then never
    // be read back.
    for (char c : value)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
        return Error{"--set " + key + ": '" + abbreviate(value) +
                     "' is not a TOML value (quote a string: --set " + key + "='\"text\"')"};
    parsed = toml::table{{"v", value}};
  }
  SceneDef trial = scene;
  Status s = assign(*p, *parsed.get("v"), trial, "--set");
  if (!s) return s;
  s = validateScene(trial);
  if (!s) return Error{"--set " + key + ": " + s.error().message};
  scene = trial;
  return okStatus();
}

Status validateScene(const SceneDef& s) {
  auto range = [](const char* what, double lo, double hi) -> Status {
    if (lo > hi)
      return Error{std::string(what) + ": min " + formatNumber(lo) + " exceeds max " +
                   formatNumber(hi)};
    return okStatus();
  };
  if (Status r = range("grains.large_min/large_max", s.grains.largeMin, s.grains.largeMax); !r)
    return r;
  if (Status r = range("grains.small_min/small_max", s.grains.smallMin, s.grains.smallMax); !r)
    return r;
  if (s.grainCount() < 1) return Error{"grains.n_large + grains.n_small must be at least 1"};
  if (s.quake.duration >= s.quake.period)
    return Error{"quake.duration = " + formatNumber(s.quake.duration) +
                 " must be shorter than quake.period = " + formatNumber(s.quake.period)};
  return okStatus();
}

std::string formatParamValue(const Param& p, SceneDef& scene) {
  std::ostringstream os;
  void* ref = p.ref(scene);
  switch (p.kind) {
    case ParamKind::Bool:
      os << (*static_cast<bool*>(ref) ? "true" : "false");
      break;
    case ParamKind::String:
      os << quoted(*static_cast<std::string*>(ref));
      break;
    case ParamKind::Int:
      os << *static_cast<int*>(ref);
      break;
    case ParamKind::Seed:
      os << *static_cast<std::uint64_t*>(ref);
      break;
    case ParamKind::Double: {
      const double v = *static_cast<double*>(ref);
      if (p.zeroMeansAuto && v == 0.0)
        os << "\"auto\"";
      else
        os << formatNumber(v);
      break;
    }
  }
  return os.str();
}

std::string formatScene(const SceneDef& scene) {
  SceneDef copy = scene;  // Param::ref wants a mutable scene; nothing is written through it
  std::ostringstream os;
  os << "# rubble scene (format 1). Every key is written out; see docs/SCENE.md.\n";
  std::string section;
  for (const Param& p : sceneParams()) {
    const std::string key = p.key;
    const auto dot = key.find('.');
    const std::string sec = dot == std::string::npos ? "" : key.substr(0, dot);
    if (sec != section) {
      os << "\n[" << sec << "]\n";
      section = sec;
    }
    os << "# " << p.doc;
    if (p.unit[0]) os << " [" << p.unit << "]";
    if (p.kind == ParamKind::Double || p.kind == ParamKind::Int) os << "; range " << rangeText(p);
    if (p.choices) os << "; one of " << p.choices;
    os << "\n" << (dot == std::string::npos ? key : key.substr(dot + 1)) << " = ";
    os << formatParamValue(p, copy);
    os << "\n";
  }
  return os.str();
}

std::vector<SceneDifference> sceneDifferences(const SceneDef& a, const SceneDef& b) {
  SceneDef ca = a, cb = b;  // Param::ref wants mutable scenes; nothing is written through them
  std::vector<SceneDifference> out;
  for (const Param& p : sceneParams()) {
    std::string va = formatParamValue(p, ca), vb = formatParamValue(p, cb);
    if (va != vb) out.push_back({p.key, std::move(va), std::move(vb)});
  }
  return out;
}

std::vector<std::string> sceneDepartures(const SceneDef& scene) {
  std::vector<std::string> out;
  for (const SceneDifference& d : sceneDifferences(SceneDef{}, scene))
    if (d.key.rfind("departure.", 0) == 0) out.push_back(d.key + " = " + d.second);
  return out;
}

std::string describeDifferences(const std::vector<SceneDifference>& d, const std::string& a,
                                const std::string& b) {
  constexpr std::size_t kShown = 4;
  std::string text;
  for (std::size_t k = 0; k < d.size() && k < kShown; ++k)
    text += (k ? "; " : "") + d[k].key + " = " + abbreviate(d[k].first) + " in " + a + ", " +
            abbreviate(d[k].second) + " in " + b;
  if (d.size() > kShown) text += "; and " + std::to_string(d.size() - kShown) + " more";
  return text;
}

std::vector<std::string> sceneKeys() {
  std::vector<std::string> keys;
  for (const Param& p : sceneParams()) keys.emplace_back(p.key);
  return keys;
}

std::string sceneKeysMarkdown() {
  SceneDef defaults;
  std::string md = "| key | default | unit | range | meaning |\n|---|---|---|---|---|\n";
  for (const Param& p : sceneParams()) {
    const std::string value = formatParamValue(p, defaults);
    std::string range;
    if (p.kind == ParamKind::Double || p.kind == ParamKind::Int) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "[%g, %g]", p.lo, p.hi);
      range = buf;
    } else if (p.choices) {
      range = p.choices;
      for (char& c : range)
        if (c == '|') c = '/';  // a bare pipe would split the markdown cell
    }
    md += std::string("| `") + p.key + "` | " + value + " | " + p.unit + " | " + range + " | " +
          p.doc + " |\n";
  }
  return md;
}

}  // namespace rubble::sim
