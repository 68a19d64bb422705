#pragma once
// Running the real `rubble` binary from tests: exit code and output, file contents, and a fixture
// with a fresh temporary directory holding a small, quick scene.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rubble::testing {

namespace fs = std::filesystem;

/// What one invocation did.
struct Ran {
  int code;
  std::string output;  ///< stdout and stderr
};

/// The binary under test: build/rubble, or $RUBBLE_UNDER_TEST (to show that a test fails on an
/// older build: RUBBLE_UNDER_TEST=/path/to/old/rubble ctest -R ...).
inline std::string rubbleBinary() {
  const char* other = std::getenv("RUBBLE_UNDER_TEST");
  return other && *other ? other : std::string(RUBBLE_BINARY_DIR) + "/rubble";
}

/// Runs a shell command line; its stdout and stderr together.
inline Ran shell(const std::string& line) {
  const std::string cmd = "{ " + line + "\n} 2>&1";
  Ran r{0, ""};
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// Runs `build/rubble ARGS` through the shell (so ARGS may redirect stdin).
inline Ran rubble(const std::string& args) { return shell(rubbleBinary() + " " + args); }

/// Runs it with `dir` as the working directory.
inline Ran rubbleIn(const std::string& dir, const std::string& args) {
  return shell("cd '" + dir + "' && " + rubbleBinary() + " " + args);
}

/// Runs it as an unprivileged user: as root (CI), dropped to nobody (uid 65534) by util-linux's
/// setpriv; otherwise as the user running the tests, who is unprivileged already. Permission
/// tests are meaningless as root, who reads every directory.
inline Ran rubbleUnprivileged(const std::string& args) {
  const std::string drop =
      ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups -- " : "";
  return shell(drop + rubbleBinary() + " " + args);
}

/// A whole file as a string ("" if missing).
inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A fresh directory per test, with `scene`: 100 grains, 2 s periods (a few ms per quake).
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rubble_cli_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    scene = (dir / "small.toml").string();
    std::ofstream(scene) << "name = \"small\"\n[grains]\nn_large = 20\nn_small = 80\n"
                            "[quake]\nperiod = 2.0\nduration = 0.2\n";
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
  std::string scene;
};

}  // namespace rubble::testing
