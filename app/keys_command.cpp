// rubble keys [--markdown]: every scene key with its default, unit, range and meaning.
// rubble columns: every series.csv column with its unit and meaning (markdown).

#include <cmath>
#include <cstdio>

#include "app/cli_args.h"
#include "app/commands.h"
#include "sim/scene.h"
#include "sim/io/scene_io.h"
#include "sim/io/scene_params.h"
#include "sim/analysis/series.h"
#include "sim/io/series_csv.h"

namespace rubble::app {

int keysCommand(const std::vector<std::string>& argv) {
  const std::vector<OptionSpec> specs = {{"markdown", false, false, "a markdown table"}};
  auto args = parseArgs("keys", specs, argv);
  if (!args || !args->positional.empty()) {
    std::fprintf(stderr, "usage: rubble keys [--markdown]\n");
    return kExitUsage;
  }
  if (!args->has("markdown")) {
    std::fputs(sim::formatScene(sim::SceneDef{}).c_str(), stdout);
    return kExitOk;
  }
  sim::SceneDef defaults;
  std::printf("| key | default | unit | range | meaning |\n|---|---|---|---|---|\n");
  for (const sim::Param& p : sim::sceneParams()) {
    const std::string value = sim::formatParamValue(p, defaults);
    std::string range;
    if (p.kind == sim::ParamKind::Double || p.kind == sim::ParamKind::Int) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "[%g, %g]", p.lo, p.hi);
      range = buf;
    } else if (p.choices) {
      range = p.choices;
      for (char& c : range)
        if (c == '|') c = '/';  // a bare pipe would split the markdown cell
    }
    std::printf("| `%s` | %s | %s | %s | %s |\n", p.key, value.c_str(), p.unit, range.c_str(),
                p.doc);
  }
  return kExitOk;
}

int columnsCommand(const std::vector<std::string>& argv) {
  if (!argv.empty()) {
    std::fprintf(stderr, "usage: rubble columns\n");
    return kExitUsage;
  }
  std::printf("| column | unit | meaning |\n|---|---|---|\n");
  for (const sim::SeriesColumn& c : sim::seriesColumns())
    std::printf("| `%s` | %s | %s |\n", c.name, c.unit, c.doc);
  return kExitOk;
}

}  // namespace rubble::app
