// Interrupts in the solvers (softafford/interrupt.hpp): with the request set, a world step,
// a PD step, a static Newton solve and a parallel Jacobian solve each abandon their work
// with Interrupted at their next check instead of finishing; a protective stop holds the
// world's tools; the world's substeps per control period are bounded.
#include <gtest/gtest.h>

#include "pd_model.hpp"
#include "sim_tissue_world.hpp"
#include "softafford/interrupt.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford::sim_tissue {
namespace {

constexpr double kDt = 0.01;

std::shared_ptr<pd::PdModel> sheet(double spacing, double h, int threads = 1) {
  const Mesh mesh = makeRectangle(0.1, 0.1, spacing);
  NodeList fixed;
  for (int i = 0; i <= static_cast<int>(std::lround(0.1 / spacing)); ++i) fixed.push_back(i);
  pd::PdSettings settings;
  settings.dt = h;
  settings.threads = threads;
  return std::make_shared<pd::PdModel>(mesh, fixed, settings);
}

SimTissueOptions options() {
  SimTissueOptions o;
  o.control_dt = kDt;
  o.grasp.radius = 0.0051;
  o.markers.rate = 1.0 / kDt;
  return o;
}

Vector point(double x, double y) {
  Vector p(2);
  p << x, y;
  return p;
}

/// Clears the request whatever the test does.
class InterruptTest : public ::testing::Test {
 protected:
  void TearDown() override { clearInterrupt(); }
};

TEST_F(InterruptTest, WorldStepAbortsBeforeItsNextSubstep) {
  SimTissueWorld world(sheet(0.005, 0.002), options());  // 5 substeps per period
  world.configureContacts(2, point(0.05, 0.1));
  world.configureMarkers(2, point(0.05, 0.05));
  world.start();
  world.advanceTo(kDt);
  ASSERT_EQ(world.stepsTaken(), 5);
  requestInterrupt();
  EXPECT_THROW(world.advanceTo(2 * kDt), Interrupted);
  EXPECT_EQ(world.stepsTaken(), 5);  // no substep of the interrupted period was taken
  clearInterrupt();
  world.advanceTo(2 * kDt);  // the world is still usable afterwards
  EXPECT_EQ(world.stepsTaken(), 10);
}

TEST_F(InterruptTest, ProtectiveStopHoldsTheToolsDuringTheStep) {
  SimTissueWorld world(sheet(0.005, 0.002), options());
  world.configureContacts(2, point(0.05, 0.1));
  world.configureMarkers(2, point(0.05, 0.05));
  world.start();
  const Vector rest = world.toolPositions();
  ASSERT_TRUE(world.command(point(0.0, 1e-3)).ok);
  world.stop();  // as the core's watcher thread does, after the command
  world.advanceTo(kDt);
  EXPECT_EQ(world.stepsTaken(), 5);                         // the physics goes on
  EXPECT_LT((world.toolPositions() - rest).norm(), 1e-15);  // the tools did not move
  EXPECT_FALSE(world.command(point(0.0, 1e-3)).ok);
  // Negative control: without the stop the same command moves the tool by 1 mm.
  SimTissueWorld moving(sheet(0.005, 0.002), options());
  moving.configureContacts(2, point(0.05, 0.1));
  moving.configureMarkers(2, point(0.05, 0.05));
  moving.start();
  ASSERT_TRUE(moving.command(point(0.0, 1e-3)).ok);
  moving.advanceTo(kDt);
  EXPECT_NEAR((moving.toolPositions() - rest).norm(), 1e-3, 1e-12);
}

TEST_F(InterruptTest, PdStepAndStaticNewtonAbortAtTheirFirstIteration) {
  auto model = sheet(0.01, kDt);
  model->setContacts({115});
  requestInterrupt();
  EXPECT_THROW(model->step(point(0.0, 1e-3)), Interrupted);
  EXPECT_THROW(model->solveStatic(point(0.0, 1e-3)), Interrupted);
  clearInterrupt();
  EXPECT_EQ(model->step(point(0.0, 1e-3)).iterations, 10);  // the default 10 iterations, whole
}

TEST_F(InterruptTest, ParallelJacobianSolveThrowsAfterItsParallelRegion) {
  // 41 x 41 nodes (3362 rows) on 2 threads: the Krylov columns run in an OpenMP region, which
  // an exception may not leave; the solve stops early and throws after the region.
  auto model = sheet(0.0025, kDt, 2);
  model->setContacts({1660, 1680});
  Matrix J;
  requestInterrupt();
  EXPECT_THROW(model->jacobian(JacobianMode::Static, J), Interrupted);
  clearInterrupt();
  EXPECT_TRUE(model->jacobian(JacobianMode::Static, J).converged);
}

TEST_F(InterruptTest, SubstepsPerControlPeriodAreBounded) {
  SimTissueOptions o = options();
  o.max_substeps = 4;  // the plant's h = 0.002 s needs 5 per 0.01 s
  try {
    SimTissueWorld world(sheet(0.005, 0.002), o);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("gives 5 substeps per control period, over the limit "
                                         "of 4 (raise max_substeps"),
              std::string::npos)
        << e.what();
  }
  o.max_substeps = 5;
  SimTissueWorld world(sheet(0.005, 0.002), o);
  EXPECT_EQ(world.substepsPerPeriod(), 5);
}

}  // namespace
}  // namespace softafford::sim_tissue
