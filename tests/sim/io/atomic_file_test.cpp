#include "sim/io/atomic_file.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>
#include <filesystem>

namespace rubble::sim {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFile, WritesAndReplaces) {
  const fs::path dir = fs::temp_directory_path() / ("rubble_atomic_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "f.txt").string();
  ASSERT_TRUE(writeFileAtomic(path, "one"));
  ASSERT_TRUE(writeFileAtomic(path, "two"));
  EXPECT_EQ(*readFile(path), "two");
  EXPECT_FALSE(fs::exists(sim::temporaryPathFor(path)));
  fs::remove_all(dir);
}

TEST(AtomicFile, RefusesToReplaceANonRegularFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("rubble_atomic_fifo_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string fifo = (dir / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Status s = writeFileAtomic(fifo, "x");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("not a regular file"), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fifo));  // still a FIFO
  const Status d = writeFileAtomic(dir.string(), "x");
  EXPECT_FALSE(d);
  EXPECT_TRUE(fs::is_directory(dir));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rubble::sim
