// `rubble movie` through the real binary: an MP4 with one frame per recorded frame, a PNG
// sequence, and the errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

extern "C" {
#include <libavformat/avformat.h>
}

#include "picture_commands_test.h"
#include "render/png_io.h"

namespace rubble::app {
namespace {

using testing::PictureRun;
using testing::rubble;

struct Probe {
  int frames = 0, width = 0, height = 0;
  int keyFrames = 0;
  double fps = 0.0;  // the stream's average frame rate
};

Probe probe(const std::string& path) {
  Probe p;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return p;
  avformat_find_stream_info(fmt, nullptr);
  p.width = fmt->streams[0]->codecpar->width;
  p.height = fmt->streams[0]->codecpar->height;
  p.fps = av_q2d(fmt->streams[0]->avg_frame_rate);
  AVPacket* pkt = av_packet_alloc();
  while (av_read_frame(fmt, pkt) >= 0) {
    p.frames += pkt->stream_index == 0;
    p.keyFrames += pkt->stream_index == 0 && (pkt->flags & AV_PKT_FLAG_KEY);
    av_packet_unref(pkt);
  }
  av_packet_free(&pkt);
  avformat_close_input(&fmt);
  return p;
}

// The fixture's run: period ends 0..3, and quake 1 every 0.25 s (steps 500 … 3500: 7 frames).
constexpr int kAllFrames = 4 + 7;

TEST_F(PictureRun, MovieHasOneFramePerRecordedFrame) {
  const std::string out = (dir / "all.mp4").string();
  const auto r = rubble("movie " + run + " --out " + out + " --size 320x240 --fps 10");
  ASSERT_EQ(r.code, 0) << r.output;
  const Probe p = probe(out);
  EXPECT_EQ(p.frames, kAllFrames);
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 240);
  // --from/--to select quakes; --every thins.
  const std::string part = (dir / "part.mp4").string();
  ASSERT_EQ(rubble("movie " + run + " --out " + part + " --size 160x120 --from 1 --to 1").code, 0);
  EXPECT_EQ(probe(part).frames, 7 + 1);  // quake 1's slow-motion frames and its period end
  ASSERT_EQ(rubble("movie " + run + " --out " + part + " --size 160x120 --every 2").code, 0);
  EXPECT_EQ(probe(part).frames, (kAllFrames + 1) / 2);
}

TEST_F(PictureRun, AShortMovieHoldsEachFrameLongEnoughToBeSeen) {
  // 11 frames at the old fixed 30 fps lasted 0.37 s; without --fps each is held so that the
  // movie lasts about 4 s (2 fps: 5.5 s), and 3 frames play at 1 fps.
  const std::string out = (dir / "held.mp4").string();
  ASSERT_EQ(rubble("movie " + run + " --out " + out + " --size 160x120").code, 0);
  Probe p = probe(out);
  EXPECT_EQ(p.frames, kAllFrames);
  EXPECT_NEAR(p.fps, 2.0, 1e-6);
  ASSERT_EQ(
      rubble("movie " + run + " --out " + out + " --size 160x120 --from 1 --to 3 --every 4").code,
      0);
  p = probe(out);
  EXPECT_EQ(p.frames, 3);
  EXPECT_NEAR(p.fps, 1.0, 1e-6);
  // A frame rate asked for is kept.
  ASSERT_EQ(rubble("movie " + run + " --out " + out + " --size 160x120 --fps 24").code, 0);
  EXPECT_NEAR(probe(out).fps, 24.0, 1e-6);
}

TEST_F(PictureRun, MovieAsAPngSequence) {
  const std::string seq = (dir / "seq").string();
  const auto r = rubble("movie " + run + " --frames-dir " + seq + " --size 64x48 --from 2");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"/frame_000000.png", "/frame_000001.png"}) {
    auto png = render::readPng(seq + f);
    ASSERT_TRUE(png) << f;
    EXPECT_EQ(png->width, 64);
  }
  EXPECT_FALSE(std::filesystem::exists(seq + "/frame_000002.png"));
}

TEST_F(PictureRun, SeveralRunsPlaySideBySide) {
  const std::string scene = (dir / "tiny.toml").string();
  const std::string twin = (dir / "twin").string(), plain = (dir / "plain").string();
  ASSERT_EQ(rubble("run " + scene + " --quakes 3 --out " + twin +
                   " --set init.seed=9 --frames-quakes 1 --frames-every 0.25s")
                .code,
            0);
  ASSERT_EQ(rubble("run " + scene + " --quakes 3 --out " + plain).code, 0);
  const std::string out = (dir / "side.mp4").string();
  const auto r = rubble("movie " + run + " " + twin + " --out " + out + " --size 320x180");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(probe(out).frames, kAllFrames);
  // Without the slow-motion frames the second run cannot show the same instants.
  const auto bad = rubble("movie " + run + " " + plain + " --out " + out + " --size 320x180");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("has no frame at t = 2.250000 s (quake 1)"), std::string::npos)
      << bad.output;
  // Period ends alone match across the two.
  EXPECT_EQ(rubble("movie " + plain + " " + run + " --out " + out + " --size 320x180").code, 0);
  EXPECT_EQ(probe(out).frames, 4);
}

TEST_F(PictureRun, MovieErrorsSayWhatToDo) {
  const std::string out = (dir / "bad.mp4").string();
  auto r = rubble("movie " + run + " --out " + out + " --encoder no_such_encoder");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("'no_such_encoder' is not in this libavcodec"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("--frames-dir"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
  r = rubble("movie " + run + " --out " + out + " --size 321x240");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("even"), std::string::npos) << r.output;
  r = rubble("movie " + run + " --out " + out + " --from 50");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no recorded frame between quakes 50"), std::string::npos) << r.output;
  r = rubble("movie " + run);
  EXPECT_EQ(r.code, 2);
}

TEST_F(PictureRun, ABadX264SettingIsAnErrorNamingItAndLosesNothing) {
  // libavcodec alone only warns of a setting x264 does not know and encodes without it; here
  // it stops the movie before anything is written: the file already there is untouched and no
  // temporary file is left beside it.
  const std::filesystem::path out = dir / "kept.mp4";
  std::filesystem::remove(out);
  { std::ofstream(out) << "an earlier movie"; }
  const auto entries = [&] {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::vector<std::string> before = entries();
  const auto contents = [&] {
    std::ifstream in(out);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  auto r = rubble("movie " + run + " --out " + out.string() +
                  " --size 160x120 --x264-params keyint=10:no_such_key=3");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("x264 has no setting 'no_such_key'"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("keyint'"), std::string::npos) << r.output;  // the good one is fine
  EXPECT_EQ(contents(), "an earlier movie");
  EXPECT_EQ(entries(), before);
  // A known key with a value x264 refuses, and an entry that is not key=value.
  r = rubble("movie " + run + " --out " + out.string() + " --size 160x120 --x264-params bframes=many");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("'bframes' or refuses its value 'many'"), std::string::npos) << r.output;
  r = rubble("movie " + run + " --out " + out.string() + " --size 160x120 --x264-params keyint");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("'keyint' is not key=value"), std::string::npos) << r.output;
  EXPECT_EQ(contents(), "an earlier movie");
  EXPECT_EQ(entries(), before);
  // Settings x264 takes are used: a key frame every 2 frames.
  r = rubble("movie " + run + " --out " + out.string() +
             " --size 160x120 --x264-params keyint=2:min-keyint=1:scenecut=0");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(probe(out.string()).frames, kAllFrames);
  EXPECT_EQ(probe(out.string()).keyFrames, (kAllFrames + 1) / 2);
}

TEST_F(PictureRun, RateControlAndTuneReachTheEncoder) {
  const auto size = [&](const std::string& name) {
    return std::filesystem::file_size(dir / name);
  };
  const std::string common = " --size 320x240 --fps 10";
  for (const char* q : {"--qp 4", "--qp 40", "--crf 4", "--crf 40", "--qp 40 --tune animation"}) {
    std::string name = std::string(q) + ".mp4";
    std::replace(name.begin(), name.end(), ' ', '_');
    const auto r = rubble("movie " + run + " --out " + (dir / name).string() + common + " " + q);
    ASSERT_EQ(r.code, 0) << q << ": " << r.output;
    EXPECT_EQ(probe((dir / name).string()).frames, kAllFrames) << q;
  }
  // A finer quantiser (either kind) keeps more detail in more bytes.
  EXPECT_GT(size("--qp_4.mp4"), 2 * size("--qp_40.mp4"));
  EXPECT_GT(size("--crf_4.mp4"), 2 * size("--crf_40.mp4"));
  // tune animation adds B frames to ultrafast: a different file of the same frames.
  EXPECT_NE(size("--qp_40_--tune_animation.mp4"), size("--qp_40.mp4"));
  const std::string out = (dir / "bad.mp4").string();
  auto r = rubble("movie " + run + " --out " + out + common + " --qp 20 --crf 20");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--crf N or --qp N, not both"), std::string::npos) << r.output;
  r = rubble("movie " + run + " --out " + out + common + " --tune no_such_tune");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("no tune 'no_such_tune'"), std::string::npos) << r.output;
  r = rubble("movie " + run + " --out " + out + common + " --qp 52");
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace rubble::app
