// core::checkModel on the PD model: the reported FD and VJP errors, counts and timings.
#include <gtest/gtest.h>

#include "check_model.hpp"
#include "pd_test_support.hpp"

namespace softafford::pd::test {
namespace {

TEST(PdCheckModel, ReportsSmallDerivativeErrorsWithTightSolves) {
  const Mesh mesh = makeRectangle(0.1, 0.1, 0.02);
  PdSettings s = tightSettings();
  s.gravity = Vector2(0.0, -9.81);
  PdModel model(mesh, nodesAt(mesh, 1, 0.0), s);
  PdModel reference(mesh, nodesAt(mesh, 1, 0.0), s);
  model.setContacts({30, 35});
  const core::CheckModelReport report = core::checkModel(model, reference);
  EXPECT_EQ(report.nodes, 36);
  EXPECT_EQ(report.elements, 50);
  EXPECT_EQ(report.contacts, 2);
  for (const core::ModeCheckResult* m : {&report.step, &report.statics}) {
    ASSERT_TRUE(m->ran) << m->error;
    EXPECT_LE(m->jacobian_fd_max_rel_error, 1e-5);
    EXPECT_LE(m->vjp_rel_error, 1e-8);
    EXPECT_TRUE(m->jacobian.converged);
    EXPECT_TRUE(m->reference_converged);
    EXPECT_FALSE(m->pipeline.computed);  // the model's own solves converge
    EXPECT_GT(m->jacobian_ms, 0.0);
  }
  EXPECT_EQ(model.positions(), mesh.rest);  // state restored
  const std::string json = core::checkModelJson(report);
  EXPECT_NE(json.find("\"jacobian_fd_max_rel_error\""), std::string::npos);
  EXPECT_NE(json.find("\"jacobian_static\""), std::string::npos);
  std::printf("%s\n", json.c_str());
}

TEST(PdCheckModel, AFreeBodyReportsTheStaticFault) {
  const Mesh mesh = makeRectangle(0.1, 0.1, 0.05);
  PdModel model(mesh, {}, tightSettings());
  PdModel reference(mesh, {}, tightSettings());
  model.setContacts({});
  const core::CheckModelReport report = core::checkModel(model, reference);
  EXPECT_TRUE(report.step.ran);
  EXPECT_FALSE(report.statics.ran);
  EXPECT_NE(report.statics.error.find("no fixed or contact node"), std::string::npos);
}

}  // namespace
}  // namespace softafford::pd::test
