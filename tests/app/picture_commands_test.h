#pragma once
// Shared fixture of the snap and movie command tests: a tiny run made once per suite (through
// the CLI runner of cli_runner.h).

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "cli_runner.h"

namespace rubble::app::testing {

using rubble::testing::Ran;
using rubble::testing::rubble;

/// A 100-grain run of 3 quakes with slow-motion frames through quake 1 and contacts.
class PictureRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = std::filesystem::temp_directory_path() /
          ("rubble_picture_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string scene = (dir / "tiny.toml").string();
    std::ofstream(scene) << "name = \"tiny\"\n[grains]\nn_large = 20\nn_small = 80\n"
                            "[quake]\nperiod = 2.0\nduration = 0.2\n";
    run = (dir / "run").string();
    const Ran r = rubble("run " + scene + " --quakes 3 --out " + run +
                         " --frames-quakes 1 --frames-every 0.25s --frames-contacts");
    ASSERT_EQ(r.code, 0) << r.output;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir); }
  static std::filesystem::path dir;
  static std::string run;
};

inline std::filesystem::path PictureRun::dir;
inline std::string PictureRun::run;

}  // namespace rubble::app::testing
