// rubble export: every recorded frame of a quake range, in the asked format; bad input refused.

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

class ExportCommand : public rubble::testing::CliTest {};

TEST_F(ExportCommand, WritesEveryRecordedFrame) {
  const fs::path out = dir / "run";
  ASSERT_EQ(rubble("run " + scene + " --quakes 3 --out " + out.string()).code, 0);
  Ran xyz = rubble("export " + out.string() + " --out " + (dir / "run.xyz").string());
  ASSERT_EQ(xyz.code, 0) << xyz.output;
  const std::string text = slurp(dir / "run.xyz");
  // 4 period-end frames (quakes 0..3) of 100 grains: 4 × (2 + 100) lines.
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 4 * 102);
  Ran dump =
      rubble("export " + out.string() + " --from 1 --to 2 --out " + (dir / "run.dump").string());
  ASSERT_EQ(dump.code, 0) << dump.output;
  const std::string d = slurp(dir / "run.dump");
  std::size_t frames = 0;
  for (std::size_t at = d.find("ITEM: TIMESTEP"); at != std::string::npos;
       at = d.find("ITEM: TIMESTEP", at + 1))
    ++frames;
  EXPECT_EQ(frames, 2u);
  Ran bad = rubble("export " + out.string() + " --out " + (dir / "run.txt").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_FALSE(fs::exists(dir / "run.txt"));
}

}  // namespace
