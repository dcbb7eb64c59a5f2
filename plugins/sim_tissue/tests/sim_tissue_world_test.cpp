// The sim_tissue world on the authors' 441-node plant driven through the 121-node model's
// contacts and markers: grasping, exact tool motion, markers, strain, frames, bad input.
#include <gtest/gtest.h>

#include "vtk_test_support.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "pd_model.hpp"
#include "sim_tissue_world.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford::sim_tissue {
namespace {

using test::dataArray;

namespace fs = std::filesystem;
constexpr double kDt = 0.01;

const Mesh& modelMesh() {
  static const Mesh mesh = makeRectangle(0.1, 0.1, 0.01);
  return mesh;
}

Vector pointsOf(const NodeList& model_nodes) {
  Vector p(2 * model_nodes.size());
  for (std::size_t i = 0; i < model_nodes.size(); ++i)
    p.segment(2 * i, 2) = modelMesh().node(model_nodes[i]);
  return p;
}

// The plant: 441 nodes, bottom row fixed, E = 1.2e4, world time step `h`.
std::shared_ptr<pd::PdModel> plant(double h) {
  NodeList fixed;
  for (int i = 0; i <= 20; ++i) fixed.push_back(i);
  pd::PdSettings settings;
  settings.dt = h;
  settings.material.youngs_modulus = 1.2e4;
  return std::make_shared<pd::PdModel>(makeRectangle(0.1, 0.1, 0.005), fixed, settings);
}

SimTissueOptions options(std::uint64_t seed = 1) {
  SimTissueOptions o;
  o.control_dt = kDt;
  o.grasp.radius = 0.0051;
  o.markers.rate = 1.0 / kDt;
  o.seed = seed;
  return o;
}

std::unique_ptr<SimTissueWorld> pretensionWorld(SimTissueOptions o, double h = 0.002) {
  auto world = std::make_unique<SimTissueWorld>(plant(h), o, modelMesh());
  world->configureContacts(2, pointsOf({55, 98}));
  world->configureMarkers(2, pointsOf({93, 105}));
  world->start();
  return world;
}

Vector pull() {
  Vector a(4);
  a << -1e-4, 0.5e-4, 1e-4, 0.0;  // left tool outwards and up, right tool outwards
  return a;
}

TEST(SimTissueWorld, ToolsGraspTheAuthorsNodes) {
  auto world = pretensionWorld(options());
  ASSERT_EQ(world->graspedNodes().size(), 2u);
  EXPECT_EQ(world->graspedNodes()[0], (NodeList{189, 210, 231}));
  EXPECT_EQ(world->graspedNodes()[1], (NodeList{335, 356, 377}));
  EXPECT_EQ(world->model().contactNodes(), (NodeList{189, 210, 231, 335, 356, 377}));
  EXPECT_EQ(world->substepsPerPeriod(), 5);
}

TEST(SimTissueWorld, GraspedNodesMoveExactlyAsCommanded) {
  auto world = pretensionWorld(options());
  const Vector rest = world->model().mesh().rest;
  Vector total = Vector::Zero(4);
  for (int k = 1; k <= 3; ++k) {
    ASSERT_TRUE(world->command(pull()).ok);
    world->advanceTo(k * kDt);
    total += pull();
  }
  EXPECT_EQ(world->stepsTaken(), 15);
  EXPECT_NEAR(world->simulationTime(), 3 * kDt, 1e-15);
  const Vector& q = world->model().positions();
  for (int tool = 0; tool < 2; ++tool) {
    for (int node : world->graspedNodes()[tool]) {
      const Vector moved = q.segment(2 * node, 2) - rest.segment(2 * node, 2);
      EXPECT_NEAR((moved - total.segment(2 * tool, 2)).norm(), 0.0, 1e-12) << "node " << node;
    }
  }
  EXPECT_NEAR((world->toolPositions() - (pointsOf({55, 98}) + total)).norm(), 0.0, 1e-12);
  // The tissue in between follows: the markers moved, the clamped row did not.
  EXPECT_GT((*world->trueMarkerPositions() - pointsOf({93, 105})).norm(), 1e-6);
  EXPECT_EQ(q.segment(0, 42), rest.segment(0, 42));
}

TEST(SimTissueWorld, LatencyAndNoiseFreeFramesShowPastTrueStates) {
  SimTissueOptions o = options();
  o.markers.latency_frames = 2;
  auto world = pretensionWorld(o);
  std::vector<Vector> truth{*world->trueMarkerPositions()};
  for (int k = 0; k <= 8; ++k) {
    const auto frame = world->latest(k * kDt);
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->frame, static_cast<std::uint64_t>(k));
    const Vector& expected = truth[std::max(k - 2, 0)];
    EXPECT_NEAR((frame->positions - expected).norm(), 0.0, 1e-15) << "frame " << k;
    world->command(pull());
    world->advanceTo((k + 1) * kDt);
    truth.push_back(*world->trueMarkerPositions());
  }
  EXPECT_GT((truth[8] - truth[6]).norm(), 1e-7);  // the states did differ
}

TEST(SimTissueWorld, RunsRepeatExactlyBySeed) {
  SimTissueOptions o = options(5);
  o.markers.sigma = 1e-4;
  o.markers.dropout = 0.1;
  auto run = [](SimTissueOptions opt) {
    auto world = pretensionWorld(opt);
    std::vector<MarkerFrame> frames;
    for (int k = 0; k < 6; ++k) {
      frames.push_back(*world->latest(k * kDt));
      world->command(pull());
      world->advanceTo((k + 1) * kDt);
    }
    return frames;
  };
  const auto a = run(o), b = run(o);
  SimTissueOptions other = o;
  other.seed = 6;
  const auto c = run(other);
  int same_as_other = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].valid, b[k].valid);
    for (Index i = 0; i < a[k].positions.size(); ++i) {
      if (!a[k].valid[i / 2]) continue;
      EXPECT_EQ(a[k].positions[i], b[k].positions[i]);
      if (c[k].valid[i / 2] && c[k].positions[i] == a[k].positions[i]) ++same_as_other;
    }
  }
  EXPECT_EQ(same_as_other, 0);
}

TEST(SimTissueWorld, TrueStrainIsTheWorldModels) {
  auto world = pretensionWorld(options());
  auto at_rest = world->strain(StrainMeasure::AreaRatio);
  ASSERT_TRUE(at_rest);
  EXPECT_NEAR(at_rest->max_strain, 1.0, 1e-12);
  EXPECT_NEAR(at_rest->total_strain_energy, 0.0, 1e-18);
  for (int k = 1; k <= 5; ++k) {
    world->command(4.0 * pull());
    world->advanceTo(k * kDt);
  }
  const auto pulled = world->strain(StrainMeasure::AreaRatio);
  Vector per_element;
  world->model().strain(StrainMeasure::AreaRatio, per_element);
  EXPECT_GT(pulled->max_strain, 1.0 + 1e-4);
  EXPECT_DOUBLE_EQ(pulled->max_strain, per_element.maxCoeff());
  EXPECT_GT(pulled->total_strain_energy, 0.0);
  EXPECT_DOUBLE_EQ(pulled->total_strain_energy, world->model().totalStrainEnergy());
}

TEST(SimTissueWorld, ReferenceNodesComeFromTheIndexMesh) {
  auto world = pretensionWorld(options());
  const auto p = world->referenceNodePosition(55);
  ASSERT_TRUE(p);
  EXPECT_NEAR((*p - Vector2(0.0, 0.05)).norm(), 0.0, 1e-15);
  EXPECT_FALSE(world->referenceNodePosition(121));
  EXPECT_FALSE(world->referenceNodePosition(-1));
  SimTissueWorld without_index(plant(0.01), options());
  EXPECT_FALSE(without_index.referenceNodePosition(0));
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(SimTissueWorld, FramesAreReadableParaViewFiles) {
  const fs::path dir = fs::temp_directory_path() / "softafford_sim_frames_test";
  fs::remove_all(dir);
  auto world = pretensionWorld(options());
  const Vector targets = pointsOf({93, 105});
  world->writeFrame(dir.string(), 0, 0.0, targets);
  world->command(pull());
  world->advanceTo(kDt);
  world->writeFrame(dir.string(), 1, kDt, targets);

  const std::string mesh = readFile(dir / "world" / "mesh_000001.vtu");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(mesh, match, std::regex("NumberOfPoints=\"([0-9]+)\"")));
  EXPECT_EQ(std::stoi(match[1]), 441);
  const std::vector<double> u = dataArray(mesh, "displacement");
  ASSERT_EQ(u.size(), 3u * 441);
  EXPECT_NEAR(u[3 * 210 + 0], pull()[0], 1e-12);  // a grasped node: the tool's displacement
  EXPECT_NEAR(u[3 * 210 + 1], pull()[1], 1e-12);
  EXPECT_EQ(dataArray(mesh, "strain").size(), 800u);

  const std::string pvd = readFile(dir / "world_mesh.pvd");
  EXPECT_NE(pvd.find("file=\"world/mesh_000000.vtu\""), std::string::npos);
  EXPECT_NE(pvd.find("file=\"world/mesh_000001.vtu\""), std::string::npos);
  for (const char* series : {"markers", "marker_targets", "tools"}) {
    const std::string points = readFile(dir / "world" / (std::string(series) + "_000001.vtu"));
    EXPECT_NE(points.find("NumberOfPoints=\"2\""), std::string::npos) << series;
    EXPECT_TRUE(fs::exists(dir / ("world_" + std::string(series) + ".pvd"))) << series;
  }
  fs::remove_all(dir);
}

TEST(SimTissueWorld, BadInputIsAConfigError) {
  // A model time step that does not divide the control period.
  EXPECT_THROW(SimTissueWorld(plant(0.003), options()), ConfigError);
  SimTissueOptions wrong_substeps = options();
  wrong_substeps.substeps = 4;
  EXPECT_THROW(SimTissueWorld(plant(0.002), wrong_substeps), ConfigError);
  SimTissueWorld world(plant(0.01), options());
  // A contact inside the sheet grasps no boundary node; a marker off the sheet.
  EXPECT_THROW(world.configureContacts(2, pointsOf({60})), ConfigError);
  EXPECT_THROW(world.configureMarkers(2, Vector2(0.2, 0.05)), ConfigError);
  EXPECT_THROW(world.configureContacts(3, Vector::Zero(3)), ConfigError);
  // Commands of the wrong size or with NaN are refused, not applied.
  world.configureContacts(2, pointsOf({55}));
  EXPECT_FALSE(world.command(Vector::Zero(3)).ok);
  EXPECT_FALSE(world.command(Vector2(std::nan(""), 0.0)).ok);
  world.stop();
  EXPECT_FALSE(world.command(Vector2(1e-4, 0.0)).ok);
}

}  // namespace
}  // namespace softafford::sim_tissue
