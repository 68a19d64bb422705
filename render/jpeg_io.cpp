#include "render/jpeg_io.h"

#include <jpeglib.h>

#include <csetjmp>
#include <cstdio>
#include <cstdlib>

namespace rubble::render {
namespace {

// libjpeg reports errors through a callback that must not return: jump back to the caller.
struct ErrorTrap {
  jpeg_error_mgr base;
  std::jmp_buf back;
  char message[JMSG_LENGTH_MAX];
};

void onError(j_common_ptr info) {
  auto* trap = reinterpret_cast<ErrorTrap*>(info->err);
  (*info->err->format_message)(info, trap->message);
  std::longjmp(trap->back, 1);
}

}  // namespace

sim::Result<std::string> encodeJpeg(const Image& image, int quality) {
  if (image.width <= 0 || image.height <= 0) return sim::Error{"JPEG: empty image"};
  if (quality < 1 || quality > 100)
    return sim::Error{"JPEG: quality " + std::to_string(quality) + " out of range [1, 100]"};
  jpeg_compress_struct info{};
  ErrorTrap trap{};
  info.err = jpeg_std_error(&trap.base);
  trap.base.error_exit = onError;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  if (setjmp(trap.back)) {
    jpeg_destroy_compress(&info);
    std::free(buffer);
    return sim::Error{std::string("JPEG: ") + trap.message};
  }
  jpeg_create_compress(&info);
  jpeg_mem_dest(&info, &buffer, &size);
  info.image_width = static_cast<JDIMENSION>(image.width);
  info.image_height = static_cast<JDIMENSION>(image.height);
  info.input_components = 4;
  info.in_color_space = JCS_EXT_RGBA;  // libjpeg-turbo reads the renderer's RGBA rows directly
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, quality, TRUE);
  for (int c = 0; c < 3; ++c) {  // 4:4:4: no chroma subsampling
    info.comp_info[c].h_samp_factor = 1;
    info.comp_info[c].v_samp_factor = 1;
  }
  info.dct_method = JDCT_ISLOW;
  jpeg_start_compress(&info, TRUE);
  while (info.next_scanline < info.image_height) {
    JSAMPROW row =
        const_cast<JSAMPROW>(image.rgba.data() + static_cast<std::size_t>(info.next_scanline) *
                                                     static_cast<std::size_t>(image.stride()));
    jpeg_write_scanlines(&info, &row, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  std::string out(reinterpret_cast<const char*>(buffer), size);
  std::free(buffer);
  return out;
}

}  // namespace rubble::render
