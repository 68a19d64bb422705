#include "sim/io/export_formats.h"

#include <gtest/gtest.h>

#include <sstream>

namespace rubble::sim {
namespace {

struct Pile {
  PileModel model;
  Snapshot frame;
};

Pile twoGrains() {
  Pile p;
  p.frame.time = 25.0;
  p.frame.quake = 2;
  p.frame.bigPsi = 0.25;
  p.model.radius = {1.0, 0.5};
  p.model.large = {1, 0};
  p.frame.x = {3.25, -10.5};
  p.frame.y = {-4.0, 0.125};
  p.frame.angle = {0.5, 6.0};
  return p;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(ExportFormats, ExtendedXyzHasCountHeaderAndOneLinePerGrain) {
  const auto l = lines(toExtendedXyz(twoGrains().model, twoGrains().frame, 50000));
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0], "2");
  EXPECT_NE(l[1].find("Properties=species:S:1:pos:R:3:radius:R:1:size_class:I:1:angle:R:1"),
            std::string::npos);
  EXPECT_NE(l[1].find("Step=50000"), std::string::npos);
  EXPECT_NE(l[1].find("Time=25"), std::string::npos);
  EXPECT_NE(l[1].find("Quake=2"), std::string::npos);
  // The box holds every grain: half side ceil(max(|x|,|y|) + R) = ceil(10.5 + 0.5) = 11.
  EXPECT_NE(l[1].find("Lattice=\"22 0 0 0 22 0 0 0 1\""), std::string::npos) << l[1];
  std::istringstream g(l[3]);
  std::string species;
  double x, y, z, r, a;
  int sizeClass;
  g >> species >> x >> y >> z >> r >> sizeClass >> a;
  EXPECT_EQ(species, "H");  // small: an element symbol ASE accepts, type 1 as in the dump
  EXPECT_EQ(sizeClass, 1);
  EXPECT_DOUBLE_EQ(x, -10.5);
  EXPECT_DOUBLE_EQ(y, 0.125);
  EXPECT_EQ(z, 0.0);
  EXPECT_DOUBLE_EQ(r, 0.5);
  EXPECT_DOUBLE_EQ(a, 6.0);
  EXPECT_EQ(l[2].substr(0, 3), "He ");  // large
}

// The step is the clock's: t = step × dt. Quake 2's period end at 25000 steps per period is
// t = 3 T, step 75000; 100 steps into quake 3's period is 75100.
TEST(ExportFormats, AbsoluteStepCountsFromTimeZero) {
  Snapshot s = twoGrains().frame;
  s.stepInPeriod = 25000;
  EXPECT_EQ(absoluteStep(s, 25000), 75000);
  s.quake = 3;
  s.stepInPeriod = 100;
  EXPECT_EQ(absoluteStep(s, 25000), 75100);
}

TEST(ExportFormats, LammpsDumpHasItemsAndTypedAtoms) {
  const auto l = lines(toLammpsDump(twoGrains().model, twoGrains().frame, 12345));
  ASSERT_EQ(l.size(), 11u);
  EXPECT_EQ(l[0], "ITEM: TIMESTEP");
  EXPECT_EQ(l[1], "12345");
  EXPECT_EQ(l[3], "2");
  EXPECT_EQ(l[5], "-11 11");
  EXPECT_EQ(l[8], "ITEM: ATOMS id type x y z radius angle");
  std::istringstream g(l[9]);
  int id, type;
  double x, y;
  g >> id >> type >> x >> y;
  EXPECT_EQ(id, 1);
  EXPECT_EQ(type, 2);  // large
  EXPECT_DOUBLE_EQ(x, 3.25);
  EXPECT_DOUBLE_EQ(y, -4.0);
}

}  // namespace
}  // namespace rubble::sim
