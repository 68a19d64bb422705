// Movies decode back (libavformat + libavcodec) with the frame count, size and colours written.

#include "render/movie_writer.h"
#include "render/movie_reader.h"
#include "sim/io/atomic_file.h"

#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <sys/stat.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

namespace rubble::render {
namespace {

namespace fs = std::filesystem;

struct Decoded {
  int width = 0, height = 0, frames = 0;
  double fps = 0.0;
  std::vector<Rgba8> centres;  // the centre pixel of every frame, back in RGB
  std::string error;
};

// Decodes every frame of the video stream, converting each to RGBA.
Decoded decode(const std::string& path) {
  Decoded d;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) {
    d.error = "cannot open";
    return d;
  }
  avformat_find_stream_info(fmt, nullptr);
  const int index = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  AVStream* st = fmt->streams[index];
  const AVCodec* codec = avcodec_find_decoder(st->codecpar->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(ctx, st->codecpar);
  avcodec_open2(ctx, codec, nullptr);
  d.width = st->codecpar->width;
  d.height = st->codecpar->height;
  d.fps = av_q2d(st->avg_frame_rate);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(d.width) * d.height * 4);
  auto receive = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      sws = sws_getCachedContext(sws, frame->width, frame->height,
                                 static_cast<AVPixelFormat>(frame->format), d.width, d.height,
                                 AV_PIX_FMT_RGBA, SWS_POINT, nullptr, nullptr, nullptr);
      const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
      sws_setColorspaceDetails(sws, bt709, 0, bt709, 1, 0, 1 << 16, 1 << 16);
      std::uint8_t* dst[1] = {rgba.data()};
      const int stride[1] = {d.width * 4};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
      const std::uint8_t* c = rgba.data() + ((d.height / 2) * d.width + d.width / 2) * 4;
      d.centres.push_back({c[0], c[1], c[2], c[3]});
      ++d.frames;
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == index) {
      while (avcodec_send_packet(ctx, pkt) == AVERROR(EAGAIN)) receive();  // decoder full
      receive();
    }
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx, nullptr);
  receive();
  sws_freeContext(sws);
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return d;
}

Image flat(int w, int h, Rgba8 c) {
  Image im;
  im.resize(w, h);
  im.fill(c);
  return im;
}

class Movie : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rubble_movie_test_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(Movie, DecodesBackWithTheFramesSizeAndColoursWritten) {
  const std::string path = (dir / "m.mp4").string();
  MovieOptions o;
  o.width = 96;
  o.height = 64;
  o.fps = 24;
  o.crf = 10;
  auto movie = MovieWriter::open(path, o);
  ASSERT_TRUE(movie) << movie.error().message;
  // 13 frames: red, then green, then blue thirds (flat colours survive 4:2:0 nearly exactly).
  const Rgba8 colours[3] = {{200, 40, 40, 255}, {40, 180, 60, 255}, {50, 60, 210, 255}};
  for (int k = 0; k < 13; ++k) ASSERT_TRUE((*movie)->addFrame(flat(96, 64, colours[k * 3 / 13])));
  EXPECT_FALSE(fs::exists(path));  // only the temporary exists until finish()
  ASSERT_TRUE((*movie)->finish());
  EXPECT_EQ((*movie)->frames(), 13);
  const Decoded d = decode(path);
  ASSERT_TRUE(d.error.empty()) << d.error;
  EXPECT_EQ(d.width, 96);
  EXPECT_EQ(d.height, 64);
  EXPECT_EQ(d.frames, 13);
  EXPECT_NEAR(d.fps, 24.0, 1e-9);
  ASSERT_EQ(d.centres.size(), 13u);
  for (int k = 0; k < 13; ++k) {
    const Rgba8 want = colours[k * 3 / 13], got = d.centres[static_cast<std::size_t>(k)];
    EXPECT_NEAR(got.r, want.r, 6) << "frame " << k;
    EXPECT_NEAR(got.g, want.g, 6) << "frame " << k;
    EXPECT_NEAR(got.b, want.b, 6) << "frame " << k;
  }
  EXPECT_FALSE(fs::exists(sim::temporaryPathFor(path)));
}

TEST_F(Movie, ClearErrors) {
  MovieOptions odd;
  odd.width = 95;
  auto a = MovieWriter::open((dir / "a.mp4").string(), odd);
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().message.find("even"), std::string::npos);
  MovieOptions missing;
  missing.encoder = "no_such_encoder";
  auto b = MovieWriter::open((dir / "b.mp4").string(), missing);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find("'no_such_encoder' is not in this libavcodec"),
            std::string::npos);
  EXPECT_NE(b.error().message.find("PNG sequence"), std::string::npos);
  const fs::path fifo = dir / "fifo.mp4";  // like /dev/null: renaming over it would replace it
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto dev = MovieWriter::open(fifo.string(), MovieOptions{});
  ASSERT_FALSE(dev);
  EXPECT_NE(dev.error().message.find("not a regular file"), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fifo));
  MovieOptions small;
  small.width = 32;
  small.height = 32;
  auto c = MovieWriter::open((dir / "c.mp4").string(), small);
  ASSERT_TRUE(c);
  EXPECT_FALSE((*c)->addFrame(flat(64, 32, {0, 0, 0, 255})));  // wrong size
}

TEST_F(Movie, AnAbandonedMovieLeavesNoFile) {
  const std::string path = (dir / "gone.mp4").string();
  {
    MovieOptions o;
    o.width = o.height = 32;
    auto movie = MovieWriter::open(path, o);
    ASSERT_TRUE(movie);
    ASSERT_TRUE((*movie)->addFrame(flat(32, 32, {9, 9, 9, 255})));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(sim::temporaryPathFor(path)));
}

// Frame k: a dark background with a bright 16 x 16 square in cell k of a 6 x 4 grid and a
// colour that changes with k: no two frames alike, each recognisable after encoding.
Image numbered(int k) {
  Image im = flat(96, 64, {20, 30, 40, 255});
  const int cx = (k % 6) * 16, cy = (k / 6 % 4) * 16;
  const Rgba8 c{static_cast<std::uint8_t>(200 + k % 3 * 20), 220,
                static_cast<std::uint8_t>(60 + k * 7 % 150), 255};
  for (int y = cy; y < cy + 16; ++y)
    for (int x = cx; x < cx + 16; ++x) std::memcpy(&im.rgba[(y * 96 + x) * 4], &c, 4);
  return im;
}

double meanSquare(const Image& a, const Image& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) {
      const double d = double(a.rgba[i + c]) - double(b.rgba[i + c]);
      s += d * d;
    }
  return s / double(a.rgba.size() / 4 * 3);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Writes frames 0..n-1 of numbered(); `pause` waits between frames so that the encoder thread
// has emptied the queue before the next one comes (the frames then go through one at a time,
// as a serial writer would take them).
std::string writeNumbered(const std::string& path, int n, MovieOptions o, bool pause) {
  o.width = 96;
  o.height = 64;
  o.fps = 10;
  auto movie = MovieWriter::open(path, o);
  if (!movie) return movie.error().message;
  for (int k = 0; k < n; ++k) {
    if (sim::Status s = (*movie)->addFrame(numbered(k)); !s) return s.error().message;
    if (pause) std::this_thread::sleep_for(std::chrono::milliseconds(15));
  }
  if (sim::Status s = (*movie)->finish(); !s) return s.error().message;
  return "";
}

TEST_F(Movie, FramesComeOutInTheOrderGiven) {
  const int n = 30;
  for (const bool swscale : {false, true}) {
    MovieOptions o;
    o.swscale = swscale;
    const std::string path = (dir / (swscale ? "sws.mp4" : "own.mp4")).string();
    ASSERT_EQ(writeNumbered(path, n, o, false), "");
    std::vector<int> order;
    auto info = readMovie(path, [&](std::int64_t, const Image& im) {
      int best = -1;
      double bestError = 1e30;
      for (int k = 0; k < n; ++k)
        if (const double e = meanSquare(im, numbered(k)); e < bestError) {
          bestError = e;
          best = k;
        }
      EXPECT_LT(bestError, 4.0) << "frame " << order.size() << (swscale ? " (libswscale)" : "");
      order.push_back(best);
      return true;
    });
    ASSERT_TRUE(info) << info.error().message;
    EXPECT_EQ(info->frames, n);
    ASSERT_EQ(order.size(), std::size_t(n));
    for (int k = 0; k < n; ++k) EXPECT_EQ(order[std::size_t(k)], k) << (swscale ? "sws" : "own");
  }
}

TEST_F(Movie, ThePipelineWritesTheFileASerialWriterWould) {
  // The same frames added as fast as the queue takes them and one at a time, for the encoder's
  // own thread count and for one thread: the same bytes.
  for (const int threads : {0, 1}) {
    MovieOptions o;
    o.threads = threads;
    const std::string fast = (dir / "fast.mp4").string(), slow = (dir / "slow.mp4").string();
    ASSERT_EQ(writeNumbered(fast, 40, o, false), "");
    ASSERT_EQ(writeNumbered(slow, 40, o, true), "");
    const std::string a = slurp(fast), b = slurp(slow);
    EXPECT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << "threads " << threads << ": " << a.size() << " vs " << b.size()
                        << " bytes";
  }
}

TEST_F(Movie, OwnConversionShowsWhatLibswscaleShows) {
  const std::string own = (dir / "own.mp4").string(), sws = (dir / "sws.mp4").string();
  MovieOptions o;
  o.crf = 0;  // lossless: only the conversions differ
  ASSERT_EQ(writeNumbered(own, 6, o, false), "");
  o.swscale = true;
  ASSERT_EQ(writeNumbered(sws, 6, o, false), "");
  std::vector<Image> a;
  ASSERT_TRUE(readMovie(own, [&](std::int64_t, const Image& im) {
    a.push_back(im);
    return true;
  }));
  std::size_t k = 0;
  ASSERT_TRUE(readMovie(sws, [&](std::int64_t, const Image& im) {
    EXPECT_LT(meanSquare(im, a.at(k)), 2.0) << "frame " << k;  // edges of the square differ
    ++k;
    return true;
  }));
  EXPECT_EQ(k, 6u);
}

TEST_F(Movie, BadEncoderSettingsAreTold) {
  MovieOptions negative;
  negative.threads = -1;
  auto a = MovieWriter::open((dir / "a.mp4").string(), negative);
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().message.find("threads -1"), std::string::npos) << a.error().message;
  EXPECT_FALSE(fs::exists(dir / "a.mp4"));
  auto missing = readMovie((dir / "none.mp4").string(), [](std::int64_t, const Image&) {
    return true;
  });
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("none.mp4"), std::string::npos);
}

}  // namespace
}  // namespace rubble::render
