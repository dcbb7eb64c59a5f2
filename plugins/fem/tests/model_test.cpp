// The fem model's DeformationModel contract and dynamics: free fall (exact for implicit
// Euler), contacts and fixed nodes, errors, reset/state, strain energy, quasi-static steps,
// damping of implicit Euler, an indefinite (buckled) tangent.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "fem_model.hpp"
#include "fem_test_util.hpp"
#include "softafford/config_error.hpp"
#include "softafford/mesh_io.hpp"
#include "softafford/testing/jacobian_check.hpp"

namespace softafford::fem {
namespace {

FemSettings sheetSettings() {
  FemSettings s;
  s.elastic.law = MaterialLaw::NeoHookean;
  s.elastic.youngs_modulus = 1e4;
  s.elastic.poisson_ratio = 0.4;
  s.elastic.density = 1000.0;
  s.elastic.thickness = 0.001;
  s.dt = 0.01;
  return s;
}

TEST(FemModel, FreeFallIsExactForImplicitEuler) {
  FemSettings s = sheetSettings();
  s.gravity = Vector2(0.0, -9.81);
  FemModel model(testing::rectangle(0.1, 0.1, 4, 4), s);
  const Vector X = model.mesh().rest;
  for (int k = 1; k <= 3; ++k) {
    const SolveReport r = model.step(Vector());
    ASSERT_TRUE(r.converged) << r.message;
    // v_k = k h g, q_k = X + h^2 g k (k + 1) / 2 (rigid translation: no stress).
    for (int i = 0; i < model.nodeCount(); ++i) {
      EXPECT_NEAR(model.velocities()(2 * i + 1), -9.81 * 0.01 * k, 1e-12);
      EXPECT_NEAR(model.positions()(2 * i + 1) - X(2 * i + 1), -9.81 * 1e-4 * k * (k + 1) / 2,
                  1e-12);
      EXPECT_NEAR(model.positions()(2 * i) - X(2 * i), 0.0, 1e-12);
    }
  }
  EXPECT_NEAR(model.totalStrainEnergy(), 0.0, 1e-20);
}

TEST(FemModel, TotalMassAndGravityForce) {
  FemSettings s = sheetSettings();
  s.gravity = Vector2(0.0, -9.81);
  FemModel model(testing::rectangle(0.1, 0.1, 4, 4), s);
  EXPECT_NEAR(model.elastic().nodalMass().sum(), 1000.0 * 0.1 * 0.1 * 0.001, 1e-15);
  const Vector f = model.externalForce();
  double fy = 0.0;
  for (int i = 0; i < model.nodeCount(); ++i) fy += f(2 * i + 1);
  EXPECT_NEAR(fy, -9.81 * 0.01, 1e-14);
}

TEST(FemModel, ContactsAreDrivenAndFixedNodesStay) {
  FemSettings s = sheetSettings();
  s.fixed = {0, 1, 2, 3, 4};
  FemModel model(testing::rectangle(0.1, 0.1, 4, 4), s);
  model.setContacts({22, 24});
  const Vector a = (Vector(4) << 0.002, 0.003, -0.001, 0.004).finished();
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(model.step(a).converged);
  const Vector& q = model.positions();
  const Vector& X = model.mesh().rest;
  EXPECT_NEAR(q(44) - X(44), 3 * 0.002, 1e-14);
  EXPECT_NEAR(q(45) - X(45), 3 * 0.003, 1e-14);
  EXPECT_NEAR(q(48) - X(48), -3 * 0.001, 1e-14);
  EXPECT_NEAR(q(49) - X(49), 3 * 0.004, 1e-14);
  for (int node : model.fixedNodes()) EXPECT_EQ(q.segment(2 * node, 2), X.segment(2 * node, 2));
  // The contact's velocity is its displacement per step.
  EXPECT_NEAR(model.velocities()(44), 0.002 / 0.01, 1e-10);
  // Static equilibrium: zero velocity, the contacts moved once more.
  ASSERT_TRUE(model.solveStatic(a).converged);
  EXPECT_EQ(model.velocities().norm(), 0.0);
  EXPECT_NEAR(q(44) - X(44), 4 * 0.002, 1e-14);
}

TEST(FemModel, BadContactsAndActionsGiveClearErrors) {
  FemSettings s = sheetSettings();
  s.fixed = {0, 1};
  FemModel model(testing::rectangle(0.1, 0.1, 2, 2), s);
  EXPECT_THROW(model.setContacts({1}), ConfigError);
  EXPECT_THROW(model.setContacts({9}), ConfigError);
  EXPECT_THROW(model.setContacts({4, 4}), ConfigError);
  try {
    model.setContacts({0});
    ADD_FAILURE() << "a fixed node accepted as a contact";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("fixed node"), std::string::npos) << e.what();
  }
  model.setContacts({8});
  EXPECT_THROW(model.step(Vector::Zero(3)), RuntimeFault);
  EXPECT_THROW(model.step(Vector::Constant(2, std::nan(""))), RuntimeFault);
  EXPECT_THROW(model.setState(Vector::Zero(3), Vector::Zero(3)), RuntimeFault);
  EXPECT_EQ(model.positions(), model.mesh().rest);  // untouched
}

TEST(FemModel, BadMeshesAndSettingsAreRejected) {
  Mesh inverted = testing::rectangle(0.1, 0.1, 1, 1);
  std::swap(inverted.elements(0, 1), inverted.elements(0, 2));
  EXPECT_THROW(FemModel model(inverted, sheetSettings()), MeshError);
  Mesh degenerate = testing::rectangle(0.1, 0.1, 1, 1);
  degenerate.rest.segment(2, 2) = degenerate.rest.segment(0, 2);
  EXPECT_THROW(FemModel model(degenerate, sheetSettings()), MeshError);
  FemSettings bad = sheetSettings();
  bad.elastic.poisson_ratio = 0.5;
  EXPECT_THROW(FemModel model(testing::rectangle(0.1, 0.1, 1, 1), bad), std::invalid_argument);
  bad = sheetSettings();
  bad.gravity = Vector3(0, 0, -9.81);
  EXPECT_THROW(FemModel model(testing::rectangle(0.1, 0.1, 1, 1), bad), std::invalid_argument);
}

TEST(FemModel, ResetAndSetStateRoundTrip) {
  FemSettings s = sheetSettings();
  s.fixed = {0, 1, 2};
  s.gravity = Vector2(0.0, -9.81);
  FemModel model(testing::rectangle(0.1, 0.1, 2, 2), s);
  ASSERT_TRUE(model.step(Vector()).converged);
  const Vector q = model.positions(), v = model.velocities();
  model.reset();
  EXPECT_EQ(model.positions(), model.mesh().rest);
  EXPECT_EQ(model.velocities().norm(), 0.0);
  model.setState(q, v);
  EXPECT_EQ(model.positions(), q);
  EXPECT_EQ(model.velocities(), v);
}

TEST(FemModel, StrainMeasuresAndEnergyOfAUniformStretch) {
  FemModel model(testing::rectangle(0.1, 0.1, 3, 3), sheetSettings());
  Vector q = model.mesh().rest;
  for (int i = 0; i < model.nodeCount(); ++i) q(2 * i) *= 1.1;  // F = diag(1.1, 1)
  model.setState(q, Vector::Zero(q.size()));
  Vector s;
  model.strain(StrainMeasure::AreaRatio, s);
  EXPECT_NEAR(s.minCoeff(), 1.1, 1e-12);
  EXPECT_NEAR(s.maxCoeff(), 1.1, 1e-12);
  model.strain(StrainMeasure::MaxStretch, s);
  EXPECT_NEAR(s.maxCoeff(), 1.1, 1e-12);
  model.strain(StrainMeasure::Green, s);
  EXPECT_NEAR(s.maxCoeff(), 0.5 * (1.21 - 1.0), 1e-12);
  // sum 1/2 A (s-1)^2 = 1/2 * 0.01 m^2 * 0.01 (rest area, without the thickness).
  EXPECT_NEAR(model.totalStrainEnergy(), 0.5 * 0.01 * 0.01, 1e-15);
}

TEST(FemModel, QuasiStaticStepsMatchSolveStatic) {
  FemSettings s = sheetSettings();
  s.fixed = {0, 1, 2, 3};
  s.mode = StepMode::QuasiStatic;
  s.gravity = Vector2(0.0, -9.81);
  FemModel stepped(testing::rectangle(0.1, 0.1, 3, 3), s);
  FemModel statics(testing::rectangle(0.1, 0.1, 3, 3), s);
  stepped.setContacts({15});
  statics.setContacts({15});
  const Vector a = Vector2(0.003, 0.002);
  ASSERT_TRUE(stepped.step(a).converged);
  ASSERT_TRUE(statics.solveStatic(a).converged);
  EXPECT_LT((stepped.positions() - statics.positions()).norm(), 1e-14);
  EXPECT_EQ(stepped.velocities().norm(), 0.0);
}

TEST(FemModel, DynamicStepsSettleToTheStaticEquilibrium) {
  // Implicit Euler dissipates: a sagging sheet released from rest comes to rest at the
  // static solution.
  FemSettings s = sheetSettings();
  s.fixed = {0, 1, 2, 3};
  s.gravity = Vector2(0.0, -9.81);
  s.elastic.law = MaterialLaw::Corotational;
  s.dt = 0.02;
  FemModel dynamic(testing::rectangle(0.1, 0.1, 3, 3), s);
  FemModel statics(testing::rectangle(0.1, 0.1, 3, 3), s);
  ASSERT_TRUE(statics.solveStatic(Vector()).converged);
  for (int k = 0; k < 400; ++k) ASSERT_TRUE(dynamic.step(Vector()).converged);
  const double sag = (statics.positions() - statics.mesh().rest).norm();
  EXPECT_GT(sag, 1e-3);
  EXPECT_LT((dynamic.positions() - statics.positions()).norm(), 1e-4 * sag);
  EXPECT_LT(dynamic.velocities().norm(), 1e-3);
}

TEST(FemModel, StaticSolveWithoutSupportReportsFailure) {
  FemSettings s = sheetSettings();
  s.gravity = Vector2(0.0, -9.81);
  FemModel model(testing::rectangle(0.1, 0.1, 2, 2), s);
  const SolveReport r = model.solveStatic(Vector());
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("singular"), std::string::npos) << r.message;
  EXPECT_EQ(model.positions(), model.mesh().rest);
}

TEST(FemModel, CompressionPastBucklingStillSolvesAndUsesAnExactJacobian) {
  // A slender strip (0.2 x 0.01 m, one element thick) pushed along its axis in 20 increments
  // of 0.25%: the straight state becomes unstable (indefinite tangent) near increment 15.
  // Newton then descends along a shifted tangent and converges onto the buckled branch
  // (lateral deflection ~15 mm at the end); the Jacobian is exact at the buckled equilibrium.
  FemSettings s = sheetSettings();
  s.elastic.law = MaterialLaw::NeoHookean;
  s.elastic.plane = PlaneMode::Stress;
  const Mesh mesh = testing::rectangle(0.2, 0.01, 20, 1);
  s.fixed = {0, 21};
  FemModel model(mesh, s);
  model.setContacts({20, 41});
  Vector push(4);
  push << -0.0005, 0.00002, -0.0005, 0.00002;  // tiny lateral imperfection
  for (int k = 0; k < 20; ++k) {
    const SolveReport r = model.solveStatic(push);
    ASSERT_TRUE(r.converged) << "increment " << k << ": " << r.message;
  }
  double max_lateral = 0.0;
  for (int i = 0; i < model.nodeCount(); ++i)
    max_lateral =
        std::max(max_lateral, std::abs(model.positions()(2 * i + 1) - mesh.rest(2 * i + 1)));
  EXPECT_GT(max_lateral, 0.01);  // buckled sideways (end shortening 0.01 = 5%)
  // The static Jacobian at the buckled equilibrium against central differences of
  // solveStatic(+-h e_j) from it (h = 1 um, each staying on the buckled branch): measured
  // 1.5e-8, bound 1e-7.
  softafford::testing::JacobianCheckOptions options;
  options.absolute_step = 1e-6;
  const auto result = softafford::testing::checkModelJacobian(model, Vector::Zero(4),
                                                              JacobianMode::Static, options);
  std::printf("buckled strip, static Jacobian vs FD: %s\n", result.describe().c_str());
  EXPECT_LT(result.max_relative_error, 1e-7) << result.describe();
}

}  // namespace
}  // namespace softafford::fem
