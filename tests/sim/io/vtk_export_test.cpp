#include "sim/io/vtk_export.h"

#include <gtest/gtest.h>

namespace rubble::sim {
namespace {

PileModel model() {
  PileModel m;
  m.radius = {1.0, 0.5};
  m.large = {1, 0};
  return m;
}

Snapshot twoGrains() {
  Snapshot s;
  s.time = 37.5;
  s.quake = 2;
  s.bigPsi = 0.25;
  s.x = {3.25, -10.5};
  s.y = {-4.0, 0.125};
  s.angle = {0.5, 6.0};
  return s;
}

// The text between <DataArray ... Name="name" ...> and its closing tag, whitespace-trimmed.
std::string arrayText(const std::string& doc, const std::string& name) {
  const std::size_t at = doc.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return "<missing>";
  const std::size_t open = doc.find('>', at) + 1;
  const std::size_t close = doc.find("</DataArray>", open);
  std::string t = doc.substr(open, close - open);
  const std::size_t a = t.find_first_not_of(" \n"), b = t.find_last_not_of(" \n");
  return a == std::string::npos ? "" : t.substr(a, b - a + 1);
}

TEST(VtkExport, PolyDataHasOneVertexPerGrainAndItsArrays) {
  const std::string doc = toVtkPolyData(model(), twoGrains(), 75000);
  EXPECT_NE(doc.find("<VTKFile type=\"PolyData\""), std::string::npos);
  EXPECT_NE(doc.find("NumberOfPoints=\"2\" NumberOfVerts=\"2\""), std::string::npos);
  EXPECT_EQ(arrayText(doc, "TimeValue"), "37.5");
  EXPECT_EQ(arrayText(doc, "Step"), "75000");
  EXPECT_EQ(arrayText(doc, "radius"), "1 0.5");
  EXPECT_EQ(arrayText(doc, "size_class"), "2 1");
  EXPECT_EQ(arrayText(doc, "angle"), "0.5 6");
  EXPECT_EQ(arrayText(doc, "connectivity"), "0 1");
  EXPECT_EQ(arrayText(doc, "offsets"), "1 2");
  EXPECT_EQ(doc.find("velocity"), std::string::npos);  // a trajectory frame has none
}

TEST(VtkExport, VelocitiesWhenGiven) {
  const GrainVelocities v{{0.5, -1.0}, {2.0, 0.25}, {3.0, -4.0}};
  const std::string doc = toVtkPolyData(model(), twoGrains(), 75000, &v);
  EXPECT_EQ(arrayText(doc, "velocity"), "0.5 2 0 -1 0.25 0");
  EXPECT_EQ(arrayText(doc, "angular_velocity"), "3 -4");
}

TEST(VtkExport, CollectionListsFramesWithTheirTimes) {
  const std::string pvd = toVtkCollection({{12.5, "run/a.vtp"}, {25, "run/b.vtp"}});
  EXPECT_NE(pvd.find("<DataSet timestep=\"12.5\" part=\"0\" file=\"run/a.vtp\"/>"),
            std::string::npos);
  EXPECT_NE(pvd.find("<DataSet timestep=\"25\" part=\"0\" file=\"run/b.vtp\"/>"),
            std::string::npos);
}

}  // namespace
}  // namespace rubble::sim
