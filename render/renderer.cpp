#include "render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <initializer_list>

namespace rubble::render {
namespace {

// Disks: one quad per grain. The fragment shader works in image pixels (the
// projection maps image row 0 to window row 0, so gl_FragCoord is already in image order).
// Coverage clamp(r - d + 0.5, 0, 1) is a one-pixel box-filtered edge.
constexpr const char* kDiskVertex = R"(#version 330 core
layout(location = 0) in vec4 aDisk;   // centre x, y [px], radius [px], mark angle [rad]
layout(location = 1) in float aMark;  // 1 to draw the orientation mark
layout(location = 2) in vec4 aFill;   // sRGB + alpha
uniform vec2 uSize;
noperspective out vec2 vLocal;
flat out vec4 vFill;
flat out float vRadius;
flat out vec2 vDir;
flat out float vMark;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  float extent = aDisk.z + 1.0;
  vLocal = corner * extent;
  vFill = aFill;
  vRadius = aDisk.z;
  vDir = vec2(cos(aDisk.w), sin(aDisk.w));
  vMark = aMark;
  gl_Position = vec4((aDisk.xy + vLocal) / uSize * 2.0 - 1.0, 0.0, 1.0);
}
)";

// Compiled twice: with MARKS 0 for disks none of which has a mark (the mark's arithmetic runs
// for every fragment otherwise, llvmpipe executing both sides of a branch under a mask), and
// with MARKS 1. A disk without a mark gets the same bits from either.
constexpr const char* kDiskFragment = R"(
noperspective in vec2 vLocal;
flat in vec4 vFill;
flat in float vRadius;
flat in vec2 vDir;
flat in float vMark;
uniform float uOutline;       // rim width [px]
uniform float uOutlineShade;  // rim = fill * shade
uniform float uMarkLength;    // fraction of r
uniform float uMarkWidth;     // fraction of r
uniform float uMarkShade;     // mark = fill * shade
out vec4 outColor;
void main() {
  float d = length(vLocal);  // vLocal noperspective: w = 1, the same bits, no division
  float cover = clamp(vRadius - d + 0.5, 0.0, 1.0);
  if (cover <= 0.0) discard;
  vec3 c = vFill.rgb;
  if (uOutline > 0.0) c = mix(c, vFill.rgb * uOutlineShade,
                              clamp(d - (vRadius - uOutline) + 0.5, 0.0, 1.0));
#if MARKS
  if (vMark > 0.5) {
    float along = dot(vLocal, vDir);
    float across = abs(dot(vLocal, vec2(-vDir.y, vDir.x)));
    float halfWidth = max(0.5, 0.5 * uMarkWidth * vRadius);
    float len = uMarkLength * vRadius;
    float m = clamp(halfWidth - across + 0.5, 0.0, 1.0) *
              clamp(min(along, len - along) + 0.5, 0.0, 1.0);
    c = mix(c, vFill.rgb * uMarkShade, m);
  }
#endif
  outColor = vec4(c, vFill.a * cover);
}
)";

// Segments with butt ends: a quad along p0 -> p1, grown by one pixel for the anti-aliased
// border unless textured (glyphs sit exactly on their pixels and take coverage from the atlas).
// Gradients (the colour bar) cover the pixel centres in [0, length) along, so abutting ones
// tile without seams, and interpolate their end colours as the colormap does between stops.
constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec4 aSeg;    // x0, y0, x1, y1 [px]
layout(location = 1) in vec4 aParam;  // half width [px], atlas texel u, v, 1 for a gradient
layout(location = 2) in vec4 aColor;
layout(location = 3) in vec4 aEndColor;
uniform vec2 uSize;
uniform bool uTextured;
out vec2 vLocal;   // (along, across) [px]
flat out float vLength;
flat out float vHalf;
flat out vec2 vTexel;
flat out float vGradient;
flat out vec4 vColor;
flat out vec4 vEndColor;
flat out vec2 vP0;
flat out vec2 vP1;
flat out vec2 vDir;
void main() {
  vec2 delta = aSeg.zw - aSeg.xy;
  float len = length(delta);
  vec2 dir = len > 0.0 ? delta / len : vec2(1.0, 0.0);
  vec2 normal = vec2(-dir.y, dir.x);
  float grow = uTextured ? 0.0 : 1.0;
  vec2 st = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  vLocal = vec2(mix(-grow, len + grow, st.x), mix(-aParam.x - grow, aParam.x + grow, st.y));
  vLength = len;
  vHalf = aParam.x;
  vTexel = aParam.yz;
  vGradient = aParam.w;
  vColor = aColor;
  vEndColor = aEndColor;
  vP0 = aSeg.xy;
  vP1 = aSeg.zw;
  vDir = dir;
  vec2 p = aSeg.xy + dir * vLocal.x + normal * vLocal.y;
  gl_Position = vec4(p / uSize * 2.0 - 1.0, 0.0, 1.0);
}
)";

constexpr const char* kLineFragment = R"(#version 330 core
in vec2 vLocal;
flat in float vLength;
flat in float vHalf;
flat in vec2 vTexel;
flat in float vGradient;
flat in vec4 vColor;
flat in vec4 vEndColor;
flat in vec2 vP0;
flat in vec2 vP1;
flat in vec2 vDir;
uniform bool uTextured;
uniform sampler2D uAtlas;
out vec4 outColor;
void main() {
  float cover;
  vec4 color = vColor;
  if (uTextured) {
    cover = texelFetch(uAtlas, ivec2(floor(vTexel + vec2(vLocal.x, vLocal.y + vHalf))), 0).r;
  } else if (vGradient > 0.5) {
    // Measured from the end points themselves, not the interpolated vLocal: two gradients that
    // share an end point then decide a pixel centre lying on it the same way.
    float fromStart = dot(gl_FragCoord.xy - vP0, vDir);
    float fromEnd = dot(gl_FragCoord.xy - vP1, vDir);
    cover = clamp(vHalf - abs(vLocal.y) + 0.5, 0.0, 1.0) *
            float(fromStart >= 0.0 && fromEnd < 0.0);
    color = mix(vColor, vEndColor, clamp(fromStart / vLength, 0.0, 1.0));
  } else {
    cover = clamp(vHalf - abs(vLocal.y) + 0.5, 0.0, 1.0) *
            clamp(min(vLocal.x, vLength - vLocal.x) + 0.5, 0.0, 1.0);
  }
  if (cover <= 0.0) discard;
  outColor = vec4(color.rgb, color.a * cover);
}
)";

struct DiskInstance {
  float x, y, r, angle, mark;
  Rgba8 fill;
};
static_assert(sizeof(DiskInstance) == 24);

struct LineInstance {
  float x0, y0, x1, y1, halfWidth, u, v, gradient;
  Rgba8 color, endColor;
};
static_assert(sizeof(LineInstance) == 40);

sim::Result<GLuint> compile(GLenum type, const char* source, const char* name) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    return sim::Error{std::string("GL: the ") + name + " shader does not compile: " + log};
  }
  return s;
}

sim::Result<GLuint> link(const char* vertex, const char* fragment, const char* name) {
  auto vs = compile(GL_VERTEX_SHADER, vertex, name);
  if (!vs) return vs.error();
  auto fs = compile(GL_FRAGMENT_SHADER, fragment, name);
  if (!fs) return fs.error();
  const GLuint p = glCreateProgram();
  glAttachShader(p, *vs);
  glAttachShader(p, *fs);
  glLinkProgram(p);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    glDeleteProgram(p);
    return sim::Error{std::string("GL: the ") + name + " program does not link: " + log};
  }
  return p;
}

// Attribute pointers of an instance buffer: each entry (location, components, GL type,
// normalised, byte offset).
struct Attribute {
  GLuint location;
  GLint components;
  GLenum type;
  GLboolean normalised;
  std::size_t offset;
};

// Points the attributes at the vertices of the buffer (four per item, uploadQuads).
void bindQuads(GLuint buffer, GLsizei stride, std::initializer_list<Attribute> attributes) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  for (const Attribute& a : attributes) {
    glEnableVertexAttribArray(a.location);
    glVertexAttribPointer(a.location, a.components, a.type, a.normalised, stride,
                          reinterpret_cast<const void*>(a.offset));
  }
}

// Draws instances [0, count) as the clip regions say: each region's range inside its scissor
// rectangle (window rows are image rows here), the rest unclipped. `end` reads a region's end.
template <typename Draw, typename End>
void drawClipped(std::size_t count, const std::vector<ClipRegion>& clips, End end, Draw draw) {
  std::size_t start = 0;
  for (const ClipRegion& c : clips) {
    const std::size_t stop = std::min(end(c), count);
    if (stop > start) {
      glEnable(GL_SCISSOR_TEST);
      const GLint x = static_cast<GLint>(std::floor(c.x)), y = static_cast<GLint>(std::floor(c.y));
      glScissor(x, y, static_cast<GLsizei>(std::ceil(c.x + c.w)) - x,
                static_cast<GLsizei>(std::ceil(c.y + c.h)) - y);
      draw(start, stop - start);
      glDisable(GL_SCISSOR_TEST);
      start = stop;
    }
  }
  if (count > start) draw(start, count - start);
}

}  // namespace

// Quads without instancing: llvmpipe's draw module runs its vertex pipeline once per instance,
// so each item is four vertices of one plain indexed draw instead (about 1.5 ms less CPU in a 1080p
// frame of 1000 disks; docs/PERFORMANCE.md, "Movies"), its vertex shader taking the corner from
// gl_VertexID's low two bits (the index, 4 item + corner) and the item's attributes repeated on
// its four vertices. Triangles (0, 1, 2), (2, 1, 3) are the ones GL_TRIANGLE_STRIP made of the
// instanced quad, in the same order: the same pixels, bit for bit.
void Renderer::uploadQuads(unsigned buffer, const void* items, std::size_t count,
                           std::size_t size) {
  staging_.resize(4 * count * size);
  const auto* in = static_cast<const unsigned char*>(items);
  for (std::size_t i = 0; i < count; ++i)
    for (int k = 0; k < 4; ++k)
      std::memcpy(staging_.data() + (4 * i + k) * size, in + i * size, size);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(staging_.size()), staging_.data(),
               GL_STREAM_DRAW);
  if (count > indexQuads_) {
    indexQuads_ = std::max<std::size_t>(count, 2 * indexQuads_);
    std::vector<GLuint> index(6 * indexQuads_);
    for (std::size_t q = 0; q < indexQuads_; ++q) {
      const auto v = static_cast<GLuint>(4 * q);
      const GLuint corners[6] = {v, v + 1, v + 2, v + 2, v + 1, v + 3};
      std::copy(corners, corners + 6, index.begin() + static_cast<std::ptrdiff_t>(6 * q));
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index.size() * sizeof(GLuint)),
                 index.data(), GL_STATIC_DRAW);
  }
}

void Renderer::drawQuads(std::size_t first, std::size_t count) {
  if (count == 0) return;
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(6 * count), GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(6 * first * sizeof(GLuint)));
}

Renderer::~Renderer() {
  if (!context_) return;
  for (auto& [atlas, texture] : textures_) glDeleteTextures(1, &texture);
  for (unsigned p : diskProgram_)
    if (p) glDeleteProgram(p);
  if (lineProgram_) glDeleteProgram(lineProgram_);
  if (diskBuffer_) glDeleteBuffers(1, &diskBuffer_);
  if (lineBuffer_) glDeleteBuffers(1, &lineBuffer_);
  if (indexBuffer_) glDeleteBuffers(1, &indexBuffer_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

sim::Result<std::unique_ptr<Renderer>> Renderer::create(const RendererOptions& options) {
  std::unique_ptr<Renderer> r(new Renderer);
  auto fonts = FontLibrary::open(options.fontPath, options.boldFontPath);
  if (!fonts) return fonts.error();
  r->fonts_ = std::move(*fonts);
  auto context = GlContext::create();
  if (!context) return context.error();
  r->context_ = std::move(*context);
  if (sim::Status s = r->context_->bind(r->image_, 16, 16); !s) return s.error();
  if (sim::Status s = r->initGl(); !s) return s.error();
  return r;
}

sim::Status Renderer::initGl() {
  for (int marks : {0, 1}) {
    const std::string fragment =
        std::string("#version 330 core\n#define MARKS ") + std::to_string(marks) + kDiskFragment;
    auto disk = link(kDiskVertex, fragment.c_str(), marks ? "disk" : "disk (no marks)");
    if (!disk) return disk.error();
    diskProgram_[marks] = *disk;
  }
  auto line = link(kLineVertex, kLineFragment, "line");
  if (!line) return line.error();
  lineProgram_ = *line;
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &diskBuffer_);
  glGenBuffers(1, &lineBuffer_);
  glGenBuffers(1, &indexBuffer_);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  // Colour blends "over"; alpha accumulates so an opaque background stays opaque.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return sim::Error{"GL error " + std::to_string(e) + " while setting up the renderer"};
  return sim::okStatus();
}

sim::Status Renderer::render(const DrawList& list) {
  if (sim::Status s = context_->bind(image_, list.width, list.height); !s) return s;
  glViewport(0, 0, list.width, list.height);
  // Clear with the 8-bit colour itself: GL's own float-to-byte rounding may differ by one.
  const Rgba8 bg = toRgba8(list.background);
  glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  drawDisks(list);
  std::vector<LineInstance> lines;
  lines.reserve(list.lines.size());
  for (const LineItem& l : list.lines)
    lines.push_back({l.x0, l.y0, l.x1, l.y1, l.halfWidth, 0, 0, l.gradient ? 1.0f : 0.0f,
                     toRgba8(l.color), toRgba8(l.gradient ? l.endColor : l.color)});
  drawClipped(
      lines.size(), list.clips, [](const ClipRegion& c) { return c.linesEnd; },
      [&](std::size_t first, std::size_t n) { drawLines(lines.data() + first, n, false); });
  drawTexts(list);
  glFinish();
  if (GLenum e = glGetError(); e != GL_NO_ERROR)
    return sim::Error{"GL error " + std::to_string(e) + " while drawing a " +
                      std::to_string(list.width) + "x" + std::to_string(list.height) + " frame"};
  return sim::okStatus();
}

void Renderer::drawDisks(const DrawList& list) {
  if (list.disks.empty()) return;
  std::vector<DiskInstance> instances;
  instances.reserve(list.disks.size());
  for (const DiskItem& d : list.disks)
    instances.push_back({d.x, d.y, d.r, d.markAngle, d.mark ? 1.0f : 0.0f, toRgba8(d.fill)});
  const DiskStyle& st = list.diskStyle;
  for (unsigned p : diskProgram_) {
    glUseProgram(p);
    glUniform2f(glGetUniformLocation(p, "uSize"), static_cast<float>(list.width),
                static_cast<float>(list.height));
    glUniform1f(glGetUniformLocation(p, "uOutline"), st.outlineWidth);
    glUniform1f(glGetUniformLocation(p, "uOutlineShade"), st.outlineShade);
    glUniform1f(glGetUniformLocation(p, "uMarkLength"), st.markLength);
    glUniform1f(glGetUniformLocation(p, "uMarkWidth"), st.markWidth);
    glUniform1f(glGetUniformLocation(p, "uMarkShade"), st.markShade);
  }
  uploadQuads(diskBuffer_, instances.data(), instances.size(), sizeof(DiskInstance));
  bindQuads(diskBuffer_, sizeof(DiskInstance),
            {{0, 4, GL_FLOAT, GL_FALSE, offsetof(DiskInstance, x)},
             {1, 1, GL_FLOAT, GL_FALSE, offsetof(DiskInstance, mark)},
             {2, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(DiskInstance, fill)}});
  drawClipped(
      instances.size(), list.clips, [](const ClipRegion& c) { return c.disksEnd; },
      [&](std::size_t first, std::size_t n) {
        const bool marks = std::any_of(list.disks.begin() + static_cast<std::ptrdiff_t>(first),
                                       list.disks.begin() + static_cast<std::ptrdiff_t>(first + n),
                                       [](const DiskItem& d) { return d.mark; });
        glUseProgram(diskProgram_[marks ? 1 : 0]);
        drawQuads(first, n);
      });
}

void Renderer::drawLines(const void* instances, std::size_t count, bool textured) {
  if (count == 0) return;
  glUseProgram(lineProgram_);
  glUniform2f(glGetUniformLocation(lineProgram_, "uSize"), static_cast<float>(image_.width),
              static_cast<float>(image_.height));
  glUniform1i(glGetUniformLocation(lineProgram_, "uTextured"), textured ? 1 : 0);
  glUniform1i(glGetUniformLocation(lineProgram_, "uAtlas"), 0);
  uploadQuads(lineBuffer_, instances, count, sizeof(LineInstance));
  bindQuads(lineBuffer_, sizeof(LineInstance),
            {{0, 4, GL_FLOAT, GL_FALSE, offsetof(LineInstance, x0)},
             {1, 4, GL_FLOAT, GL_FALSE, offsetof(LineInstance, halfWidth)},
             {2, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(LineInstance, color)},
             {3, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(LineInstance, endColor)}});
  drawQuads(0, count);
}

unsigned Renderer::atlasTexture(const GlyphAtlas& atlas) {
  if (auto it = textures_.find(&atlas); it != textures_.end()) return it->second;
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width, atlas.height, 0, GL_RED, GL_UNSIGNED_BYTE,
               atlas.pixels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  textures_[&atlas] = t;
  return t;
}

void Renderer::drawTexts(const DrawList& list) {
  // One batch per atlas (font size and weight).
  std::map<const GlyphAtlas*, std::vector<LineInstance>> batches;
  for (const TextItem& t : list.texts) {
    const GlyphAtlas& atlas = fonts_->atlas(t.size, t.bold);
    const float width = textWidth(atlas, t.text);
    const float cap = atlas.capHeight;
    float x = t.x, baseline = t.y;
    switch (t.anchor) {
      case TextAnchor::TopLeft:
        baseline = t.y + cap;
        break;
      case TextAnchor::TopRight:
        x = t.x - width;
        baseline = t.y + cap;
        break;
      case TextAnchor::BottomLeft:
        baseline = t.y + atlas.descender;
        break;
      case TextAnchor::BottomRight:
        x = t.x - width;
        baseline = t.y + atlas.descender;
        break;
      case TextAnchor::Centre:
        x = t.x - 0.5f * width;
        baseline = t.y + 0.5f * cap;
        break;
      case TextAnchor::MiddleLeft:
        baseline = t.y + 0.5f * cap;
        break;
    }
    std::vector<LineInstance>& batch = batches[&atlas];
    const Rgba8 color = toRgba8(t.color);
    for (const GlyphQuad& q : layoutText(atlas, t.text, x, baseline)) {
      const float mid = 0.5f * (q.y0 + q.y1);
      batch.push_back({q.x0, mid, q.x1, mid, 0.5f * (q.y1 - q.y0), static_cast<float>(q.u),
                       static_cast<float>(q.v), 0.0f, color, color});
    }
  }
  glActiveTexture(GL_TEXTURE0);
  for (const auto& [atlas, batch] : batches) {
    glBindTexture(GL_TEXTURE_2D, atlasTexture(*atlas));
    drawLines(batch.data(), batch.size(), true);
  }
}

}  // namespace rubble::render
