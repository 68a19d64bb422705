// Trajectory files: round trip within the stated quantisation, the stated size per frame, a
// readable prefix after a kill (torn or damaged tail), errors for damage elsewhere, and resume
// cutting the file back to a clock.

#include "sim/io/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace rubble::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kTurn = 2.0 * M_PI;

class Trajectory : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("rubble_trajectory_test_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    path = (dir / "trajectory.bin").string();
  }
  void TearDown() override { fs::remove_all(dir); }

  TrajectoryHeader header(std::size_t n) const {
    TrajectoryHeader h;
    h.pile.scene = "test";
    h.pile.backend = "soft";
    h.plan.everySeconds = 0.05;
    h.plan.quakes = {1, 3};
    h.pile.rAst = 7.5;
    h.stepsPerPeriod = 25000;
    std::mt19937_64 bits(3);
    for (std::size_t i = 0; i < n; ++i) {
      h.pile.large.push_back(i % 5 == 0);
      h.pile.radius.push_back(h.pile.large.back() ? 1.0 + 0.01 * static_cast<double>(i % 7)
                                                  : 0.5 - 0.01 * static_cast<double>(i % 9));
    }
    return h;
  }

  // A frame with grains spread over ±30 m and angles well outside [0, 2π).
  Snapshot frame(const TrajectoryHeader& h, std::int64_t quake, std::int64_t step,
                 bool contacts = false) const {
    Snapshot s;
    s.quake = quake;
    s.stepInPeriod = step;
    s.periodEnd = step == h.stepsPerPeriod;
    s.time = 12.5 * static_cast<double>(quake) + 5e-4 * static_cast<double>(step);
    s.bigPsi = 0.01 * static_cast<double>(quake);
    std::mt19937_64 bits(static_cast<std::uint64_t>(quake * 100000 + step));
    std::uniform_real_distribution<double> pos(-30.0, 30.0), ang(-40.0, 40.0);
    for (std::size_t i = 0; i < h.size(); ++i) {
      s.x.push_back(pos(bits));
      s.y.push_back(0.5 * pos(bits) + 3.0);
      s.angle.push_back(ang(bits));
    }
    s.hasContacts = contacts;
    if (contacts)
      for (std::uint32_t i = 0; i + 1 < h.size(); i += 3)
        s.contacts.push_back({i, i + 1, 0.25 * i});
    return s;
  }

  fs::path dir;
  std::string path;
};

TEST_F(Trajectory, RoundTripWithinTheQuantisation) {
  const TrajectoryHeader h = header(200);
  std::vector<Snapshot> written = {frame(h, 0, 25000), frame(h, 1, 400, true), frame(h, 1, 25000)};
  {
    auto w = TrajectoryWriter::create(path, h);
    ASSERT_TRUE(w) << w.error().message;
    for (const auto& s : written) ASSERT_TRUE(w->append(s));
    EXPECT_EQ(w->frames(), 3);
  }
  auto r = TrajectoryReader::open(path);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->header().pile.scene, "test");
  EXPECT_EQ(r->header().pile.backend, "soft");
  EXPECT_EQ(r->header().plan, h.plan);
  EXPECT_EQ(r->header().stepsPerPeriod, 25000);
  EXPECT_EQ(r->header().pile.large, h.pile.large);
  EXPECT_EQ(r->header().pile.rAst, 7.5);
  for (std::size_t i = 0; i < h.size(); ++i)
    EXPECT_EQ(r->header().pile.radius[i],
              static_cast<double>(static_cast<float>(h.pile.radius[i])));
  ASSERT_EQ(r->frames().size(), 3u);
  EXPECT_EQ(r->droppedTail(), 0u);
  for (std::size_t k = 0; k < written.size(); ++k) {
    const Snapshot& in = written[k];
    auto out = r->read(k);
    ASSERT_TRUE(out) << out.error().message;
    EXPECT_EQ(out->quake, in.quake);
    EXPECT_EQ(out->stepInPeriod, in.stepInPeriod);
    EXPECT_EQ(out->periodEnd, in.periodEnd);
    EXPECT_EQ(out->time, in.time);
    EXPECT_EQ(out->bigPsi, in.bigPsi);
    // Positions on a 16-bit grid over the frame's bounding square: error <= span / 65535 / 2.
    const double span = 60.0;
    for (std::size_t i = 0; i < h.size(); ++i) {
      EXPECT_NEAR(out->x[i], in.x[i], 0.5 * span / 65535.0 + 1e-12);
      EXPECT_NEAR(out->y[i], in.y[i], 0.5 * span / 65535.0 + 1e-12);
      // Angles to 1/65536 of a turn, modulo a turn.
      const double d = std::remainder(out->angle[i] - in.angle[i], kTurn);
      EXPECT_LE(std::abs(d), 0.5 * kTurn / 65536.0 + 1e-12);
      EXPECT_GE(out->angle[i], 0.0);
      EXPECT_LT(out->angle[i], kTurn);
    }
    EXPECT_EQ(out->hasContacts, in.hasContacts);
    ASSERT_EQ(out->contacts.size(), in.contacts.size());
    for (std::size_t c = 0; c < in.contacts.size(); ++c) {
      EXPECT_EQ(out->contacts[c].i, in.contacts[c].i);
      EXPECT_EQ(out->contacts[c].j, in.contacts[c].j);
      EXPECT_FLOAT_EQ(static_cast<float>(out->contacts[c].fn),
                      static_cast<float>(in.contacts[c].fn));
    }
  }
  EXPECT_EQ(r->findPeriodEnd(1), 2);
  EXPECT_EQ(r->findPeriodEnd(5), -1);
  // Each frame's square holds its centres: the record head's bounds need no decoding.
  for (std::size_t k = 0; k < written.size(); ++k) {
    double extent = 0.0;
    for (std::size_t i = 0; i < h.size(); ++i)
      extent = std::max({extent, std::abs(written[k].x[i]), std::abs(written[k].y[i])});
    EXPECT_GE(r->frames()[k].extent(), extent - 1e-9);
    EXPECT_LE(r->frames()[k].extent(), extent + r->frames()[k].side);
  }
}

TEST_F(Trajectory, FramesTakeTheStatedBytes) {
  EXPECT_EQ(trajectoryFrameBytes(1000, 0), 6080u);  // the figure docs/FORMATS.md states
  const TrajectoryHeader h = header(1000);
  auto w = TrajectoryWriter::create(path, h);
  ASSERT_TRUE(w);
  const auto start = fs::file_size(path);
  ASSERT_TRUE(w->append(frame(h, 0, 25000)));
  EXPECT_EQ(fs::file_size(path) - start, 6080u);
  const Snapshot withContacts = frame(h, 1, 25000, true);
  ASSERT_TRUE(w->append(withContacts));
  EXPECT_EQ(fs::file_size(path) - start, 6080u + 6080u + 12u * withContacts.contacts.size());
}

TEST_F(Trajectory, AKilledWriterLeavesAReadablePrefix) {
  const TrajectoryHeader h = header(50);
  {
    auto w = TrajectoryWriter::create(path, h);
    ASSERT_TRUE(w);
    for (int q = 0; q < 5; ++q) ASSERT_TRUE(w->append(frame(h, q, 25000)));
  }
  const auto full = fs::file_size(path);
  const auto record = trajectoryFrameBytes(50, 0);
  // Cut inside the last record's head, payload and checksum, and one byte short.
  for (std::uintmax_t cut :
       {record - 4, record - 80, record / 2, std::uintmax_t{9}, std::uintmax_t{1}}) {
    fs::resize_file(path, full - cut);
    auto r = TrajectoryReader::open(path);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->frames().size(), 4u) << "cut " << cut;
    EXPECT_EQ(r->droppedTail(), record - cut);
    EXPECT_TRUE(r->read(3)) << "cut " << cut;
    // Restore the full file for the next cut.
    auto w = TrajectoryWriter::resume(path, 3, 25000);
    ASSERT_TRUE(w) << w.error().message;
    ASSERT_TRUE(w->append(frame(h, 4, 25000)));
  }
  EXPECT_EQ(fs::file_size(path), full);
}

void flipByte(const std::string& path, std::uintmax_t at) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(at));
  char c = 0;
  f.get(c);
  f.seekp(static_cast<std::streamoff>(at));
  f.put(static_cast<char>(c ^ 0x5a));
}

TEST_F(Trajectory, ADamagedLastFrameIsDroppedAndADamagedMiddleFrameIsAnError) {
  const TrajectoryHeader h = header(50);
  {
    auto w = TrajectoryWriter::create(path, h);
    for (int q = 0; q < 5; ++q) ASSERT_TRUE(w->append(frame(h, q, 25000)));
  }
  auto before = TrajectoryReader::open(path);
  ASSERT_TRUE(before);
  const FrameInfo last = before->frames()[4], middle = before->frames()[2];
  flipByte(path, last.offset + 100);
  auto r = TrajectoryReader::open(path);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->frames().size(), 4u);
  flipByte(path, middle.offset + 100);
  auto r2 = TrajectoryReader::open(path);
  ASSERT_TRUE(r2);
  EXPECT_TRUE(r2->read(1));
  auto bad = r2->read(2);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("frame 2 (quake 2"), std::string::npos) << bad.error().message;
  EXPECT_NE(bad.error().message.find("damaged"), std::string::npos);
  EXPECT_FALSE(TrajectoryWriter::resume(path, 4, 25000));  // cannot continue past damage
}

// Records whose checksums hold but whose clock no run writes (found by tests/fuzz: a quake of
// -3.5e18 overflowed the absolute step, quake * steps per period + step) end the readable frames.
TEST_F(Trajectory, AClockNoRunWritesEndsTheReadableFrames) {
  const TrajectoryHeader h = header(10);
  for (auto [quake, step] : {std::pair<std::int64_t, std::int64_t>{-3458764513820540927, 25000},
                             {-1, 25000},
                             {2, 25001},
                             {std::int64_t{1} << 50, 25000}}) {
    {
      auto w = TrajectoryWriter::create(path, h);
      ASSERT_TRUE(w);
      ASSERT_TRUE(w->append(frame(h, 0, 25000)));
      Snapshot bad = frame(h, 1, 25000);
      bad.quake = quake;
      bad.stepInPeriod = step;
      ASSERT_TRUE(w->append(bad));
      ASSERT_TRUE(w->append(frame(h, 2, 25000)));
    }
    auto r = TrajectoryReader::open(path);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->frames().size(), 1u) << quake << " " << step;
  }
}

TEST_F(Trajectory, ADamagedHeaderOrAForeignFileIsAnError) {
  const TrajectoryHeader h = header(20);
  ASSERT_TRUE(TrajectoryWriter::create(path, h));
  flipByte(path, 40);
  auto r = TrajectoryReader::open(path);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("damaged header"), std::string::npos) << r.error().message;
  std::ofstream(path) << "quake,time\n0,12.5\n";
  auto foreign = TrajectoryReader::open(path);
  ASSERT_FALSE(foreign);
  EXPECT_NE(foreign.error().message.find("not a rubble trajectory"), std::string::npos);
  EXPECT_FALSE(TrajectoryReader::open((dir / "missing.bin").string()));
}

TEST_F(Trajectory, ResumeCutsBackToTheClockAndAppendsAfterIt) {
  const TrajectoryHeader h = header(30);
  {
    auto w = TrajectoryWriter::create(path, h);
    for (auto [q, step] :
         {std::pair{0, 25000}, {1, 100}, {1, 200}, {1, 25000}, {2, 300}, {2, 25000}})
      ASSERT_TRUE(w->append(frame(h, q, step)));
  }
  auto w = TrajectoryWriter::resume(path, 1, 25000);
  ASSERT_TRUE(w) << w.error().message;
  EXPECT_EQ(w->frames(), 4);
  EXPECT_EQ(w->header().plan, h.plan);
  ASSERT_TRUE(w->append(frame(h, 2, 25000)));
  auto r = TrajectoryReader::open(path);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->frames().size(), 5u);
  EXPECT_EQ(r->frames()[3].quake, 1);
  EXPECT_EQ(r->frames()[4].quake, 2);
  EXPECT_EQ(r->frames()[4].stepInPeriod, 25000);
  EXPECT_EQ(r->droppedTail(), 0u);
  // Resuming at the very start keeps nothing but the header.
  auto again = TrajectoryWriter::resume(path, 0, 0);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->frames(), 0);
  EXPECT_EQ(fs::file_size(path), TrajectoryReader::open(path)->headerBytes());
}

TEST_F(Trajectory, AFrameOfTheWrongSizeIsRefused) {
  const TrajectoryHeader h = header(30);
  auto w = TrajectoryWriter::create(path, h);
  ASSERT_TRUE(w);
  Snapshot s = frame(header(31), 0, 25000);
  auto st = w->append(s);
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message.find("31 grains"), std::string::npos);
  Snapshot nan = frame(h, 0, 25000);
  nan.x[4] = std::nan("");
  EXPECT_FALSE(w->append(nan));
}

}  // namespace
}  // namespace rubble::sim
