// Figure of bench/flywheel_study CSVs (docs/FLYWHEELS.md): left, the rotational energy at every
// period end against quakes, one curve per file; right, each file's mean rest-phase spin-down time
// of Σ J|ω| and the flywheel estimate Σ J|ω| / Σ μ f_n (R_i + R_j) against J* (read from the
// file name's "J<value>_" prefix; files without a finite J* are left out of the right panel).
// Run: build/bench/flywheel_plot OUT.png FILE.csv...

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "render/plot/plot.h"

namespace {

using Row = std::map<std::string, std::string>;

std::vector<Row> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<Row> rows;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
  };
  if (!std::getline(in, line)) return rows;
  header = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    Row r;
    for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k) r[header[k]] = cells[k];
    rows.push_back(r);
  }
  return rows;
}

double number(const Row& r, const std::string& key) {
  const auto it = r.find(key);
  return it == r.end() ? std::nan("") : std::strtod(it->second.c_str(), nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  namespace plot = rubble::render::plot;
  if (argc < 3) {
    std::fprintf(stderr, "usage: flywheel_plot OUT.png FILE.csv...\n");
    return 2;
  }
  plot::Panel energy, times;
  energy.title = "rotational energy at the period ends";
  energy.xLabel = "quakes n";
  energy.yLabel = "E_rot [J]";
  energy.yLog = true;
  energy.yMax = 1e4;  // room for the legend above the curves
  energy.legendTopLeft = false;
  times.title = "spin-down at rest";
  times.xLabel = "J*";
  times.yLabel = "time [s]";
  times.xLog = times.yLog = true;
  plot::Series spinDown, flywheel;
  spinDown.label = "Σ J|ω| / (−d/dt Σ J|ω|), measured";
  flywheel.label = "flywheel estimate";
  spinDown.marker = plot::Marker::Circle;
  flywheel.marker = plot::Marker::Square;
  flywheel.dashed = true;
  for (int a = 2; a < argc; ++a) {
    const std::string path = argv[a];
    const auto rows = readCsv(path);
    std::string name = path.substr(path.find_last_of('/') + 1);
    name = name.substr(0, name.find('_'));
    plot::Series s;
    s.label = "J* = " + name.substr(1);
    double sd = 0, fw = 0;
    int nsd = 0, nfw = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const Row& r = rows[k];
      // A period ends with the last row of its quake number.
      const bool periodEnd = k + 1 == rows.size() || rows[k + 1].at("quake") != r.at("quake");
      if (periodEnd && number(r, "rot1") > 0) {
        s.x.push_back(number(r, "quake"));
        s.y.push_back(number(r, "rot1"));
      }
      if (r.at("phase") == "rest" && r.at("quake") != "0") {
        if (std::isfinite(number(r, "spin_down_time"))) sd += number(r, "spin_down_time"), ++nsd;
        if (std::isfinite(number(r, "flywheel_time"))) fw += number(r, "flywheel_time"), ++nfw;
      }
    }
    const double j = std::strtod(name.c_str() + 1, nullptr);
    if (!s.x.empty()) energy.series.push_back(s);
    if (std::isfinite(j) && j > 0 && nsd > 0 && nfw > 0) {
      spinDown.x.push_back(j);
      spinDown.y.push_back(sd / nsd);
      flywheel.x.push_back(j);
      flywheel.y.push_back(fw / nfw);
    }
  }
  // By J*, whatever the order of the files.
  auto byX = [](plot::Series& a) {
    std::vector<std::size_t> k(a.x.size());
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = i;
    std::sort(k.begin(), k.end(), [&](std::size_t p, std::size_t q) { return a.x[p] < a.x[q]; });
    plot::Series b = a;
    for (std::size_t i = 0; i < k.size(); ++i) b.x[i] = a.x[k[i]], b.y[i] = a.y[k[i]];
    a = b;
  };
  byX(spinDown);
  byX(flywheel);
  times.series = {spinDown, flywheel};
  times.legendTopLeft = true;
  plot::Figure fig;
  fig.width = 1500;
  fig.height = 650;
  fig.panels = {energy, times};
  plot::gridLayout(fig, 1, 2);
  for (plot::Panel& p : fig.panels) p.left += 0.03;  // room for the y labels
  if (auto st = plot::savePlot(fig, argv[1]); !st) {
    std::fprintf(stderr, "%s\n", st.error().message.c_str());
    return 1;
  }
  std::printf("wrote %s\n", argv[1]);
  return 0;
}
