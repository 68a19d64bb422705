#pragma once
// Shared fixture of the snap and movie command tests: a tiny run made once per suite.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace rubble::app::testing {

struct Ran {
  int code;
  std::string output;  // stdout and stderr
};

inline Ran rubble(const std::string& args) {
  const std::string cmd = std::string(RUBBLE_BINARY_DIR) + "/rubble " + args + " 2>&1";
  Ran r{0, ""};
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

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
