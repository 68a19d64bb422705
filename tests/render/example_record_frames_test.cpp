// examples/record_frames.cpp runs and draws what its expected picture shows: the paper's
// reference pile after one quake (examples/record_frames.png, the example's screenshot in the
// manner of raylib's examples). A golden image, like the pinned determinism hash: made once by
// the example and compared within a tolerance that absorbs llvmpipe's anti-aliasing differences
// between Mesa builds (each channel within 8/255 on 99.5 % of the pixels, mean difference below
// 1/255) but not a moved grain (a grain of the picture is ~6 px across).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/png_io.h"

namespace rubble::render {
namespace {

namespace fs = std::filesystem;

TEST(ExampleRecordFrames, DrawsItsExpectedPicture) {
  const fs::path out =
      fs::temp_directory_path() / ("rubble_record_frames_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd = std::string(RUBBLE_BINARY_DIR) + "/examples/record_frames " +
                          RUBBLE_SOURCE_DIR + "/assets/scenes/reference.toml " + out.string() +
                          " 1 256 > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  ASSERT_TRUE(fs::exists(out / "frame_000.png"));
  auto got = readPng((out / "frame_001.png").string());
  auto want = readPng(std::string(RUBBLE_SOURCE_DIR) + "/examples/record_frames.png");
  ASSERT_TRUE(got) << got.error().message;
  ASSERT_TRUE(want) << want.error().message;
  ASSERT_EQ(got->width, want->width);
  ASSERT_EQ(got->height, want->height);
  std::size_t off = 0;
  double sum = 0.0;
  for (std::size_t k = 0; k < got->rgba.size(); k += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(got->rgba[k + c]) - int(want->rgba[k + c]));
      worst = std::max(worst, d);
      sum += d;
    }
    off += worst > 8;
  }
  const double pixels = static_cast<double>(got->rgba.size() / 4);
  EXPECT_LT(static_cast<double>(off) / pixels, 0.005) << off << " pixels differ by more than 8";
  EXPECT_LT(sum / (3.0 * pixels), 1.0);
  fs::remove_all(out);
}

}  // namespace
}  // namespace rubble::render
