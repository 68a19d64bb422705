// `rubble run --resume` and `compare --resume` on run directories that were damaged, mixed up or
// edited (docs/RELIABILITY.md). Each test is a way a resumed run used to continue silently into a
// wrong result; now it is refused with a message, or repaired to the uninterrupted run's bytes.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using rubble::testing::Ran;
using rubble::testing::rubble;
using rubble::testing::slurp;

class RunResume : public rubble::testing::CliTest {
 protected:
  std::string run(const std::string& name, int quakes, const std::string& extra = "") {
    const std::string out = (dir / name).string();
    Ran r =
        rubble("run " + scene + " --quakes " + std::to_string(quakes) + extra + " --out " + out);
    EXPECT_EQ(r.code, 0) << r.output;
    return out;
  }
  static bool has(const Ran& r, const std::string& what) {
    return r.output.find(what) != std::string::npos;
  }
};

// The quake column of series.csv, "0 1 2 ".
std::string quakes(const std::string& csv) {
  std::string out, line;
  std::istringstream in(csv);
  std::getline(in, line);
  while (std::getline(in, line)) out += line.substr(0, line.find(',')) + " ";
  return out;
}

TEST_F(RunResume, ADuplicatedSeriesRowIsRefusedByResumeAndPlot) {
  const std::string out = run("run", 3);
  const std::string csv = slurp(fs::path(out) / "series.csv");
  // Row of quake 1 written twice, the last row lost: quakes 0 1 1 2.
  std::istringstream in(csv);
  std::string header, r0, r1, r2, r3;
  std::getline(in, header);
  std::getline(in, r0);
  std::getline(in, r1);
  std::getline(in, r2);
  std::getline(in, r3);
  std::ofstream(fs::path(out) / "series.csv") << header << "\n"
                                              << r0 << "\n"
                                              << r1 << "\n"
                                              << r1 << "\n"
                                              << r2 << "\n";
  const std::string damaged = slurp(fs::path(out) / "series.csv");
  Ran r = rubble("run --resume --quakes 4 --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "series.csv:4: quake 1 where quake 2 belongs")) << r.output;
  EXPECT_EQ(slurp(fs::path(out) / "series.csv"), damaged);  // left as it was, for a look
  r = rubble("plot " + out + " --out " + (dir / "p.png").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir / "p.png"));
}

TEST_F(RunResume, ATornLastFrameIsWrittenAgainAndTheTrajectoryEqualsAStraightRun) {
  const std::string straight = run("straight", 4), out = run("run", 3);
  const fs::path trajectory = fs::path(out) / "trajectory.bin";
  fs::resize_file(trajectory, fs::file_size(trajectory) - 10);  // quake 3's record torn
  Ran r = rubble("run --resume --quakes 4 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(slurp(trajectory), slurp(fs::path(straight) / "trajectory.bin"));
  EXPECT_NE(slurp(fs::path(out) / "log.txt").find("written again"), std::string::npos);
}

TEST_F(RunResume, ATrajectoryOfAnotherSeedIsRefused) {
  const std::string other = run("other", 3, " --set init.seed=7"), out = run("run", 3);
  fs::copy_file(fs::path(other) / "trajectory.bin", fs::path(out) / "trajectory.bin",
                fs::copy_options::overwrite_existing);
  const std::string series = slurp(fs::path(out) / "series.csv");
  Ran r = rubble("run --resume --quakes 4 --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "is not this run's")) << r.output;
  EXPECT_TRUE(has(r, "another seed")) << r.output;
  EXPECT_EQ(slurp(fs::path(out) / "series.csv"), series);
}

TEST_F(RunResume, ACheckpointOfAnotherSceneIsRefused) {
  // A 3-grain run's checkpoint copied into the 100-grain run's directory.
  const std::string tiny = (dir / "tiny.toml").string();
  std::ofstream(tiny) << "name = \"small\"\n[grains]\nn_large = 1\nn_small = 2\n"
                         "[quake]\nperiod = 2.0\nduration = 0.2\n";
  ASSERT_EQ(rubble("run " + tiny + " --quakes 2 --out " + (dir / "tiny").string()).code, 0);
  const std::string out = run("run", 2);
  fs::copy_file(dir / "tiny" / "checkpoint.bin", fs::path(out) / "checkpoint.bin",
                fs::copy_options::overwrite_existing);
  Ran r = rubble("run --resume --quakes 3 --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "grains.n_large = 1 in the checkpoint, 20 in scene.toml")) << r.output;
}

TEST_F(RunResume, AnEditedSceneTomlIsRefused) {
  const std::string out = run("run", 2);
  std::string toml = slurp(fs::path(out) / "scene.toml");
  toml.replace(toml.find("mu = 0.8"), 8, "mu = 0.5");
  std::ofstream(fs::path(out) / "scene.toml") << toml;
  const std::string series = slurp(fs::path(out) / "series.csv");
  Ran r = rubble("run --resume --quakes 3 --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r,
                  "was edited after the run began (contact.mu = 0.8 in the checkpoint, 0.5 in "
                  "scene.toml)"))
      << r.output;
  EXPECT_EQ(slurp(fs::path(out) / "series.csv"), series);
}

TEST_F(RunResume, AMissingSceneTomlIsWrittenFromTheCheckpoint) {
  const std::string out = run("run", 2);
  const std::string toml = slurp(fs::path(out) / "scene.toml");
  fs::remove(fs::path(out) / "scene.toml");
  Ran r = rubble("run --resume --quakes 3 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(slurp(fs::path(out) / "scene.toml"), toml);
}

TEST_F(RunResume, TheSeriesMustReachTheCheckpointAndRowsPastItAreDropped) {
  // A series shorter than the checkpoint is refused. Rows past it (series.csv is written just
  // before checkpoint.bin, so a kill between the two leaves one more) are dropped, and the
  // resumed run ends with the series of the run never stopped.
  const std::string out = run("run", 2), longer = run("longer", 4);
  std::string csv = slurp(fs::path(out) / "series.csv");
  csv.resize(csv.rfind('\n', csv.size() - 2) + 1);  // quake 2's row lost
  std::ofstream(fs::path(out) / "series.csv") << csv;
  Ran r = rubble("run --resume --quakes 3 --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "has 2 rows but the checkpoint expects 3")) << r.output;
  fs::copy_file(fs::path(longer) / "series.csv", fs::path(out) / "series.csv",
                fs::copy_options::overwrite_existing);
  r = rubble("run --resume --quakes 4 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(quakes(slurp(fs::path(out) / "series.csv")), "0 1 2 3 4 ");
  EXPECT_EQ(slurp(fs::path(out) / "series.csv"), slurp(fs::path(longer) / "series.csv"));
}

}  // namespace
