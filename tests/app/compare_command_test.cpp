// `rubble compare` end to end through the real binary: files, rows, errors, resume.

#include <gtest/gtest.h>

#include "cli_runner.h"

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/backend.h"

namespace {

namespace fs = std::filesystem;
using rubble::testing::Ran;
using rubble::testing::rubble;
using rubble::testing::slurp;

long lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

class CompareCommand : public rubble::testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    box2d = rubble::sim::findBackend("box2d")->create != nullptr;
  }
  bool box2d = false;
};

TEST_F(CompareCommand, RunsEveryBackendAndSeedAndWritesTheTables) {
  const std::string backends = box2d ? "soft,box2d" : "soft";
  const long nb = box2d ? 2 : 1;
  const fs::path out = dir / "cmp";
  Ran r = rubble("compare " + scene + " --backends " + backends + " --seeds 2 --quakes 2 --out " +
                 out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"compare.md", "compare.json", "psi.csv", "psi_stats.csv", "psi.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  for (const char* run : {"soft-seed1", "soft-seed2"})
    EXPECT_TRUE(fs::exists(out / "runs" / run / "series.csv")) << run;
  if (box2d) {
    EXPECT_TRUE(fs::exists(out / "runs/box2d-seed2/series.csv"));
    EXPECT_NE(slurp(out / "runs/box2d-seed1/scene.toml").find("backend = \"box2d\""),
              std::string::npos);
  }
  EXPECT_NE(slurp(out / "runs/soft-seed2/scene.toml").find("seed = 2"), std::string::npos);
  // Rows 0..2 of every backend × seed, plus the header.
  EXPECT_EQ(lines(slurp(out / "psi.csv")), 1 + nb * 2 * 3);
  EXPECT_EQ(lines(slurp(out / "psi_stats.csv")), 1 + 3);
  const std::string md = slurp(out / "compare.md");
  EXPECT_NE(md.find("| Ψ at quake 2 |"), std::string::npos) << md;
  EXPECT_NE(r.output.find("| quantity | soft |"), std::string::npos) << r.output;
}

TEST_F(CompareCommand, RefusesToOverwriteAndResumesToMoreQuakes) {
  const fs::path out = dir / "cmp";
  const std::string base = "compare " + scene + " --backends soft --seeds 1 --out " + out.string();
  ASSERT_EQ(rubble(base + " --quakes 1").code, 0);
  Ran again = rubble(base + " --quakes 1");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.output.find("already holds a comparison"), std::string::npos) << again.output;
  Ran more = rubble(base + " --quakes 3 --resume");
  ASSERT_EQ(more.code, 0) << more.output;
  EXPECT_EQ(lines(slurp(out / "psi.csv")), 1 + 4);
}

TEST_F(CompareCommand, BadBackendListsAreUsageErrors) {
  Ran unknown =
      rubble("compare " + scene + " --backends soft,nope --quakes 1 --out " + (dir / "a").string());
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.output.find("unknown backend 'nope' (known: soft, box2d)"), std::string::npos)
      << unknown.output;
  Ran twice =
      rubble("compare " + scene + " --backends soft,soft --quakes 1 --out " + (dir / "b").string());
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.output.find("listed twice"), std::string::npos) << twice.output;
  EXPECT_FALSE(fs::exists(dir / "a" / "runs"));
}

#if !RUBBLE_TEST_HAVE_BOX2D
TEST_F(CompareCommand, Box2dNotBuiltIsAClearError) {
  ASSERT_FALSE(box2d);
  Ran r = rubble("compare " + scene + " --quakes 1 --out " + (dir / "c").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("backend 'box2d' is not available"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("libbox2d-dev"), std::string::npos) << r.output;
}
#endif

bool hasText(const Ran& r, const std::string& what) {
  return r.output.find(what) != std::string::npos;
}

// compare --resume --set used to ignore the --set (the runs resume their own physics) and yet
// record it in compare.md.
TEST_F(CompareCommand, CompareResumeRefusesASetThatWouldChangeTheRuns) {
  const std::string out = (dir / "cmp").string();
  const std::string base = "compare " + scene + " --backends soft --seeds 1 --out " + out;
  ASSERT_EQ(rubble(base + " --quakes 1").code, 0);
  const std::string md = slurp(fs::path(out) / "compare.md");
  Ran r = rubble(base + " --quakes 2 --resume --set contact.mu=0.5");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(hasText(r, "contact.mu = 0.8 in that run, 0.5 in this command")) << r.output;
  EXPECT_EQ(slurp(fs::path(out) / "compare.md"), md);
  r = rubble(base + " --quakes 2 --resume");  // the same physics, more quakes: fine
  EXPECT_EQ(r.code, 0) << r.output;
}

}  // namespace
