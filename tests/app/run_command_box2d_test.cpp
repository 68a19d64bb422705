// `rubble run --backend box2d` gives the same run directory as the soft backend, or a
// clear error when rubble was built without Box2D.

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

#include "sim/analysis/series.h"
#include "sim/backend.h"
#include "sim/io/series_csv.h"

namespace {

namespace fs = std::filesystem;
using rubble::testing::Ran;
using rubble::testing::rubble;
using rubble::testing::slurp;

class RunBox2d : public rubble::testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    built = rubble::sim::findBackend("box2d")->create != nullptr;
  }
  bool built = false;
};

#if RUBBLE_TEST_HAVE_BOX2D
TEST_F(RunBox2d, WritesTheSameRunDirectoryAsSoftAndResumes) {
  ASSERT_TRUE(built);
  const fs::path out = dir / "run";
  Ran r = rubble("run " + scene + " --backend box2d --quakes 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"scene.toml", "series.csv", "summary.json", "checkpoint.bin", "log.txt"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"backend\": \"box2d\""), std::string::npos) << summary;
  // box2d.dt = 1/120 s: 240 steps per 2 s period.
  EXPECT_NE(summary.find("\"steps_per_period\": 240"), std::string::npos) << summary;
  const std::string series = slurp(out / "series.csv");
  EXPECT_EQ(std::count(series.begin(), series.end(), '\n'), 1 + 3);
  EXPECT_EQ(series.substr(0, series.find('\n') + 1), rubble::sim::seriesHeader());  // same columns
  Ran more = rubble("run --resume --out " + out.string() + " --quakes 3");
  ASSERT_EQ(more.code, 0) << more.output;
  const std::string longer = slurp(out / "series.csv");
  EXPECT_EQ(std::count(longer.begin(), longer.end(), '\n'), 1 + 4);
  EXPECT_EQ(longer.substr(0, series.size()), series);  // the first rows are kept as they were
}

#else
TEST_F(RunBox2d, NotBuiltSaysHowToGetIt) {
  ASSERT_FALSE(built);
  Ran r = rubble("run " + scene + " --backend box2d --quakes 1 --out " + (dir / "x").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("backend 'box2d' is not available"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("-DRUBBLE_WITH_BOX2D=ON"), std::string::npos) << r.output;
}
#endif

}  // namespace
