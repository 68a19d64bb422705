// `rubble run` against hostile or careless use (docs/RELIABILITY.md): paths that cannot be used,
// directories given as scenes, scene names that are not file names, a second writer on the same
// directory, a run directory that lost its series, full disks, signals. Each test is one failure
// that was seen, as a command; none may end in an abort (exit 134).

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using rubble::testing::Ran;
using rubble::testing::rubble;
using rubble::testing::rubbleIn;
using rubble::testing::rubbleUnprivileged;
using rubble::testing::shell;
using rubble::testing::slurp;

class RunSafety : public rubble::testing::CliTest {
 protected:
  // The small scene under another name (the name line replaced).
  std::string sceneNamed(const std::string& tomlName, const std::string& file) {
    std::string text = slurp(scene);
    text.replace(0, text.find('\n'), "name = " + tomlName);
    const std::string path = (dir / file).string();
    std::ofstream(path) << text;
    return path;
  }
  static bool has(const Ran& r, const std::string& what) {
    return r.output.find(what) != std::string::npos;
  }
};

constexpr int kAbort = 134;  // what an uncaught exception gave before

TEST_F(RunSafety, AnOutPathTooLongOrLoopingIsAMessageNotAnAbort) {
  Ran r = rubble("run " + scene + " --quakes 1 --out " + (dir / std::string(300, 'x')).string());
  EXPECT_EQ(r.code, 2) << r.output;  // an --out that cannot even be looked at: bad input
  EXPECT_TRUE(has(r, "File name too long")) << r.output;
  fs::create_symlink("loop_b", dir / "loop_a");
  fs::create_symlink("loop_a", dir / "loop_b");
  r = rubble("run " + scene + " --quakes 1 --out " + (dir / "loop_a" / "run").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "Too many levels of symbolic links")) << r.output;
}

TEST_F(RunSafety, ASymlinkLoopInsideARunIsAMessageNotAnAbort) {
  const fs::path out = dir / "run";
  ASSERT_EQ(rubble("run " + scene + " --quakes 1 --out " + out.string()).code, 0);
  fs::remove(out / "trajectory.bin");
  fs::create_symlink("trajectory.bin", out / "trajectory.bin");
  const std::string series = slurp(out / "series.csv");
  for (const std::string& args : {"run --resume --quakes 2 --out " + out.string(),
                                  "export " + out.string() + " --out " + (dir / "x.xyz").string(),
                                  "run " + scene + " --force --quakes 1 --out " + out.string()}) {
    Ran r = rubble(args);
    EXPECT_NE(r.code, kAbort) << args;
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_TRUE(has(r, "trajectory.bin")) << args << "\n" << r.output;
  }
  EXPECT_EQ(slurp(out / "series.csv"), series);  // refused before anything was written
}

TEST_F(RunSafety, AnUnreadableDirectoryIsAMessageForAnUnprivilegedUser) {
  const fs::path locked = dir / "locked", out = locked / "run";
  ASSERT_EQ(rubble("run " + scene + " --quakes 1 --out " + out.string()).code, 0);
  fs::permissions(dir, fs::perms::all);  // the user can reach `locked`, not into it
  fs::permissions(locked, fs::perms::none);
  for (const std::string& args : {"run --resume --quakes 2 --out " + out.string(),
                                  "plot " + out.string() + " --out " + (dir / "p.png").string(),
                                  "export " + out.string() + " --out " + (dir / "x.xyz").string(),
                                  "run " + scene + " --quakes 1 --out " + (locked / "new").string(),
                                  "check " + (locked / "s.toml").string()}) {
    Ran r = rubbleUnprivileged(args);
    EXPECT_NE(r.code, kAbort) << args;
    EXPECT_TRUE(r.code == 1 || r.code == 2) << args << "\n" << r.output;
    EXPECT_TRUE(has(r, "Permission denied")) << args << "\n" << r.output;
  }
  fs::permissions(locked, fs::perms::owner_all);
}

TEST_F(RunSafety, ALongSceneNameRunsIntoAShortDirectoryUnderRuns) {
  const std::string named = sceneNamed("\"" + std::string(300, 'n') + "\"", "long.toml");
  Ran r = rubbleIn(dir.string(), "run " + named + " --quakes 1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "runs" / std::string(80, 'n') / "series.csv"));
}

TEST_F(RunSafety, ASceneNameNeverWritesOutsideRuns) {
  fs::create_directories(dir / "work");
  const std::string up = sceneNamed("\"../../escaped\"", "up.toml");
  Ran r = rubbleIn((dir / "work").string(), "run " + up + " --quakes 1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "escaped"));
  EXPECT_TRUE(fs::exists(dir / "work" / "runs" / "_._.._escaped" / "series.csv"));
  const std::string empty = sceneNamed("\"\"", "empty.toml");
  r = rubbleIn((dir / "work").string(), "run " + empty + " --quakes 1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "work" / "runs" / "series.csv"));
  EXPECT_TRUE(fs::exists(dir / "work" / "runs" / "unnamed" / "series.csv"));
}

TEST_F(RunSafety, ANameWithANewlineGivesAResumableRun) {
  const std::string named = sceneNamed("\"two\\nlines\\u0001\"", "nl.toml");
  const std::string out = (dir / "run").string();
  ASSERT_EQ(rubble("run " + named + " --quakes 1 --out " + out).code, 0);
  Ran r = rubble("run --resume --quakes 2 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(rubble("plot " + out + " --out " + (dir / "p.png").string()).code, 0);
}

TEST_F(RunSafety, ADirectoryIsNotASceneFile) {
  for (const std::string& args :
       {"run " + dir.string() + " --quakes 1 --out " + (dir / "x").string(),
        "check " + dir.string()}) {
    Ran r = rubble(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_TRUE(has(r, "is a directory")) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "x"));
}

TEST_F(RunSafety, ARunWithoutItsSeriesIsStillARun) {
  const fs::path out = dir / "run";
  ASSERT_EQ(rubble("run " + scene + " --quakes 2 --out " + out.string()).code, 0);
  fs::remove(out / "series.csv");
  const std::string checkpoint = slurp(out / "checkpoint.bin");
  const std::string trajectory = slurp(out / "trajectory.bin");
  Ran r = rubble("run " + scene + " --set init.seed=5 --quakes 1 --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "already holds a run")) << r.output;
  EXPECT_TRUE(has(r, "checkpoint.bin")) << r.output;
  EXPECT_EQ(slurp(out / "checkpoint.bin"), checkpoint);
  EXPECT_EQ(slurp(out / "trajectory.bin"), trajectory);
}

// Two writers started together on one directory: one runs, the other is refused at once with
// the first one's pid, and the directory holds one seed's run, whole.
TEST_F(RunSafety, ASecondWriterIsRefusedNamingTheFirst) {
  const std::string out = (dir / "run").string(), bin = rubble::testing::rubbleBinary();
  // Long enough that the first run still holds the lock when the second starts 0.3 s later (40
  // quakes of this pile took ~0.3 s once the solver got faster, and the test raced).
  const std::string slow = " --quakes 400 --no-frames --checkpoint-seconds 0 --out " + out;
  Ran r =
      shell(bin + " run " + scene + " --set init.seed=1" + slow + " > " + (dir / "a.txt").string() +
            " 2>&1 & a=$!; sleep 0.3; " + bin + " run " + scene + " --set init.seed=2" + slow +
            " > " + (dir / "b.txt").string() + " 2>&1; echo b=$?; wait $a; echo a=$? pid=$a");
  EXPECT_TRUE(has(r, "a=0")) << r.output << slurp(dir / "a.txt");
  EXPECT_TRUE(has(r, "b=1")) << r.output << slurp(dir / "b.txt");
  const std::string pid = r.output.substr(r.output.find("pid=") + 4);
  const std::string refused = slurp(dir / "b.txt");
  EXPECT_NE(refused.find("in use by another rubble: pid " + pid.substr(0, pid.find('\n'))),
            std::string::npos)
      << refused;
  // The winner's run, uninterleaved: the same series as the seed-1 run made alone.
  ASSERT_EQ(rubble("run " + scene + " --set init.seed=1 --quakes 400 --no-frames --out " +
                   (dir / "alone").string())
                .code,
            0);
  EXPECT_EQ(slurp(dir / "run" / "series.csv"), slurp(dir / "alone" / "series.csv"));
  EXPECT_NE(slurp(dir / "run" / "scene.toml").find("seed = 1\n"), std::string::npos);
}

// A write that fails (here: a file-size limit stands in for a full disk) exits 1, the code of
// a failed work, and the checkpoint of the last good period end survives. Without --force the
// estimate refuses the run before it writes anything (exit 2): its checkpoint would not fit.
TEST_F(RunSafety, AFailedWriteExitsOneAndKeepsTheCheckpoint) {
  const fs::path out = dir / "run";
  ASSERT_EQ(rubble("run " + scene + " --quakes 2 --no-frames --out " + out.string()).code, 0);
  const std::string checkpoint = slurp(out / "checkpoint.bin");
  ASSERT_GT(checkpoint.size(), 9000u);
  const std::string limited = "trap '' XFSZ; prlimit --fsize=9000 " +
                              rubble::testing::rubbleBinary() +
                              " run --resume --quakes 4 --checkpoint-seconds 0 --out " + out.string();
  Ran refused = shell(limited);
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_TRUE(has(refused, "past this process's file-size limit")) << refused.output;
  EXPECT_EQ(slurp(out / "checkpoint.bin"), checkpoint);
  Ran r = shell(limited + " --force");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(has(r, "checkpoint.bin")) << r.output;
  EXPECT_TRUE(has(r, "File too large")) << r.output;
  EXPECT_EQ(slurp(out / "checkpoint.bin"), checkpoint);
  Ran resumed = rubble("run --resume --quakes 4 --out " + out.string());
  EXPECT_EQ(resumed.code, 0) << resumed.output;
}

// SIGTERM in the middle of a long period (800 000 steps, several seconds) stops the run
// within a second: there is no period end yet, so no checkpoint, and summary.json says so.
// (The signal is sent once trajectory.bin exists: the run is stepping by then.)
TEST_F(RunSafety, ASignalStopsALongPeriodWithinASecond) {
  const std::string out = (dir / "run").string();
  Ran r = shell(rubble::testing::rubbleBinary() + " run " + scene +
                " --set quake.period=400 --quakes 1 --out " + out + " > /dev/null 2>&1 & pid=$!; " +
                "while [ ! -s " + out + "/trajectory.bin ]; do sleep 0.05; done; sleep 0.5; " +
                "kill -TERM $pid; t0=$(date +%s%N); wait $pid; echo exit=$?; " +
                "echo ms=$(( ($(date +%s%N) - t0) / 1000000 ))");
  ASSERT_TRUE(has(r, "exit=130")) << r.output;
  const long ms = std::stol(r.output.substr(r.output.find("ms=") + 3));
  EXPECT_LT(ms, 1000) << "stopped " << ms << " ms after SIGTERM";
  EXPECT_NE(slurp(fs::path(out) / "summary.json").find("\"status\": \"interrupted\""),
            std::string::npos);
  EXPECT_FALSE(fs::exists(fs::path(out) / "checkpoint.bin"));
  EXPECT_NE(slurp(fs::path(out) / "log.txt").find("no checkpoint"), std::string::npos);
}

// SIGTERM while a pile of 10^6 grains is still being made (a few seconds before its first step;
// once it took as long to stop) ends the run within a second too: nothing is worth keeping yet.
// The signal is sent once the estimate is printed (the handler is in place by then).
TEST_F(RunSafety, ASignalDuringTheSetupOfAHugePileStopsWithinASecond) {
  const std::string huge = (dir / "huge.toml").string();
  std::ofstream(huge) << "name = \"huge\"\n[grains]\nn_large = 200000\nn_small = 800000\n";
  const std::string out = (dir / "run").string();
  Ran r = shell(rubble::testing::rubbleBinary() + " run " + huge + " --quakes 1 --no-frames --out " +
                out + " > " + (dir / "log").string() + " 2>&1 & pid=$!; " +
                "until grep -q 'estimate for' " + (dir / "log").string() +
                "; do sleep 0.01; done; sleep 0.1; " +
                "kill -TERM $pid; t0=$(date +%s%N); wait $pid; echo exit=$?; " +
                "echo ms=$(( ($(date +%s%N) - t0) / 1000000 ))");
  ASSERT_TRUE(has(r, "exit=130")) << r.output << slurp(dir / "log");
  const long ms = std::stol(r.output.substr(r.output.find("ms=") + 3));
  EXPECT_LT(ms, 1000) << "stopped " << ms << " ms after SIGTERM\n" << slurp(dir / "log");
  EXPECT_FALSE(fs::exists(fs::path(out) / "checkpoint.bin"));
}

// SIGTERM in a later period keeps the checkpoint of the last period end, written at the stop
// (with --checkpoint-seconds 1e6 none was written before); summary.json says "interrupted",
// and --resume ends with the series and frames of a run never stopped. The signal is sent once
// trajectory.bin holds the frames of two period ends (680 bytes each for 100 grains).
TEST_F(RunSafety, ASignalKeepsTheLastPeriodEndAndTheSummarySaysInterrupted) {
  const std::string a = (dir / "straight").string(), b = (dir / "stopped").string();
  const std::string sets = " --set quake.period=40 --quakes 8 --checkpoint-seconds 1000000 --out ";
  ASSERT_EQ(rubble("run " + scene + sets + a).code, 0);
  const std::string t = b + "/trajectory.bin";
  Ran r = shell(rubble::testing::rubbleBinary() + " run " + scene + sets + b +
                " > /dev/null 2>&1 & pid=$!; while [ ! -s " + t + " ]; do sleep 0.02; done; " +
                "h=$(stat -c %s " + t + "); while [ $(stat -c %s " + t +
                ") -lt $((h + 1360)) ]; do sleep 0.02; done; kill -TERM $pid; wait $pid; "
                "echo exit=$?");
  ASSERT_TRUE(has(r, "exit=130")) << r.output << "(the run must still be going)";
  const std::string summary = slurp(fs::path(b) / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  ASSERT_TRUE(fs::exists(fs::path(b) / "checkpoint.bin"));
  Ran resumed = rubble("run --resume --quakes 8 --out " + b);
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(slurp(fs::path(b) / "series.csv"), slurp(fs::path(a) / "series.csv"));
  EXPECT_EQ(slurp(fs::path(b) / "trajectory.bin"), slurp(fs::path(a) / "trajectory.bin"));
}

TEST_F(RunSafety, AFailureInPeriodZeroSaysThereIsNoCheckpoint) {
  const std::string out = (dir / "run").string();
  ASSERT_EQ(rubble("run " + scene + " --quakes 1 --out " + out).code, 0);  // an old checkpoint
  Ran r = rubble("run " + scene + " --force --set field.r_ast=0.01 --quakes 1 --out " + out);
  ASSERT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(has(r, "there is no checkpoint")) << r.output;
  EXPECT_FALSE(has(r, "checkpoint.bin holds")) << r.output;
  EXPECT_FALSE(fs::exists(fs::path(out) / "checkpoint.bin"));
  EXPECT_NE(slurp(fs::path(out) / "summary.json").find("\"status\": \"failed\""),
            std::string::npos);
}

TEST_F(RunSafety, ATooSmallRAstIsNamedAsTheCause) {
  Ran r =
      rubble("run " + scene + " --set field.r_ast=0.01 --quakes 1 --out " + (dir / "run").string());
  ASSERT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(has(r, "likely cause: field.r_ast = 0.01")) << r.output;
}

// A scene of 10^7 grains: `check` says what it costs at once (nothing is made); `run` prints
// the same before it starts and refuses it when it does not fit (here a 1 GB address-space
// limit stands in for a small machine), unless --force, which then ends in a message and exit 1,
// not an abort.
TEST_F(RunSafety, TenMillionGrainsAreEstimatedAndRefusedWhereTheyDoNotFit) {
  const std::string huge = (dir / "huge.toml").string();
  std::ofstream(huge) << "name = \"huge\"\n[grains]\nn_large = 2000000\nn_small = 8000000\n";
  const auto began = std::chrono::steady_clock::now();
  Ran r = rubble("check " + huge);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(has(r, "memory  ~6.1 GB")) << r.output;
  EXPECT_TRUE(has(r, "at 60 MB per frame")) << r.output;
  EXPECT_TRUE(has(r, "days on one core")) << r.output;
  EXPECT_LT(seconds, 30.0);
  const std::string limited = "prlimit --as=1000000000 " + rubble::testing::rubbleBinary();
  const std::string out = (dir / "run").string();
  r = shell(limited + " check " + huge);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(has(r, "is available (ulimit -v)")) << r.output;
  r = shell(limited + " run " + huge + " --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, "memory  ~6.1 GB")) << r.output;  // printed before the refusal
  EXPECT_TRUE(has(r, "refusing to run: this run does not fit this machine: it needs ~6.1 GB"))
      << r.output;
  EXPECT_FALSE(fs::exists(fs::path(out)));
  r = shell(limited + " run " + huge + " --force --out " + out);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(has(r, "out of memory")) << r.output;
}

// The memory estimate against a measured run: the peak resident size of a 200 000-grain run
// (the child's, from getrusage) within 30 % of estimateRun's.
TEST_F(RunSafety, TheMemoryEstimateHoldsForAMeasuredRun) {
  const std::string big = (dir / "big.toml").string();
  std::ofstream(big) << "name = \"big\"\n[grains]\nn_large = 40000\nn_small = 160000\n"
                        "[quake]\nperiod = 0.02\nduration = 0.002\n";
  Ran r = rubble("run " + big + " --quakes 1 --no-frames --out " + (dir / "run").string());
  ASSERT_EQ(r.code, 0) << r.output;
  struct rusage children {};
  ASSERT_EQ(getrusage(RUSAGE_CHILDREN, &children), 0);
  const double measured = 1024.0 * static_cast<double>(children.ru_maxrss);
  const std::string line = r.output.substr(r.output.find("memory  ~") + 9);
  const double estimated = std::stod(line) * (line.find("GB") < line.find('\n') ? 1e9 : 1e6);
  EXPECT_GT(estimated, 0.7 * measured) << estimated << " estimated, " << measured << " measured";
  EXPECT_LT(estimated, 1.3 * measured) << estimated << " estimated, " << measured << " measured";
}

TEST_F(RunSafety, AHugeBadValueIsNotEchoedWhole) {
  const std::string value(100000, '7');
  Ran r = rubble("run " + scene + " --set contact.mu=" + value + " --out " + (dir / "x").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_LT(r.output.size(), 1000u) << r.output.size() << " bytes of message";
  EXPECT_TRUE(has(r, "contact.mu")) << r.output.substr(0, 300);
  const std::string file = (dir / "big.toml").string();
  std::ofstream(file) << "[contact]\nmu = \"" << std::string(100000, 'q') << "\"\n";
  r = rubble("check " + file);
  EXPECT_EQ(r.code, 2);
  EXPECT_LT(r.output.size(), 1000u) << r.output.size() << " bytes of message";
  EXPECT_TRUE(has(r, "contact.mu")) << r.output.substr(0, 300);
}

}  // namespace
