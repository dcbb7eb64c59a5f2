// The SDK's finite-difference Jacobian checker: accuracy on known functions, detection of a
// wrong entry, and the model (step-map) check on a small analytic model.
#include "softafford/testing/jacobian_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "softafford/config_error.hpp"
#include "state_holding_model.hpp"

namespace softafford::test {
namespace {

using testing::checkJacobian;
using testing::checkModelJacobian;
using testing::checkVectorJacobianProduct;

Vector smoothFunction(const Vector& x) {
  Vector f(3);
  f << std::sin(x[0]) * x[1], std::exp(0.5 * x[1]) + x[2] * x[2] * x[2], x[0] / (1.0 + x[2] * x[2]);
  return f;
}

Matrix smoothJacobian(const Vector& x) {
  Matrix J = Matrix::Zero(3, 3);
  J(0, 0) = std::cos(x[0]) * x[1];
  J(0, 1) = std::sin(x[0]);
  J(1, 1) = 0.5 * std::exp(0.5 * x[1]);
  J(1, 2) = 3.0 * x[2] * x[2];
  J(2, 0) = 1.0 / (1.0 + x[2] * x[2]);
  J(2, 2) = -2.0 * x[0] * x[2] / std::pow(1.0 + x[2] * x[2], 2);
  return J;
}

TEST(JacobianCheck, ExactJacobianPasses) {
  const Vector x = Vector3(0.3, -1.2, 0.7);
  const auto result = checkJacobian(smoothFunction, x, smoothJacobian(x));
  EXPECT_LE(result.max_relative_error, 1e-10) << result.describe();
  EXPECT_EQ(result.numeric.rows(), 3);
}

TEST(JacobianCheck, RichardsonIsMoreAccurateThanPlainCentralDifferences) {
  const Vector x = Vector3(0.3, -1.2, 0.7);
  testing::JacobianCheckOptions plain;
  plain.richardson = false;
  plain.relative_step = 1e-3;
  testing::JacobianCheckOptions refined = plain;
  refined.richardson = true;
  const auto a = checkJacobian(smoothFunction, x, smoothJacobian(x), plain);
  const auto b = checkJacobian(smoothFunction, x, smoothJacobian(x), refined);
  EXPECT_GT(a.max_relative_error, 1e-8);  // O(h^2) with h = 1.2e-3
  EXPECT_LT(b.max_relative_error, 1e-3 * a.max_relative_error);
}

TEST(JacobianCheck, WrongEntryIsFoundAndNamed) {
  const Vector x = Vector3(0.3, -1.2, 0.7);
  Matrix J = smoothJacobian(x);
  J(1, 2) *= 1.001;
  const auto result = checkJacobian(smoothFunction, x, J);
  EXPECT_NEAR(result.max_relative_error, 1e-3 / 1.001, 1e-8);
  EXPECT_EQ(result.worst_row, 1);
  EXPECT_EQ(result.worst_col, 2);
  EXPECT_FALSE(result.passed(1e-7));
  EXPECT_NE(result.describe().find("at (1, 2)"), std::string::npos) << result.describe();
}

TEST(JacobianCheck, NonFiniteAnalyticEntryFails) {
  const Vector x = Vector3(0.3, -1.2, 0.7);
  Matrix J = smoothJacobian(x);
  J(0, 0) = std::nan("");
  EXPECT_TRUE(std::isinf(checkJacobian(smoothFunction, x, J).max_relative_error));
}

TEST(JacobianCheck, ShapeMismatchThrows) {
  EXPECT_THROW(checkJacobian(smoothFunction, Vector3(0, 0, 0), Matrix::Zero(2, 3)),
               std::invalid_argument);
}

/// A two-node model with one contact (node 0) and one free node whose position is a smooth
/// function of the contact's: q1 = r1 + c + 0.1 sin(10 c) (component-wise), c the contact's
/// displacement from rest. Step and static solves coincide; velocities are q / dt.
class TwoNodeModel : public test_support::StateHoldingModel {
 public:
  explicit TwoNodeModel(bool wrong_jacobian = false)
      : StateHoldingModel(twoNodes(), {}, 0.01), wrong_(wrong_jacobian) {
    contacts_ = {0};
  }
  SolveReport step(const Vector& action) override { return solveStatic(action); }
  SolveReport solveStatic(const Vector& action) override {
    const Vector c = q_.head(2) + action - mesh_.rest.head(2);
    q_.head(2) = mesh_.rest.head(2) + c;
    q_.tail(2) = mesh_.rest.tail(2) + c + 0.1 * (10.0 * c).array().sin().matrix();
    return {};
  }
  SolveReport jacobian(JacobianMode, Matrix& J) override {
    const Vector c = q_.head(2) - mesh_.rest.head(2);
    J = Matrix::Zero(4, 2);
    J.topRows(2).setIdentity();
    for (int k = 0; k < 2; ++k) J(2 + k, k) = 1.0 + std::cos(10.0 * c[k]) * (wrong_ ? 1.01 : 1.0);
    return {};
  }
  SolveReport vectorJacobianProduct(JacobianMode mode, const Vector& dL_dq,
                                    Vector& dL_da) override {
    Matrix J;
    jacobian(mode, J);
    dL_da = J.transpose() * dL_dq;
    return {};
  }
  void strain(StrainMeasure, Vector& per_element, SparseMatrix*) const override {
    per_element.resize(0);
  }
  double totalStrainEnergy() const override { return 0.0; }

 private:
  static Mesh twoNodes() {
    Mesh mesh;
    mesh.dimension = 2;
    mesh.rest = Eigen::Vector4d(0.0, 0.0, 0.01, 0.0);
    mesh.elements.resize(0, 3);
    return mesh;
  }
  bool wrong_;
};

TEST(JacobianCheck, ModelStepJacobianAndStateAfterwards) {
  TwoNodeModel model;
  model.solveStatic(Vector2(0.01, -0.02));  // a deformed start
  const Vector action = Vector2(0.003, 0.004);
  testing::JacobianCheckOptions options;
  options.absolute_step = 1e-6;
  const auto result = checkModelJacobian(model, action, JacobianMode::Step, options);
  EXPECT_LE(result.max_relative_error, 1e-8) << result.describe();
  // The model holds the state reached by the unperturbed action.
  EXPECT_NEAR(model.positions()[0], 0.013, 1e-15);
  EXPECT_NEAR(model.positions()[1], -0.016, 1e-15);
}

TEST(JacobianCheck, ModelWithWrongJacobianFails) {
  TwoNodeModel model(true);
  const auto result = checkModelJacobian(model, Vector2(0.003, 0.004), JacobianMode::Static);
  EXPECT_GT(result.max_relative_error, 1e-3) << result.describe();
  EXPECT_GE(result.worst_row, 2);  // a free node's row
}

TEST(JacobianCheck, VectorJacobianProductAgreesWithJacobian) {
  TwoNodeModel model;
  model.solveStatic(Vector2(0.01, -0.02));
  const auto result =
      checkVectorJacobianProduct(model, JacobianMode::Step, Eigen::Vector4d(0.1, -0.2, 0.3, 0.4));
  EXPECT_LE(result.max_relative_error, 1e-14) << result.describe();
}

}  // namespace
}  // namespace softafford::test
