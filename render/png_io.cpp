#include "render/png_io.h"

#include <png.h>

#include <cstring>
#include <filesystem>

#include "sim/io/atomic_file.h"

namespace rubble::render {
namespace {

struct PngSink {
  std::string bytes;
  std::string error;
};

void onWrite(png_structp png, png_bytep data, png_size_t n) {
  static_cast<PngSink*>(png_get_io_ptr(png))->bytes.append(reinterpret_cast<char*>(data), n);
}

void onFlush(png_structp) {}

[[noreturn]] void onError(png_structp png, png_const_charp message) {
  static_cast<PngSink*>(png_get_error_ptr(png))->error = message;
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

// libpng reports errors by longjmp: this function keeps only trivially destructible locals
// between setjmp and the jump, and reports through `sink`.
bool encodeInto(const Image& image, const PngOptions& options, PngSink* sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    sink->error = "out of memory";
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, sink, onWrite, onFlush);
  png_set_compression_level(png, options.level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, options.filters ? PNG_ALL_FILTERS : PNG_FILTER_NONE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // input rows are RGBA: drop the alpha byte
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, image.rgba.data() + static_cast<std::size_t>(y) * image.stride());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

sim::Status checkReplaceable(const std::string& path) {
  // Writes go to NAME.tmp and are renamed over NAME: over /dev/null or a FIFO that would
  // replace the device itself.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    return sim::Error{"refusing to write '" + path +
                      "': it exists and is not a regular file "
                      "(rubble writes a temporary and renames it over the target)"};
  return sim::okStatus();
}

sim::Result<std::string> encodePng(const Image& image, const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    return sim::Error{"PNG: image of " + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + " pixels has no matching pixel data"};
  if (options.level < 0 || options.level > 9)
    return sim::Error{"PNG: zlib level " + std::to_string(options.level) + " out of range [0, 9]"};
  PngSink sink;
  sink.bytes.reserve(image.rgba.size() / 8);
  if (!encodeInto(image, options, &sink)) return sim::Error{"PNG: libpng: " + sink.error};
  return std::move(sink.bytes);
}

sim::Status writePng(const std::string& path, const Image& image, const PngOptions& options) {
  if (sim::Status s = checkReplaceable(path); !s) return s;
  auto bytes = encodePng(image, options);
  if (!bytes)
    return sim::Error{"cannot write '" + path + "': " + bytes.error().message, bytes.error().kind};
  return sim::writeFileAtomic(path, *bytes);
}

sim::Result<Image> readPng(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    return sim::Error{"cannot read PNG '" + path + "': " + png.message};
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.resize(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), image.stride(), nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    return sim::Error{"cannot read PNG '" + path + "': " + why};
  }
  return image;
}

}  // namespace rubble::render
