#include "app/view/view_query.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace rubble::app::view {
namespace {

const std::vector<std::string> kFrameNames = {
    "frame", "runs", "lead",  "w",      "h",        "cx",  "cy", "hw",
    "color", "since", "cmap", "marks", "chains", "overlays", "bar", "fmt"};
const std::vector<std::string> kMovieNames = {"from", "to", "every", "fps"};

sim::Status bad(const std::string& name, const std::string& value, const std::string& allowed) {
  return sim::Error{"parameter " + name + "='" + value + "': " + allowed};
}

sim::Result<long long> whole(const std::string& name, const std::string& v, long long lo,
                             long long hi) {
  long long x = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || end != v.data() + v.size() || x < lo || x > hi)
    return bad(name, v,
               "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi))
        .error();
  return x;
}

sim::Result<double> real(const std::string& name, const std::string& v, double lo, double hi) {
  char* end = nullptr;
  const double x = v.empty() ? NAN : std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x) || x < lo || x > hi)
    return bad(name, v,
               "expected a number from " + std::to_string(lo) + " to " + std::to_string(hi))
        .error();
  return x;
}

sim::Result<bool> flag(const std::string& name, const std::string& v) {
  if (v == "1" || v == "true" || v == "on") return true;
  if (v == "0" || v == "false" || v == "off") return false;
  return bad(name, v, "expected 1 or 0").error();
}

sim::Status onlyKnown(const QueryParams& params, const std::vector<std::string>& a,
                      const std::vector<std::string>& b) {
  for (const auto& [name, value] : params) {
    if (name == "token") continue;  // checked before routing
    if (std::find(a.begin(), a.end(), name) == a.end() &&
        std::find(b.begin(), b.end(), name) == b.end()) {
      std::string known;
      for (const auto& k : a) known += (known.empty() ? "" : ", ") + k;
      for (const auto& k : b) known += ", " + k;
      return sim::Error{"unknown parameter '" + name + "' (known: " + known + ")"};
    }
  }
  return sim::okStatus();
}

}  // namespace

sim::Result<std::optional<std::string>> single(const QueryParams& params, const std::string& name) {
  const auto range = params.equal_range(name);
  if (range.first == range.second) return std::optional<std::string>{};
  if (std::next(range.first) != range.second)
    return sim::Error{"parameter " + name + " is given more than once"};
  return std::optional<std::string>{range.first->second};
}

sim::Result<FrameQuery> parseFrameQuery(const QueryParams& params, const QueryLimits& limits,
                                        const std::vector<std::string>& extra) {
  std::vector<std::string> others = extra;
  if (sim::Status s = onlyKnown(params, kFrameNames, others); !s) return s.error();
  FrameQuery q;
  // Each parameter: its text if given (an error if given twice), then its own check.
  auto get = [&](const std::string& name) { return single(params, name); };
#define RUBBLE_VIEW_GET(name, var)    \
  auto var##_ = get(name);            \
  if (!var##_) return var##_.error(); \
  const std::optional<std::string>& var = *var##_
  RUBBLE_VIEW_GET("frame", frame);
  RUBBLE_VIEW_GET("runs", runs);
  RUBBLE_VIEW_GET("lead", lead);
  RUBBLE_VIEW_GET("w", w);
  RUBBLE_VIEW_GET("h", h);
  RUBBLE_VIEW_GET("cx", cx);
  RUBBLE_VIEW_GET("cy", cy);
  RUBBLE_VIEW_GET("hw", hw);
  RUBBLE_VIEW_GET("color", color);
  RUBBLE_VIEW_GET("since", since);
  RUBBLE_VIEW_GET("cmap", cmap);
  RUBBLE_VIEW_GET("marks", marks);
  RUBBLE_VIEW_GET("chains", chains);
  RUBBLE_VIEW_GET("overlays", overlays);
  RUBBLE_VIEW_GET("bar", bar);
  RUBBLE_VIEW_GET("fmt", fmt);
#undef RUBBLE_VIEW_GET
  if (frame) {
    auto v = whole("frame", *frame, 0, 1LL << 40);
    if (!v) return v.error();
    q.frame = static_cast<std::size_t>(*v);
  }
  if (runs) {
    std::size_t start = 0;
    const std::string& text = *runs;
    while (start <= text.size()) {
      const std::size_t comma = std::min(text.find(',', start), text.size());
      auto v = whole("runs", text.substr(start, comma - start), 0,
                     static_cast<long long>(limits.runs) - 1);
      if (!v)
        return bad("runs", text,
                   "expected run indices 0.." + std::to_string(limits.runs - 1) +
                       " separated by commas")
            .error();
      q.runs.push_back(static_cast<std::size_t>(*v));
      start = comma + 1;
    }
  }
  if (lead) {
    auto v = whole("lead", *lead, 0, static_cast<long long>(limits.runs) - 1);
    if (!v) return v.error();
    q.lead = static_cast<std::size_t>(*v);
    if (!q.runs.empty() && std::find(q.runs.begin(), q.runs.end(), *q.lead) == q.runs.end())
      return bad("lead", *lead, "expected one of the runs shown (runs=" + *runs + ")").error();
  }
  for (auto [name, text, out] : {std::tuple{"w", &w, &q.width}, std::tuple{"h", &h, &q.height}}) {
    if (!*text) continue;
    auto v = whole(name, **text, 16, limits.maxSide);
    if (!v) return v.error();
    *out = static_cast<int>(*v);
  }
  if (cx || cy || hw) {
    if (!(cx && cy && hw)) return sim::Error{"parameters cx, cy and hw go together (a window)"};
    auto x = real("cx", *cx, -1e6, 1e6);
    if (!x) return x.error();
    auto y = real("cy", *cy, -1e6, 1e6);
    if (!y) return y.error();
    auto half = real("hw", *hw, 1e-3, 1e6);
    if (!half) return half.error();
    q.view = render::View{*x, *y, *half};
  }
  if (color) {
    auto mode = render::parseColorBy(*color);
    if (!mode)
      return bad("color", *color, "expected size, speed, spin, displacement or population").error();
    q.color = *mode;
  }
  if (fmt) {
    if (*fmt != "jpeg" && *fmt != "png") return bad("fmt", *fmt, "expected jpeg or png").error();
    q.png = *fmt == "png";
  }
  if (since) {
    auto v = whole("since", *since, 0, 1LL << 40);
    if (!v) return v.error();
    q.since = *v;
  }
  if (cmap) {
    if (std::find(limits.colormaps.begin(), limits.colormaps.end(), *cmap) ==
        limits.colormaps.end()) {
      std::string names;
      for (const auto& n : limits.colormaps) names += (names.empty() ? "" : ", ") + n;
      return bad("cmap", *cmap, "expected one of " + names).error();
    }
    q.colormap = *cmap;
  }
  for (auto [name, text, out] :
       {std::tuple{"marks", &marks, &q.marks}, std::tuple{"chains", &chains, &q.chains},
        std::tuple{"overlays", &overlays, &q.overlays}, std::tuple{"bar", &bar, &q.colorBar}}) {
    if (!*text) continue;
    auto v = flag(name, **text);
    if (!v) return v.error();
    *out = *v;
  }
  return q;
}

sim::Result<MovieQuery> parseMovieQuery(const QueryParams& params, const QueryLimits& limits) {
  auto look = parseFrameQuery(params, limits, kMovieNames);
  if (!look) return look.error();
  MovieQuery m;
  m.look = *look;
  for (const std::string& name : kMovieNames) {
    auto text = single(params, name);
    if (!text) return text.error();
    if (!*text) {
      if (name == "from" || name == "to")
        return sim::Error{"parameter " + name + " is required (a quake)"};
      continue;
    }
    const long long hi = name == "fps" ? 240 : name == "every" ? 1000000 : 1LL << 40;
    auto v = whole(name, **text, name == "every" || name == "fps" ? 1 : 0, hi);
    if (!v) return v.error();
    if (name == "from") m.from = *v;
    if (name == "to") m.to = *v;
    if (name == "every") m.every = *v;
    if (name == "fps") m.fps = static_cast<int>(*v);
  }
  if (m.to < m.from)
    return sim::Error{"parameters from=" + std::to_string(m.from) +
                      " and to=" + std::to_string(m.to) + ": from must not come after to"};
  return m;
}

}  // namespace rubble::app::view
