// VTK output: the .vtu and .pvd files parse back to what was written.
#include <gtest/gtest.h>

#include "vtk_test_support.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "softafford/mesh_io.hpp"
#include "softafford/vtk_writer.hpp"

namespace softafford {
namespace {

using test::dataArray;

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int attributeInt(const std::string& text, const std::string& name) {
  std::smatch match;
  const std::regex pattern(name + "=\"([0-9]+)\"");
  if (!std::regex_search(text, match, pattern)) return -1;
  return std::stoi(match[1]);
}

class VtkWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("softafford_vtk_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(VtkWriterTest, MeshWithDisplacementAndStrainParsesBack) {
  const Mesh mesh = makeRectangle(0.1, 0.1, 0.01);
  Vector q = mesh.rest;
  q[2 * 60 + 0] += 0.0025;  // node 60 moves in x
  q[2 * 60 + 1] -= 0.0010;
  Vector strain = Vector::LinSpaced(mesh.elementCount(), 1.0, 1.2);
  const fs::path file = dir_ / "frames" / "mesh.vtu";
  writeVtuMesh(file.string(), mesh, q, {VtkField::vector("displacement", 2, q - mesh.rest)},
               {VtkField::scalar("strain", strain)});

  const std::string text = readFile(file);
  EXPECT_EQ(attributeInt(text, "NumberOfPoints"), 121);
  EXPECT_EQ(attributeInt(text, "NumberOfCells"), 200);
  const std::vector<double> u = dataArray(text, "displacement");
  ASSERT_EQ(u.size(), 3u * 121);
  EXPECT_NEAR(u[3 * 60 + 0], 0.0025, 1e-12);
  EXPECT_NEAR(u[3 * 60 + 1], -0.0010, 1e-12);
  EXPECT_EQ(u[3 * 60 + 2], 0.0);
  EXPECT_EQ(u[3 * 59 + 0], 0.0);
  const std::vector<double> s = dataArray(text, "strain");
  ASSERT_EQ(s.size(), 200u);
  EXPECT_NEAR(s.back(), 1.2, 1e-12);
  const std::vector<double> types = dataArray(text, "types");
  ASSERT_EQ(types.size(), 200u);
  EXPECT_EQ(types[0], 5.0);  // VTK_TRIANGLE
  const std::vector<double> connectivity = dataArray(text, "connectivity");
  ASSERT_EQ(connectivity.size(), 600u);
  EXPECT_EQ(connectivity[0], mesh.elements(0, 0));
}

TEST_F(VtkWriterTest, PointSetAndSeriesIndex) {
  Vector points(4);
  points << 0.03, 0.09, 0.07, 0.09;
  writeVtuPoints((dir_ / "markers_0.vtu").string(), 2, points);
  const std::string text = readFile(dir_ / "markers_0.vtu");
  EXPECT_EQ(attributeInt(text, "NumberOfPoints"), 2);
  const std::vector<double> types = dataArray(text, "types");
  EXPECT_EQ(types, (std::vector<double>{1.0, 1.0}));

  PvdSeries series((dir_ / "markers.pvd").string());
  series.add(0.0, "markers_0.vtu");
  series.add(0.01, "markers_1.vtu");
  series.add(0.01, "markers_1b.vtu");  // same time: replaced
  const std::string index = readFile(dir_ / "markers.pvd");
  EXPECT_EQ(series.size(), 2);
  EXPECT_NE(index.find("timestep=\"0.01\" group=\"\" part=\"0\" file=\"markers_1b.vtu\""),
            std::string::npos)
      << index;
  EXPECT_EQ(index.find("markers_1.vtu"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "markers.pvd.tmp"));
}

TEST_F(VtkWriterTest, WrongSizesAreRuntimeFaults) {
  const Mesh mesh = makeRectangle(0.1, 0.1, 0.05);
  EXPECT_THROW(writeVtuMesh((dir_ / "a.vtu").string(), mesh, Vector::Zero(3)), RuntimeFault);
  EXPECT_THROW(writeVtuMesh((dir_ / "b.vtu").string(), mesh, mesh.rest, {},
                            {VtkField::scalar("strain", Vector::Zero(1))}),
               RuntimeFault);
  EXPECT_THROW(writeVtuPoints((dir_ / "c.vtu").string(), 2, Vector::Zero(3)), RuntimeFault);
}

}  // namespace
}  // namespace softafford
