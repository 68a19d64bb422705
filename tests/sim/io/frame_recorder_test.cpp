// The frame plan and the recorder inside a real run: which frames a run records, and that a
// resumed run's trajectory is byte for byte the uninterrupted run's, even when frames written
// after the checkpoint and a torn record were left behind by a kill.

#include "sim/io/frame_recorder.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/io/run_loop.h"
#include "sim/io/atomic_file.h"
#include "sim/io/trajectory.h"

namespace rubble::sim {
namespace {

namespace fs = std::filesystem;

TEST(FramePlan, QuakeListsAndDurations) {
  auto list = parseQuakeList("10,3-5,4", "--frames-quakes");
  ASSERT_TRUE(list);
  EXPECT_EQ(*list, (std::vector<std::int64_t>{3, 4, 5, 10}));
  for (const char* bad : {"", "a", "5-3", "-1", "3,", "1-x"}) {
    auto r = parseQuakeList(bad, "--frames-quakes");
    EXPECT_FALSE(r) << bad;
    if (!r) {
      EXPECT_NE(r.error().message.find("--frames-quakes"), std::string::npos);
    }
  }
  EXPECT_DOUBLE_EQ(*parseSeconds("0.05s", "--frames-every"), 0.05);
  EXPECT_DOUBLE_EQ(*parseSeconds("2", "--frames-every"), 2.0);
  EXPECT_FALSE(parseSeconds("0s", "--frames-every"));
  EXPECT_FALSE(parseSeconds("fast", "--frames-every"));
}

TEST(FramePlan, FormatReadsBack) {
  FramePlan p;
  p.everySeconds = 0.05;
  p.quakes = {10, 11};
  p.contacts = true;
  auto back = FramePlan::parse(p.format());
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->everySeconds, 0.05);
  EXPECT_EQ(back->quakes, p.quakes);
  EXPECT_TRUE(back->contacts);
  EXPECT_TRUE(back->enabled);
  FramePlan off;
  off.enabled = false;
  EXPECT_FALSE(FramePlan::parse(off.format())->enabled);
  EXPECT_FALSE(FramePlan::parse("every=0.1 speed=3"));
}

class RecorderRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rubble_recorder_test_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    scene.name = "tiny";
    scene.grains.nLarge = 10;
    scene.grains.nSmall = 40;
    scene.quake.period = 2.0;  // 4000 steps of 5e-4 s
    scene.quake.duration = 0.2;
  }
  void TearDown() override { fs::remove_all(dir); }

  RunRequest request(const std::string& name, std::int64_t quakes) const {
    RunRequest r;
    r.scene = scene;
    r.outDir = (dir / name).string();
    r.quakes = quakes;
    r.frames.quakes = {1};
    r.frames.everySeconds = 0.1;
    r.frames.contacts = true;
    return r;
  }

  fs::path dir;
  SceneDef scene;
};

TEST_F(RecorderRun, RecordsEveryPeriodEndAndTheSlowMotionQuake) {
  auto out = executeRun(request("a", 2));
  ASSERT_TRUE(out) << out.error().message;
  auto r = TrajectoryReader::open((dir / "a" / "trajectory.bin").string());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->header().pile.scene, "tiny");
  EXPECT_EQ(r->header().stepsPerPeriod, 4000);
  // Period ends of quakes 0, 1, 2, and period 1 every 200 steps (0.1 s): steps 200 … 3800.
  const auto& f = r->frames();
  ASSERT_EQ(f.size(), 3u + 19u);
  EXPECT_TRUE(f[0].periodEnd);
  EXPECT_EQ(f[0].quake, 0);
  EXPECT_DOUBLE_EQ(f[0].time, 2.0);
  for (std::size_t k = 1; k <= 19; ++k) {
    EXPECT_FALSE(f[k].periodEnd);
    EXPECT_EQ(f[k].quake, 1);
    EXPECT_EQ(f[k].stepInPeriod, static_cast<std::int64_t>(200 * k));
    EXPECT_NEAR(f[k].time, 2.0 + 0.1 * static_cast<double>(k), 1e-9);
  }
  EXPECT_TRUE(f[20].periodEnd);
  EXPECT_EQ(f[20].quake, 1);
  EXPECT_EQ(f[21].quake, 2);
  EXPECT_TRUE(f[21].hasContacts);
  EXPECT_GT(f[21].contacts, 0u);
  // The series' Ψ and the frames' agree at the period ends.
  EXPECT_DOUBLE_EQ(f[21].bigPsi, out->series.back().bigPsi);
}

TEST_F(RecorderRun, AResumedRunRecordsTheSameTrajectory) {
  ASSERT_TRUE(executeRun(request("straight", 3)));
  ASSERT_TRUE(executeRun(request("resumed", 1)));
  const std::string path = (dir / "resumed" / "trajectory.bin").string();
  // What a kill after the checkpoint leaves: frames past it, then a torn record.
  {
    auto w = TrajectoryWriter::resume(path, 1, 4000);
    ASSERT_TRUE(w);
    auto r = TrajectoryReader::open(path);
    auto extra = r->read(r->frames().size() - 1);
    extra->quake = 2;
    ASSERT_TRUE(w->append(*extra));
  }
  {
    auto bytes = readFile(path);
    ASSERT_TRUE(writeFileAtomic(path, *bytes + bytes->substr(bytes->size() - 500)));
  }
  RunRequest resume = request("resumed", 3);
  resume.resume = true;
  resume.frames = FramePlan{};  // the stored plan must win
  auto out = executeRun(resume);
  ASSERT_TRUE(out) << out.error().message;
  EXPECT_EQ(*readFile(path), *readFile((dir / "straight" / "trajectory.bin").string()));
}

TEST_F(RecorderRun, NoFramesRecordsNothingAndClearsAStaleTrajectory) {
  ASSERT_TRUE(executeRun(request("a", 1)));
  ASSERT_TRUE(fs::exists(dir / "a" / "trajectory.bin"));
  RunRequest again = request("a", 1);
  again.force = true;
  again.frames.enabled = false;
  ASSERT_TRUE(executeRun(again));
  EXPECT_FALSE(fs::exists(dir / "a" / "trajectory.bin"));
}

}  // namespace
}  // namespace rubble::sim
