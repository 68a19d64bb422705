#pragma once
// libav's error code as its message, for the movie writer's and reader's errors.

#include <string>

extern "C" {
#include <libavutil/error.h>
}

namespace rubble::render {

inline std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace rubble::render
