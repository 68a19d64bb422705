#include "render/plot/report.h"

#include <filesystem>

#include "render/plot/paper_figures.h"
#include "sim/io/atomic_file.h"
#include "sim/io/point_table.h"
#include "sim/io/report_files.h"

namespace rubble::render::plot {

sim::Result<ReportOutcome> writeReport(const std::vector<sim::RunRecord>& runs,
                                       const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return sim::ioError("cannot create '" + dir + "': " + ec.message());
  ReportOutcome out;
  for (const sim::RunRecord& r : runs) out.fitted += sim::shownFit(r.analysis).ok() ? 1 : 0;
  for (auto& [name, fig] : paperFigures(runs)) {
    bool empty = true;
    for (const Panel& p : fig.panels) empty = empty && p.series.empty();
    if (empty) {
      out.skipped.push_back(name + ": no run has the values it needs (a converged fit)");
      continue;
    }
    if (sim::Status s = savePlot(fig, dir + "/" + name); !s)
      out.failed.push_back(s.error().message);
    else
      out.figures.push_back(name);
  }
  // Per parameter point, mean ± standard error over the seeds (one row per run above).
  const std::vector<sim::PointStats> points = sim::groupByPoint(runs);
  for (const auto& [file, text] : {std::pair<std::string, std::string>{
                                       dir + "/report.md", sim::reportMarkdown(runs, out.figures)},
                                   {dir + "/report.json", sim::reportJson(runs)},
                                   {dir + "/points.md", sim::pointTableMarkdown(points)},
                                   {dir + "/points.csv", sim::pointTableCsv(points)},
                                   {dir + "/points.json", sim::pointTableJson(points)}})
    if (sim::Status s = sim::writeFileAtomic(file, text); !s) return s.error();
  return out;
}

}  // namespace rubble::render::plot
