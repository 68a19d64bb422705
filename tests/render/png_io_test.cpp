// PNG: what is written reads back pixel for pixel at every compression setting.

#include "render/png_io.h"
#include "sim/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace rubble::render {
namespace {

namespace fs = std::filesystem;

Image noise(int w, int h) {
  Image im;
  im.resize(w, h);
  std::mt19937 bits(11);
  for (std::size_t i = 0; i < im.rgba.size(); ++i)
    im.rgba[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(bits() & 0xFF);
  return im;
}

TEST(Png, RoundTripKeepsEveryPixel) {
  const fs::path dir =
      fs::temp_directory_path() / ("rubble_png_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Image in = noise(37, 23);  // odd sizes: no row padding assumptions
  for (PngOptions o :
       {PngOptions{0, false}, PngOptions{1, false}, PngOptions{3, true}, PngOptions{9, true}}) {
    const std::string path = (dir / ("t" + std::to_string(o.level) + ".png")).string();
    ASSERT_TRUE(writePng(path, in, o));
    EXPECT_FALSE(fs::exists(sim::temporaryPathFor(path)));
    auto out = readPng(path);
    ASSERT_TRUE(out) << out.error().message;
    EXPECT_EQ(out->width, 37);
    EXPECT_EQ(out->height, 23);
    EXPECT_EQ(out->rgba, in.rgba) << "level " << o.level;
  }
  fs::remove_all(dir);
}

TEST(Png, HigherLevelsCompressAFlatImageHarder) {
  Image flat;
  flat.resize(256, 256);
  flat.fill({200, 30, 40, 255});
  const auto stored = encodePng(flat, {0, false});
  const auto packed = encodePng(flat, {9, true});
  ASSERT_TRUE(stored && packed);
  EXPECT_GT(stored->size(), 256u * 256u * 3u);
  EXPECT_LT(packed->size(), 2000u);
}

TEST(Png, ErrorsNameTheProblem) {
  Image empty;
  EXPECT_FALSE(encodePng(empty));
  auto level = encodePng(noise(4, 4), {12, true});
  ASSERT_FALSE(level);
  EXPECT_NE(level.error().message.find("level 12"), std::string::npos);
  const fs::path bogus = fs::temp_directory_path() / "rubble_not_a.png";
  std::ofstream(bogus) << "hello";
  auto r = readPng(bogus.string());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find(bogus.string()), std::string::npos);
  fs::remove(bogus);
  EXPECT_FALSE(writePng("/nonexistent/dir/x.png", noise(4, 4)));
  // A write-then-rename over a FIFO (or /dev/null) would replace it: refused, the FIFO intact.
  const fs::path fifo =
      fs::temp_directory_path() / ("rubble_png_fifo_" + std::to_string(::getpid()));
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto dev = writePng(fifo.string(), noise(4, 4));
  ASSERT_FALSE(dev);
  EXPECT_NE(dev.error().message.find("not a regular file"), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fifo));
  fs::remove(fifo);
  EXPECT_FALSE(writePng(fs::temp_directory_path().string(), noise(4, 4)));  // a directory
}

}  // namespace
}  // namespace rubble::render
