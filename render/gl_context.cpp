#include "render/gl_context.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>

#include <algorithm>

namespace rubble::render {

struct GlContext::Handle {
  OSMesaContext ctx = nullptr;
  ~Handle() {
    if (ctx) OSMesaDestroyContext(ctx);
  }
};

GlContext::~GlContext() = default;

sim::Result<std::unique_ptr<GlContext>> GlContext::create() {
  std::unique_ptr<GlContext> gl(new GlContext);
  gl->handle_ = std::make_unique<Handle>();
  for (int minor : {5, 3}) {
    const int major = minor == 5 ? 4 : 3;
    // Key, value pairs.
    // clang-format off
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 0,
                           OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, major,
                           OSMESA_CONTEXT_MINOR_VERSION, minor,
                           0};
    // clang-format on
    gl->handle_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (gl->handle_->ctx) break;
  }
  if (!gl->handle_->ctx)
    return sim::Error{
        "OSMesa refused a 4.5 and a 3.3 core-profile context "
        "(OSMesaCreateContextAttribs returned NULL); check that libosmesa6 is "
        "installed (scripts/setup.sh) and that the program does not also link "
        "libGL, whose gl* entry points would shadow OSMesa's"};
  return gl;
}

sim::Status GlContext::bind(Image& target, int width, int height) {
  if (width <= 0 || height <= 0 || width > maxSide_ || height > maxSide_)
    return sim::Error{"image of " + std::to_string(width) + "x" + std::to_string(height) +
                      " px: each side must lie in [1, " + std::to_string(maxSide_) + "]"};
  target.resize(width, height);
  if (!OSMesaMakeCurrent(handle_->ctx, target.rgba.data(), GL_UNSIGNED_BYTE, width, height))
    return sim::Error{"OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                      std::to_string(height) + " RGBA buffer"};
  GLint maxW = 0, maxH = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &maxW);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &maxH);
  if (maxW > 0 && maxH > 0) maxSide_ = std::min(maxW, maxH);
  return sim::okStatus();
}

std::string GlContext::version() const {
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return v ? v : "";
}

std::string GlContext::renderer() const {
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return r ? r : "";
}

}  // namespace rubble::render
