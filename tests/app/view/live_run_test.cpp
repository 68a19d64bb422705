// `rubble view SCENE`'s live run: paused at a period end until asked, one quake per step, a key
// changed mid-run through the checkpoint (and logged), and afterwards a normal run directory;
// a checkpoint asked for mid-run (stop, resume) leaves the series an uninterrupted run writes.

#include "app/view/live_run.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "sim/io/json.h"
#include "sim/io/run_directory.h"
#include "sim/io/scene_io.h"

namespace rubble::app::view {
namespace {

namespace fs = std::filesystem;

sim::SceneDef tinyScene() {
  auto s = sim::parseScene(
      "name = \"tiny\"\n[grains]\nn_large = 5\nn_small = 20\n[quake]\nperiod = 1.0\n"
      "duration = 0.1\n",
      "tiny.toml");
  EXPECT_TRUE(s) << s.error().message;
  return *s;
}

// Polls the run's state until `done` holds (at most 30 s).
template <typename F>
sim::Json waitFor(const LiveRun& run, F done) {
  for (int i = 0; i < 3000; ++i) {
    auto j = sim::parseJson(run.stateJson(), "state");
    if (j && done(*j)) return *j;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ADD_FAILURE() << "timed out; state " << run.stateJson();
  return {};
}

TEST(LiveRun, StepsPausesChangesAKeyAndLeavesARunDirectory) {
  const fs::path dir = fs::temp_directory_path() / ("rubble_live_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  sim::RunRequest req;
  req.scene = tinyScene();
  req.sceneSource = "tiny.toml";
  req.outDir = dir.string();
  req.quakes = 4;
  auto feed = std::make_shared<LiveFeed>("live", req.outDir);
  LiveRun run(req, feed, /*startPaused=*/true);
  run.start();
  // Paused at the first period end (quake 0), and it stays there.
  waitFor(run, [](const sim::Json& j) { return j["state"] == "paused" && j["quake"] == 0; });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(sim::parseJson(run.stateJson(), "s")->at("quake"), 0);
  EXPECT_EQ(feed->frames().size(), 1u);
  // One quake per step.
  ASSERT_TRUE(run.command("step", ""));
  waitFor(run, [](const sim::Json& j) { return j["state"] == "paused" && j["quake"] == 1; });
  EXPECT_EQ(feed->frames().size(), 2u);
  EXPECT_EQ(feed->series().size(), 2u);
  // A key changed at the period end: applied through the checkpoint, listed, logged.
  ASSERT_TRUE(run.command("set", "contact.mu=0.61"));
  auto changed = waitFor(run, [](const sim::Json& j) { return j["changes"].size() == 1; });
  EXPECT_EQ(changed["changes"][0], "quake 1: contact.mu=0.61");
  // A paused run stays where it is while it takes a change or writes a checkpoint.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  auto still = *sim::parseJson(run.stateJson(), "s");
  EXPECT_EQ(still["quake"], 1);
  EXPECT_EQ(still["state"], "paused");
  EXPECT_EQ(feed->frames().size(), 2u);
  ASSERT_TRUE(run.command("checkpoint", ""));
  waitFor(run, [](const sim::Json& j) {
    return j["message"].get<std::string>().rfind("checkpoint written at quake 1", 0) == 0;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  still = *sim::parseJson(run.stateJson(), "s");
  EXPECT_EQ(still["quake"], 1);
  EXPECT_EQ(still["state"], "paused");
  // Mistakes are refused at once, with the reason, and change nothing.
  EXPECT_FALSE(run.command("set", "no equals sign"));
  auto unknown = run.command("set", "contact.nonsense=1");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("contact.nonsense"), std::string::npos);
  auto fixed = run.command("set", "grains.n_large=7");
  ASSERT_FALSE(fixed);
  EXPECT_NE(fixed.error().message.find("changes the grains"), std::string::npos);
  EXPECT_FALSE(run.command("set", "contact.mu=-3"));
  EXPECT_EQ(sim::parseJson(run.stateJson(), "s")->at("changes").size(), 1u);
  // One step from here is one quake.
  ASSERT_TRUE(run.command("step", ""));
  waitFor(run, [](const sim::Json& j) { return j["state"] == "paused" && j["quake"] == 2; });
  ASSERT_TRUE(run.command("run", ""));
  auto done = waitFor(run, [](const sim::Json& j) { return j["state"] == "finished"; });
  EXPECT_EQ(done["quake"], 4);
  run.stop();
  // The directory is a normal run: five rows, a checkpoint with the changed friction, the log.
  auto record = sim::loadRun(dir.string());
  ASSERT_TRUE(record) << record.error().message;
  EXPECT_EQ(record->series.size(), 5u);
  std::ifstream log(dir / "log.txt");
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_NE(text.str().find("view: set contact.mu=0.61 after quake 1"), std::string::npos)
      << text.str();
  auto summary = sim::readJsonFile((dir / "summary.json").string());
  ASSERT_TRUE(summary);
  EXPECT_EQ((*summary)["status"], "completed");
  // scene.toml holds the physics the run continued with, so the directory resumes.
  auto scene = sim::loadScene((dir / "scene.toml").string());
  ASSERT_TRUE(scene) << scene.error().message;
  EXPECT_EQ(scene->contact.mu, 0.61);
  fs::remove_all(dir);
}

TEST(LiveRun, ACheckpointMidRunChangesNoBit) {
  const fs::path base =
      fs::temp_directory_path() / ("rubble_live_cp_" + std::to_string(::getpid()));
  fs::remove_all(base);
  sim::RunRequest req;
  req.scene = tinyScene();
  req.sceneSource = "tiny.toml";
  req.quakes = 6;
  req.outDir = (base / "plain").string();
  auto plain = sim::executeRun(req);
  ASSERT_TRUE(plain && plain->completed);
  req.outDir = (base / "live").string();
  LiveRun run(req, std::make_shared<LiveFeed>("live", req.outDir), /*startPaused=*/true);
  run.start();
  waitFor(run, [](const sim::Json& j) { return j["quake"] == 0; });
  ASSERT_TRUE(run.command("step", ""));
  waitFor(run, [](const sim::Json& j) { return j["quake"] == 1 && j["state"] == "paused"; });
  ASSERT_TRUE(run.command("checkpoint", ""));
  waitFor(run, [](const sim::Json& j) {
    return j["message"].get<std::string>().rfind("checkpoint written", 0) == 0;
  });
  ASSERT_TRUE(run.command("run", ""));
  waitFor(run, [](const sim::Json& j) { return j["state"] == "finished"; });
  run.stop();
  auto read = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  const std::string a = read(base / "plain" / "series.csv"), b = read(base / "live" / "series.csv");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  fs::remove_all(base);
}

}  // namespace
}  // namespace rubble::app::view
