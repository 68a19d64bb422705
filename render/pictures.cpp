#include "render/pictures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "sim/io/frame_select.h"
#include "sim/io/run_directory.h"

namespace rubble::render {
namespace {

std::string baseName(const std::string& run) {
  return std::filesystem::path(run).filename().string();
}

// Labels of side-by-side runs: each letter also names its run, by backend when those differ,
// else by directory.
std::vector<std::string> runLabels(const std::vector<sim::PileModel>& models,
                                   const std::vector<std::string>& runs) {
  bool backendsDiffer = false;
  for (const sim::PileModel& m : models) backendsDiffer |= m.backend != models[0].backend;
  std::vector<std::string> labels;
  for (std::size_t r = 0; r < runs.size(); ++r)
    labels.push_back(backendsDiffer ? models[r].backend : baseName(runs[r]));
  return labels;
}

sim::Result<std::vector<sim::TrajectoryReader>> openRuns(const std::vector<std::string>& runs) {
  if (runs.empty()) return sim::Error{"expected a RUN directory"};
  std::vector<sim::TrajectoryReader> readers;
  for (const std::string& run : runs) {
    auto reader = sim::openTrajectory(run);
    if (!reader) return reader.error();
    readers.push_back(std::move(*reader));
  }
  return readers;
}

}  // namespace

std::string assetDir() {
  const char* env = std::getenv("RUBBLE_ASSETS");
  return env && *env ? env : RUBBLE_ASSET_DIR;
}

sim::Result<PictureLook> defaultLook() {
  auto map = Colormap::load(kDefaultColormap, assetDir());
  if (!map) return map.error();
  PictureLook look;
  look.colormap = *map;
  return look;
}

std::vector<sim::PileFrame> GridPlan::panels() const {
  std::vector<sim::PileFrame> p;
  for (std::size_t k = 0; k < frames.size(); ++k) p.push_back({&models[modelOf[k]], &frames[k]});
  return p;
}

sim::Result<GridPlan> planRunGrid(const GridRequest& req) {
  if (req.quakes.empty() == req.times.empty())
    return sim::Error{"give quakes (e.g. 0,500,1000,2000) or times, not both"};
  auto readers = openRuns(req.runs);
  if (!readers) return readers.error();
  GridPlan plan;
  const std::size_t runs = readers->size(), rows = req.quakes.size() + req.times.size();
  std::vector<sim::Snapshot> byRun;  // run-major, reordered below
  for (std::size_t r = 0; r < runs; ++r) {
    const sim::TrajectoryReader& tr = (*readers)[r];
    plan.models.push_back(tr.header().pile);
    for (std::size_t row = 0; row < rows; ++row) {
      auto index = row < req.quakes.size()
                       ? sim::periodEndFrame(tr, req.quakes[row], plan.note)
                       : sim::nearestTimeFrame(tr, req.times[row - req.quakes.size()], plan.note);
      if (!index) return index.error();
      auto s = tr.read(*index);
      if (!s) return s.error();
      if (req.needContacts && !s->hasContacts)
        return sim::Error{"--chains: the frame of quake " + std::to_string(s->quake) + " in " +
                          req.runs[r] +
                          " holds no contacts; record them with rubble run --frames-contacts"};
      byRun.push_back(std::move(*s));
    }
  }
  // Panels row by row: one row per quake (or time), one column per run.
  const std::vector<std::string> names = runLabels(plan.models, req.runs);
  for (std::size_t row = 0; row < rows; ++row)
    for (std::size_t r = 0; r < runs; ++r) {
      plan.frames.push_back(std::move(byRun[r * rows + row]));
      plan.modelOf.push_back(r);
      plan.panelNames.push_back((runs > 1 ? baseName(req.runs[r]) + " " : std::string()) +
                                "quake " + std::to_string(plan.frames.back().quake));
    }
  const std::size_t n = plan.frames.size();
  if (!req.labels.empty()) {
    if (req.labels.size() != n)
      return sim::Error{"--labels has " + std::to_string(req.labels.size()) + " labels for " +
                        std::to_string(n) + " panels"};
    plan.labels = req.labels;
  } else {
    plan.labels.assign(n, "");
    if (n > 1)
      for (std::size_t k = 0; k < n; ++k) {
        plan.labels[k] = panelLetter(static_cast<int>(k));
        if (runs > 1) plan.labels[k] += " " + names[plan.modelOf[k]];
      }
  }
  if (runs > 1) plan.columns = static_cast<int>(runs);
  return plan;
}

sim::Status renderGrid(Renderer& renderer, const GridPlan& plan, const PictureLook& look) {
  FigureStyle style = look.style;
  if (style.columns == 0) style.columns = plan.columns;
  return renderFigure(renderer, plan.panels(), plan.labels, look.colormap, style);
}

sim::Result<MoviePlan> planRunMovie(const MovieRequest& req, const PictureLook& look) {
  auto readers = openRuns(req.runs);
  if (!readers) return readers.error();
  MoviePlan plan;
  plan.runs = std::move(*readers);
  const auto& frames = plan.runs[0].frames();
  plan.from = req.from.value_or(frames.front().quake);
  plan.to = req.to.value_or(frames.back().quake);
  const std::vector<std::size_t> first =
      sim::framesInRange(plan.runs[0], plan.from, plan.to, req.every);
  if (first.empty())
    return sim::Error{"no recorded frame between quakes " + std::to_string(plan.from) + " and " +
                      std::to_string(plan.to) + " (the trajectory holds quakes " +
                      std::to_string(frames.front().quake) + " to " +
                      std::to_string(frames.back().quake) + ")"};
  std::vector<const sim::TrajectoryReader*> pointers;
  for (const auto& r : plan.runs) pointers.push_back(&r);
  auto picks = sim::matchFrames(pointers, first, req.runs);
  if (!picks) return picks.error();
  plan.picks = std::move(*picks);
  if (req.needContacts)
    for (std::size_t r = 0; r < plan.runs.size(); ++r) {
      bool any = false;
      for (std::size_t i : plan.picks[r]) any = any || plan.runs[r].frames()[i].hasContacts;
      if (!any)
        return sim::Error{"--chains: the frames of '" + req.runs[r] +
                          "' hold no contacts; record them with rubble run --frames-contacts"};
    }
  // One view and one colour scale for the whole movie, from every frame shown (each record's
  // bounding square, read without decoding the grains) and every run's radii.
  plan.look = look;
  FigureStyle& style = plan.look.style;
  style.width = req.width;
  style.height = req.height;
  std::vector<sim::PileModel> models;
  for (const auto& r : plan.runs) models.push_back(r.header().pile);
  View view;
  view.halfWidth = 0.0;
  for (std::size_t r = 0; r < plan.runs.size(); ++r) {
    const double rMax = *std::max_element(models[r].radius.begin(), models[r].radius.end());
    for (std::size_t i : plan.picks[r])
      view.halfWidth = std::max(view.halfWidth, plan.runs[r].frames()[i].extent() + rMax);
  }
  view.halfWidth *= 1.04;  // fitView's margin
  style.view = view;
  if (!style.scale) {
    std::vector<const sim::PileModel*> pointersToModels;
    for (const auto& m : models) pointersToModels.push_back(&m);
    style.scale = radiusScale(plan.look.colormap.kind(), pointersToModels);
  }
  plan.labels.assign(plan.runs.size(), "");
  if (plan.runs.size() > 1) {
    if (style.columns == 0) style.columns = static_cast<int>(plan.runs.size());
    const std::vector<std::string> names = runLabels(models, req.runs);
    for (std::size_t r = 0; r < plan.runs.size(); ++r)
      plan.labels[r] = panelLetter(static_cast<int>(r)) + " " + names[r];
  }
  return plan;
}

int heldFrameRate(std::size_t frames) {
  const double fps = std::floor(static_cast<double>(frames) / kMinMovieSeconds);
  return static_cast<int>(std::clamp(fps, 1.0, 30.0));
}

sim::Status writeMovie(const MoviePlan& plan, const MovieOutput& output,
                       const MovieProgress& progress) {
  auto renderer = Renderer::create(plan.look.fonts);
  if (!renderer) return renderer.error();
  std::unique_ptr<MovieWriter> movie;
  if (!output.mp4.empty()) {
    MovieOptions options = output.encoder;
    options.width = plan.look.style.width;
    options.height = plan.look.style.height;
    if (options.fps <= 0) options.fps = heldFrameRate(plan.frameCount());
    auto opened = MovieWriter::open(output.mp4, options);
    if (!opened) return opened.error();
    movie = std::move(*opened);
  } else {
    std::error_code ec;
    std::filesystem::create_directories(output.framesDir, ec);
    if (ec) return sim::ioError("cannot create '" + output.framesDir + "': " + ec.message());
  }
  std::vector<sim::PileModel> models;
  for (const auto& r : plan.runs) models.push_back(r.header().pile);
  std::vector<sim::Snapshot> shown(plan.runs.size());
  std::vector<sim::PileFrame> panels;
  for (std::size_t r = 0; r < shown.size(); ++r) panels.push_back({&models[r], &shown[r]});
  const std::size_t total = plan.frameCount();
  for (std::size_t k = 0; k < total; ++k) {
    for (std::size_t r = 0; r < plan.runs.size(); ++r) {
      auto s = plan.runs[r].read(plan.picks[r][k]);
      if (!s) return s.error();
      shown[r] = std::move(*s);
    }
    if (sim::Status st =
            renderFigure(**renderer, panels, plan.labels, plan.look.colormap, plan.look.style);
        !st)
      return st;
    if (movie) {
      if (sim::Status st = movie->addFrame((*renderer)->image()); !st) return st;
    } else {
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%06zu.png", k);
      if (sim::Status st = writePng(output.framesDir + name, (*renderer)->image(), plan.look.png);
          !st)
        return st;
    }
    if (progress) progress(k + 1, total, shown[0].quake);
  }
  if (movie) return movie->finish();
  return sim::okStatus();
}

sim::Status renderWorld(Renderer& renderer, const sim::World& world, const PictureLook& look) {
  const sim::PileModel model = sim::pileModelOf(world);
  const sim::Snapshot frame = sim::takeSnapshot(world, look.style.panel.chains);
  return renderFigure(renderer, {{&model, &frame}}, {""}, look.colormap, look.style);
}

}  // namespace rubble::render
