// rubble shell: scripts on stdin, errors counted in the exit code, and `set` keeping the state.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using rubble::testing::Ran;
using rubble::testing::rubble;
using rubble::testing::slurp;

class ShellCommand : public rubble::testing::CliTest {};

TEST_F(ShellCommand, RunsAScriptAndReportsErrors) {
  const fs::path script = dir / "script.txt";
  std::ofstream(script) << "load " << scene << "\nrun 2\nset contact.mu=0.2\nrun 1\nstatus\n"
                        << "plot " << (dir / "shell.png").string() << "\n"
#if RUBBLE_TEST_HAVE_RENDER
                        << "snap " << (dir / "pile.png").string() << " marks\n"
#endif
      ;
  Ran ok = rubble("shell < " + script.string());
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("quake 2"), std::string::npos) << ok.output;
  EXPECT_TRUE(fs::exists(dir / "shell.png"));
#if RUBBLE_TEST_HAVE_RENDER
  EXPECT_TRUE(fs::exists(dir / "pile.png")) << ok.output;
#endif
  std::ofstream(script) << "load " << scene << "\nset contact.mu=-1\nrun many\n";
  Ran bad = rubble("shell < " + script.string());
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.output.find("contact.mu"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("non-negative count"), std::string::npos) << bad.output;
}

// The state hash after `steps` steps of a script, read from the shell's `hash` line.
std::string hashAfter(const fs::path& dir, const std::string& commands) {
  const fs::path script = dir / "hash.txt";
  std::ofstream(script) << commands << "hash\n";
  const Ran r = rubble("shell < " + script.string());
  EXPECT_EQ(r.code, 0) << r.output;
  const auto at = r.output.rfind('\n', r.output.size() - 2);
  return r.output.substr(at == std::string::npos ? 0 : at + 1);
}

// `set` goes through World::save/fromState: a change to the value it has keeps every bit of the
// pile, clock and contact history (before that, the history restarted), a real change does not.
TEST_F(ShellCommand, SetKeepsThePileAndItsContactHistory) {
  const std::string load = "load " + scene + "\n";
  const std::string straight = hashAfter(dir, load + "step 3000\n");
  EXPECT_EQ(hashAfter(dir, load + "step 1234\nset contact.mu=0.8\nstep 1766\n"), straight);
  EXPECT_EQ(hashAfter(dir, load + "step 1234\nset grains.inertia_scale=1\nstep 1766\n"), straight);
  EXPECT_NE(hashAfter(dir, load + "step 1234\nset contact.mu=0.2\nstep 1766\n"), straight);
}

TEST_F(ShellCommand, SetRefusesWhatTheRunningPileHasFixed) {
  const fs::path script = dir / "refuse.txt";
  std::ofstream(script) << "load " << scene << "\nstep 100\nset grains.n_large=30\n"
                        << "set dt=0.0004\nrun 1\nset dt=0.0004\nstatus\n";
  const Ran r = rubble("shell < " + script.string());
  EXPECT_EQ(r.code, 1) << r.output;  // the two refusals
  EXPECT_NE(r.output.find("changes the grains"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("at a period end"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("step 5000/5000"), std::string::npos) << r.output;  // 2 s at 4e-4 s
}

TEST_F(ShellCommand, SavesARunThatResumesAndAStateCheckpoint) {
  // save DIR only at a period end; the directory then continues under rubble run --resume to the
  // same series as an uninterrupted run of the same scene.
  const fs::path script = dir / "save.txt";
  const std::string saved = (dir / "saved").string(), cp = (dir / "now.bin").string();
  std::ofstream(script) << "load " << scene << "\nstep 10\nsave " << saved << "\ncheckpoint " << cp
                        << "\nrun 2\nsave " << saved << "\nsave " << saved << "\n";
  Ran r = rubble("shell < " + script.string());
  EXPECT_EQ(r.code, 1) << r.output;  // the first and the last save are refused
  EXPECT_NE(r.output.find("run to one first"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("already holds a run"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(cp));
  ASSERT_TRUE(fs::exists(fs::path(saved) / "checkpoint.bin")) << r.output;
  Ran resumed = rubble("run --resume --out " + saved + " --quakes 3");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  const std::string plain = (dir / "plain").string();
  ASSERT_EQ(rubble("run " + scene + " --quakes 3 --out " + plain).code, 0);
  // The shell's step 10 changed nothing the run reaches differently: same rows, same bits.
  EXPECT_EQ(slurp(fs::path(saved) / "series.csv"), slurp(fs::path(plain) / "series.csv"));
}

TEST_F(ShellCommand, SwitchesBackendAndRecordsAMovie) {
  const fs::path script = dir / "record.txt";
  const std::string movie = (dir / "m.mp4").string();
  std::ofstream(script) << "load " << scene << "\nrun 1\n"
#if RUBBLE_TEST_HAVE_RENDER
                        << "record start " << movie << " 5\nrun 2\nrecord stop\n"
#endif
#if RUBBLE_TEST_HAVE_BOX2D
                        << "backend box2d\nrun 1\nstatus\n"
#endif
                        << "backend nosuch\nrecord stop\n";
  Ran r = rubble("shell < " + script.string());
  EXPECT_EQ(r.code, 1) << r.output;  // the unknown backend and the second stop
  EXPECT_NE(r.output.find("not recording"), std::string::npos) << r.output;
#if RUBBLE_TEST_HAVE_RENDER
  EXPECT_NE(r.output.find("wrote " + movie + " (3 frames)"), std::string::npos) << r.output;
  EXPECT_GT(fs::file_size(movie), 1000u);
#endif
#if RUBBLE_TEST_HAVE_BOX2D
  EXPECT_NE(r.output.find("(box2d)"), std::string::npos) << r.output;
#endif
}

}  // namespace
