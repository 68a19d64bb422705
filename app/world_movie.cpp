#include "app/world_movie.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include "render/pictures.h"

namespace rubble::app {
namespace {

class Recording : public WorldMovie {
 public:
  Recording(std::unique_ptr<render::Renderer> renderer, render::MovieOptions options,
            render::PictureLook look, std::string path)
      : renderer_(std::move(renderer)),
        options_(options),
        look_(std::move(look)),
        path_(std::move(path)) {}
  sim::Status add(const sim::World& world) override {
    if (!look_.style.scale) {  // one colour scale for the whole movie
      const sim::PileModel m = sim::pileModelOf(world);
      look_.style.scale = render::radiusScale(look_.colormap.kind(), {&m});
    }
    held_.emplace_back(sim::pileModelOf(world), sim::takeSnapshot(world, false));
    ++frames_;
    // A rate of its own, or enough frames for kMinMovieSeconds at kStreamFps: write on.
    const auto enough =
        static_cast<std::size_t>(std::ceil(kStreamFps * render::kMinMovieSeconds));
    if (out_ || options_.fps > 0 || held_.size() >= enough) return flush(kStreamFps);
    return sim::okStatus();
  }
  sim::Status finish() override {
    if (frames_ == 0) return sim::Error{"no frame recorded"};
    const int rate = std::min(kStreamFps, render::heldFrameRate(held_.size()));
    if (sim::Status s = flush(rate); !s) return s;
    return out_->finish();
  }
  std::int64_t frames() const override { return frames_; }
  int fps() const override { return options_.fps; }

 private:
  // Opens the file at `rate` (unless a rate was given) and writes the frames held.
  sim::Status flush(int rate) {
    if (!out_) {
      if (options_.fps <= 0) options_.fps = rate;
      auto out = render::MovieWriter::open(path_, options_);
      if (!out) return out.error();
      out_ = std::move(*out);
    }
    for (const auto& [model, frame] : held_) {
      if (sim::Status s = render::renderFigure(*renderer_, {{&model, &frame}}, {""},
                                               look_.colormap, look_.style);
          !s)
        return s;
      if (sim::Status s = out_->addFrame(renderer_->image()); !s) return s;
    }
    held_.clear();
    return sim::okStatus();
  }

  std::unique_ptr<render::Renderer> renderer_;
  render::MovieOptions options_;
  render::PictureLook look_;
  std::string path_;
  std::unique_ptr<render::MovieWriter> out_;
  std::vector<std::pair<sim::PileModel, sim::Snapshot>> held_;
  std::int64_t frames_ = 0;
};

}  // namespace

sim::Result<std::unique_ptr<WorldMovie>> startWorldMovie(const std::string& path, int width,
                                                         int height, int fps) {
  auto look = render::defaultLook();
  if (!look) return look.error();
  look->style.width = width;
  look->style.height = height;
  auto renderer = render::Renderer::create(look->fonts);
  if (!renderer) return renderer.error();
  // The file opens with the first frames; a directory that is not there is told now.
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
    return sim::Error{"no directory '" + dir.string() + "' for " + path};
  render::MovieOptions options;
  options.width = width;
  options.height = height;
  options.fps = fps;
  return std::unique_ptr<WorldMovie>(
      std::make_unique<Recording>(std::move(*renderer), options, std::move(*look), path));
}

}  // namespace rubble::app
