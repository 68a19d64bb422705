// `rubble run` end to end through the real binary: files, exit codes, messages, resume.

#include <gtest/gtest.h>

#include "cli_runner.h"

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using rubble::testing::Ran;
using rubble::testing::rubble;
using rubble::testing::slurp;

class RunCommand : public rubble::testing::CliTest {};

TEST_F(RunCommand, WritesTheRunDirectory) {
  const fs::path out = dir / "run";
  Ran r = rubble("run " + scene + " --quakes 3 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"scene.toml", "series.csv", "summary.json", "checkpoint.bin", "log.txt"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string series = slurp(out / "series.csv");
  EXPECT_EQ(series.rfind("quake,time,psi,Psi,", 0), 0u);
  EXPECT_EQ(std::count(series.begin(), series.end(), '\n'), 5);  // header + quakes 0..3
  const std::string resolved = slurp(out / "scene.toml");
  EXPECT_NE(resolved.find("n_large = 20"), std::string::npos);
  EXPECT_NE(resolved.find("kn = 10000.0"), std::string::npos);  // defaults written out
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos);
  EXPECT_NE(summary.find("\"us_per_step\""), std::string::npos);
  EXPECT_NE(summary.find("\"r_ast_rule\""), std::string::npos);
}

TEST_F(RunCommand, ResumeGivesTheSameSeriesAsAStraightRun) {
  ASSERT_EQ(rubble("run " + scene + " --quakes 4 --out " + (dir / "a").string()).code, 0);
  ASSERT_EQ(rubble("run " + scene + " --quakes 2 --out " + (dir / "b").string()).code, 0);
  Ran r = rubble("run --resume --out " + (dir / "b").string() + " --quakes 4");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(slurp(dir / "a" / "series.csv"), slurp(dir / "b" / "series.csv"));
}

// soft.threads changes no bit (contact_forces.h): one thread and two give the same series and
// the same trajectory, frame for frame, through the collapse and three quakes.
TEST_F(RunCommand, TwoThreadsGiveTheSeriesAndFramesOfOneThread) {
  const fs::path one = dir / "one", two = dir / "two";
  Ran a = rubble("run " + scene + " --quakes 3 --set soft.threads=1 --out " + one.string());
  ASSERT_EQ(a.code, 0) << a.output;
  Ran b = rubble("run " + scene + " --quakes 3 --set soft.threads=2 --out " + two.string());
  ASSERT_EQ(b.code, 0) << b.output;
  const std::string series = slurp(one / "series.csv");
  EXPECT_EQ(std::count(series.begin(), series.end(), '\n'), 5);  // header + quakes 0..3
  EXPECT_EQ(slurp(two / "series.csv"), series);
  const std::string frames = slurp(one / "trajectory.bin");
  EXPECT_GT(frames.size(), 1000u);
  EXPECT_TRUE(slurp(two / "trajectory.bin") == frames) << "trajectories differ";
  EXPECT_NE(slurp(two / "scene.toml").find("threads = 2"), std::string::npos);
}

// --threads N is --set soft.threads=N, and may change on --resume: still the same series.
TEST_F(RunCommand, ThreadsOptionSetsTheSceneKeyAndMayChangeOnResume) {
  const fs::path one = dir / "one", two = dir / "two";
  ASSERT_EQ(rubble("run " + scene + " --quakes 4 --threads 1 --out " + one.string()).code, 0);
  Ran r = rubble("run " + scene + " --quakes 2 --threads 2 --out " + two.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(slurp(two / "scene.toml").find("threads = 2"), std::string::npos);
  r = rubble("run --resume --out " + two.string() + " --quakes 4 --threads 1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(slurp(two / "series.csv"), slurp(one / "series.csv"));
  r = rubble("run " + scene + " --threads two --out " + (dir / "x").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("not a whole number"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "x" / "series.csv"));
}

TEST_F(RunCommand, RefusesToOverwriteARun) {
  const std::string out = (dir / "run").string();
  ASSERT_EQ(rubble("run " + scene + " --quakes 1 --out " + out).code, 0);
  const std::string before = slurp(dir / "run" / "series.csv");
  Ran r = rubble("run " + scene + " --quakes 1 --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("already holds a run"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(dir / "run" / "series.csv"), before);  // nothing lost
}

TEST_F(RunCommand, BadInputGivesMessageAndExitCode) {
  Ran r = rubble("run " + scene + " --set contact.mu=-2 --out " + (dir / "x").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("contact.mu"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "x"));
  r = rubble("run /no/such/scene.toml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/no/such/scene.toml"), std::string::npos);
  r = rubble("run " + scene + " --quakes lots");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--quakes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'lots' is not a whole number"), std::string::npos) << r.output;
  r = rubble("run --resume --out " + (dir / "none").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no checkpoint"), std::string::npos) << r.output;
  r = rubble("frobnicate");
  EXPECT_EQ(r.code, 2);
}

TEST_F(RunCommand, DamagedCheckpointIsRefusedAndKept) {
  const fs::path out = dir / "run";
  ASSERT_EQ(rubble("run " + scene + " --quakes 1 --out " + out.string()).code, 0);
  {
    std::fstream f(out / "checkpoint.bin", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x7f');
  }
  const std::string series = slurp(out / "series.csv");
  Ran r = rubble("run --resume --out " + out.string() + " --quakes 2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("damaged"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(out / "series.csv"), series);
}

}  // namespace

namespace {

// A quake of 6 s on the 100-grain pile throws grains out so far that they come back too fast for
// k_n: the health check stops the run in period 1, after the first period end.
TEST_F(RunCommand, AFailedRunKeepsTheSeriesAndTheLastPeriodEndCheckpoint) {
  const fs::path out = dir / "run";
  const std::string sets = " --set quake.period=12.5 --set quake.duration=6";
  Ran r = rubble("run " + scene + sets + " --quakes 3 --out " + out.string());
  ASSERT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("health check failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("period 1"), std::string::npos) << r.output;
  const std::string series = slurp(out / "series.csv");
  EXPECT_EQ(std::count(series.begin(), series.end(), '\n'), 2);  // header + quake 0
  EXPECT_NE(slurp(out / "summary.json").find("\"status\": \"failed\""), std::string::npos);
  EXPECT_NE(slurp(out / "log.txt").find("FAILED"), std::string::npos);
  // The checkpoint is the end of period 0: resuming runs into the same failure, at the same step.
  Ran again = rubble("run --resume --out " + out.string() + " --quakes 3");
  EXPECT_EQ(again.code, 1) << again.output;
  const auto step = [](const std::string& text) { return text.substr(text.find("step "), 20); };
  EXPECT_EQ(step(again.output), step(r.output));
  EXPECT_EQ(slurp(out / "series.csv"), series);
}

}  // namespace

namespace {

// Ctrl-C (SIGINT) stops the run before its next step, keeping the last period end's checkpoint,
// and exits 130; --resume then ends with exactly the series of an uninterrupted run. The signal
// is sent 0.2 s after series.csv is first written: a SIGINT that comes before the handler is
// installed is lost (sh starts background jobs with SIGINT ignored), and on a loaded machine the
// start can take longer than any fixed wait. 1000 quakes: 300 of this small scene once ended
// within 0.5 s of the first row on an idle machine with the faster solver, so no signal came.
TEST_F(RunCommand, InterruptedRunResumesToTheSameSeries) {
  const std::string a = (dir / "straight").string(), b = (dir / "interrupted").string();
  ASSERT_EQ(rubble("run " + scene + " --quakes 1000 --no-frames --out " + a).code, 0);
  const std::string cmd = "sh -c '" + std::string(RUBBLE_BINARY_DIR) + "/rubble run " + scene +
                          " --quakes 1000 --no-frames --checkpoint-seconds 1 --out " + b +
                          " > /dev/null 2>&1 & pid=$!; while [ ! -s " + b +
                          "/series.csv ]; do sleep 0.05; done; sleep 0.2; kill -INT $pid; "
                          "wait $pid; echo exit=$?'";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[64] = {};
  ASSERT_NE(std::fgets(buf, sizeof buf, p), nullptr);
  pclose(p);
  ASSERT_EQ(std::string(buf), "exit=130\n") << "the run must still be going 0.2 s after quake 0";
  const std::string partial = slurp(fs::path(b) / "series.csv");
  const long rows = std::count(partial.begin(), partial.end(), '\n') - 1;
  EXPECT_GT(rows, 0);
  EXPECT_LT(rows, 1001);
  EXPECT_NE(slurp(fs::path(b) / "log.txt").find("interrupted"), std::string::npos);
  Ran resumed = rubble("run --resume --out " + b + " --quakes 1000");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(slurp(fs::path(b) / "series.csv"), slurp(fs::path(a) / "series.csv"));
}

}  // namespace
