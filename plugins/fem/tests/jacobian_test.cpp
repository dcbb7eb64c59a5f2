// Deformation Jacobians dq/da and VJPs of the fem model against central finite differences
// (SDK checkModelJacobian: step(a +- h e_j) or solveStatic(a +- h e_j) from the same state),
// in both modes, for planar triangles and tetrahedra; strain gradients likewise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "fem_model.hpp"
#include "fem_test_util.hpp"
#include "softafford/testing/jacobian_check.hpp"

namespace softafford::fem {
namespace {

using softafford::testing::checkJacobian;
using softafford::testing::checkModelJacobian;
using softafford::testing::checkVectorJacobianProduct;
using softafford::testing::JacobianCheckOptions;

constexpr double kTolerance = 1e-6;

JacobianCheckOptions options() {
  JacobianCheckOptions o;
  o.absolute_step = 1e-6;  // m: small against the mesh (1-2 cm), far above Newton's accuracy
  return o;
}

// 0.1 x 0.1 m sheet, 6 x 6 cells; bottom row fixed; contacts at two top nodes.
std::unique_ptr<FemModel> sheet(MaterialLaw law, StepMode mode = StepMode::Dynamic) {
  const int n = 6;
  FemSettings settings;
  settings.elastic.law = law;
  settings.elastic.youngs_modulus = 1e4;
  settings.elastic.poisson_ratio = 0.4;
  settings.elastic.density = 1000.0;
  settings.elastic.thickness = 0.002;
  settings.elastic.plane = PlaneMode::Stress;
  settings.dt = 0.01;
  settings.mode = mode;
  settings.gravity = Vector2(0.0, -9.81);
  for (int i = 0; i <= n; ++i) settings.fixed.push_back(i);
  auto model = std::make_unique<FemModel>(testing::rectangle(0.1, 0.1, n, n), settings);
  model->setContacts({n * (n + 1) + 1, n * (n + 1) + 5});
  return model;
}

// 0.04 x 0.04 x 0.1 m block of tets standing on its fixed base; contacts at two top nodes.
std::unique_ptr<FemModel> block(MaterialLaw law) {
  FemSettings settings;
  settings.elastic.law = law;
  settings.elastic.youngs_modulus = 3e3;
  settings.elastic.poisson_ratio = 0.3;
  settings.elastic.density = 1000.0;
  settings.dt = 0.02;
  settings.gravity = Vector3(0.0, 0.0, -9.81);
  const Mesh mesh = testing::boxOfTets(0.04, 0.04, 0.1, 2, 2, 4);
  for (int i = 0; i < mesh.nodeCount(); ++i)
    if (mesh.rest(3 * i + 2) < 1e-12) settings.fixed.push_back(i);
  auto model = std::make_unique<FemModel>(mesh, settings);
  model->setContacts({mesh.nodeCount() - 1, mesh.nodeCount() - 9});
  return model;
}

Vector sheetAction() {
  return (Vector(4) << 0.004, 0.003, -0.002, 0.005).finished();
}
Vector blockAction() {
  return (Vector(6) << 0.004, -0.002, 0.003, -0.003, 0.001, -0.004).finished();
}

struct Case {
  const char* name;
  MaterialLaw law;
  bool tets;
};

class ModelJacobian : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override { make_ptr_ = make(); }
  std::unique_ptr<FemModel> make_ptr_;
  std::unique_ptr<FemModel> make() const {
    return GetParam().tets ? block(GetParam().law) : sheet(GetParam().law);
  }
  Vector action() const { return GetParam().tets ? blockAction() : sheetAction(); }
};

TEST_P(ModelJacobian, StepModeMatchesFiniteDifferencesFromRestAndInMotion) {
  FemModel& model = *make_ptr_;
  auto result = checkModelJacobian(model, action(), JacobianMode::Step, options());
  EXPECT_LT(result.max_relative_error, kTolerance) << result.describe();
  std::printf("%s step, from rest: %s\n", GetParam().name, result.describe().c_str());
  // Again from the moving state reached (v != 0, stressed).
  model.step(action());
  result = checkModelJacobian(model, 0.5 * action(), JacobianMode::Step, options());
  EXPECT_LT(result.max_relative_error, kTolerance) << result.describe();
  std::printf("%s step, moving: %s\n", GetParam().name, result.describe().c_str());
  EXPECT_GT(model.velocities().norm(), 0.0);
}

TEST_P(ModelJacobian, StaticModeMatchesFiniteDifferences) {
  FemModel& model = *make_ptr_;
  auto result = checkModelJacobian(model, action(), JacobianMode::Static, options());
  EXPECT_LT(result.max_relative_error, kTolerance) << result.describe();
  std::printf("%s static: %s\n", GetParam().name, result.describe().c_str());
  result = checkModelJacobian(model, -0.5 * action(), JacobianMode::Static, options());
  EXPECT_LT(result.max_relative_error, kTolerance) << result.describe();
}

TEST_P(ModelJacobian, VectorJacobianProductMatchesTheJacobian) {
  FemModel& model = *make_ptr_;
  model.step(action());
  Vector dL_dq = Vector::LinSpaced(model.positions().size(), -1.0, 2.0);
  for (JacobianMode mode : {JacobianMode::Step, JacobianMode::Static}) {
    const auto result = checkVectorJacobianProduct(model, mode, dL_dq);
    EXPECT_LT(result.max_relative_error, 1e-10) << jacobianModeName(mode) << result.describe();
  }
}

TEST_P(ModelJacobian, FixedRowsAreZeroAndContactRowsIdentity) {
  FemModel& model = *make_ptr_;
  model.solveStatic(action());
  Matrix J;
  ASSERT_TRUE(model.jacobian(JacobianMode::Static, J).converged);
  const int d = model.dimension();
  ASSERT_EQ(J.rows(), d * model.nodeCount());
  ASSERT_EQ(J.cols(), d * model.contactCount());
  for (int node : model.fixedNodes()) EXPECT_EQ(J.middleRows(d * node, d).norm(), 0.0);
  const Matrix identity = Matrix::Identity(J.cols(), J.cols());
  for (int j = 0; j < model.contactCount(); ++j)
    EXPECT_EQ((J.middleRows(d * model.contactNodes()[j], d) - identity.middleRows(d * j, d)).norm(),
              0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Fem, ModelJacobian,
    ::testing::Values(Case{"sheet_neo_hookean", MaterialLaw::NeoHookean, false},
                      Case{"sheet_corotational", MaterialLaw::Corotational, false},
                      Case{"sheet_linear", MaterialLaw::Linear, false},
                      Case{"block_neo_hookean", MaterialLaw::NeoHookean, true},
                      Case{"block_corotational", MaterialLaw::Corotational, true}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ModelJacobian, QuasiStaticModeStepJacobianIsTheStaticOne) {
  auto owner = sheet(MaterialLaw::NeoHookean, StepMode::QuasiStatic);
  FemModel& model = *owner;
  model.step(sheetAction());
  EXPECT_EQ(model.velocities().norm(), 0.0);
  Matrix step_jacobian, static_jacobian;
  model.jacobian(JacobianMode::Step, step_jacobian);
  model.jacobian(JacobianMode::Static, static_jacobian);
  EXPECT_LT((step_jacobian - static_jacobian).norm(), 1e-12 * static_jacobian.norm());
  const auto result = checkModelJacobian(model, sheetAction(), JacobianMode::Step, options());
  EXPECT_LT(result.max_relative_error, kTolerance) << result.describe();
}

TEST(ModelJacobian, InertiaMakesTheStepJacobianMoreLocalThanTheStaticOne) {
  auto owner = sheet(MaterialLaw::Corotational);
  FemModel& model = *owner;
  Matrix step_jacobian, static_jacobian;
  model.jacobian(JacobianMode::Step, step_jacobian);
  model.jacobian(JacobianMode::Static, static_jacobian);
  // A free node far from the contacts (second row) follows less within one step.
  const int far = 7 + 3;
  EXPECT_LT(step_jacobian.row(2 * far + 1).norm(), static_jacobian.row(2 * far + 1).norm());
}

class StrainGradient : public ::testing::TestWithParam<StrainMeasure> {};

// At a state with well-separated principal stretches in every element (max_stretch and green
// are not differentiable where the top two singular values coincide, e.g. at rest).
TEST_P(StrainGradient, MatchesFiniteDifferences) {
  for (bool tets : {false, true}) {
    auto owner = tets ? block(MaterialLaw::NeoHookean) : sheet(MaterialLaw::NeoHookean);
    FemModel& model = *owner;
    const int d = model.dimension();
    Matrix A = Matrix::Identity(d, d);
    A(0, 0) = 1.3;
    A(1, 1) = 1.05;
    A(0, 1) = 0.1;
    if (d == 3) A(2, 2) = 0.85;
    Vector q = model.mesh().rest;
    for (int i = 0; i < model.nodeCount(); ++i)
      q.segment(d * i, d) =
          A * q.segment(d * i, d) + 1e-4 * Vector::LinSpaced(d, std::sin(i), std::cos(3.0 * i));
    const Vector v0 = Vector::Zero(q.size());
    model.setState(q, v0);
    Vector values;
    SparseMatrix gradient;
    model.strain(GetParam(), values, &gradient);
    auto f = [&](const Vector& x) {
      model.setState(x, v0);
      Vector s;
      model.strain(GetParam(), s);
      return s;
    };
    JacobianCheckOptions o;
    o.absolute_step = 1e-5;  // m; strains are O(1): smaller steps are limited by round-off
    const auto result = checkJacobian(f, q, Matrix(gradient), o);
    // Bound: the SVD's round-off (~1e-15) over the step gives ~1e-10 absolute error, i.e. a
    // few 1e-6 relative on the smallest entries that count (floor 1e-6 * max entry).
    EXPECT_LT(result.max_relative_error, 1e-5)
        << strainMeasureName(GetParam()) << (tets ? " tets " : " triangles ") << result.describe();
  }
}

INSTANTIATE_TEST_SUITE_P(Fem, StrainGradient,
                         ::testing::Values(StrainMeasure::AreaRatio, StrainMeasure::MaxStretch,
                                           StrainMeasure::Green),
                         [](const auto& info) {
                           return std::string(strainMeasureName(info.param));
                         });

}  // namespace
}  // namespace softafford::fem
