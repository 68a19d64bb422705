#include "app/world_movie.h"

#include "render/pictures.h"

namespace rubble::app {
namespace {

class Recording : public WorldMovie {
 public:
  Recording(std::unique_ptr<render::Renderer> renderer, std::unique_ptr<render::MovieWriter> out,
            render::PictureLook look)
      : renderer_(std::move(renderer)), out_(std::move(out)), look_(std::move(look)) {}
  sim::Status add(const sim::World& world) override {
    if (!look_.style.scale) {  // one colour scale for the whole movie
      const sim::PileModel m = sim::pileModelOf(world);
      look_.style.scale = render::radiusScale(look_.colormap.kind(), {&m});
    }
    if (sim::Status s = render::renderWorld(*renderer_, world, look_); !s) return s;
    return out_->addFrame(renderer_->image());
  }
  sim::Status finish() override { return out_->finish(); }
  std::int64_t frames() const override { return out_->frames(); }

 private:
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::MovieWriter> out_;
  render::PictureLook look_;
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
  render::MovieOptions options;
  options.width = width;
  options.height = height;
  options.fps = fps;
  auto out = render::MovieWriter::open(path, options);
  if (!out) return out.error();
  return std::unique_ptr<WorldMovie>(
      std::make_unique<Recording>(std::move(*renderer), std::move(*out), std::move(*look)));
}

}  // namespace rubble::app
