// The row-major triangular solves (triangular_solve.hpp) against CHOLMOD's own solve with the
// same factor: supernodal (tet Hessian) and simplicial (2D Hessian) factors, 1 to 19
// right-hand sides (every chunk width and a partial chunk), on every SIMD path of this CPU.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "cholmod_factor.hpp"
#include "pd_model.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford::pd {
namespace {

// The step-mode Hessian H_ff of a mesh with its bottom fixed, at a deformed state.
Eigen::SparseMatrix<double, Eigen::RowMajor> deformedHessian(const Mesh& mesh) {
  const int d = mesh.dimension, up = d - 1, n = mesh.nodeCount();
  NodeList fixed;
  for (int i = 0; i < n; ++i)
    if (mesh.rest(d * i + up) < 1e-9) fixed.push_back(i);
  PdModel model(mesh, fixed, PdSettings{});
  Eigen::MatrixXd X(n, d);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < d; ++k)  // a stretch and a shear, and 1 % noise
      X(i, k) = mesh.rest(d * i + k) * (1.0 + 0.05 * k + 0.01 * u(rng)) +
                (k == 0 ? 0.1 * mesh.rest(d * i + up) : 0.0);
  return model.system().assembleHessian(SystemMode::Step, X).H;
}

// Max |X_path - X_cholmod| / max |X_cholmod| over all columns, for m right-hand sides.
double worstRelativeDifference(const CholmodFactor& factor, int m, SimdPath path) {
  std::mt19937 rng(11 + m);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd B(factor.rows(), m);
  for (Eigen::Index k = 0; k < B.size(); ++k) B.data()[k] = u(rng);
  Eigen::MatrixXd reference, X;
  CholmodFactor::Workspace workspace;
  factor.solve(B, reference, &workspace, SimdPath::Off);
  factor.solve(B, X, &workspace, path);
  EXPECT_EQ(X.rows(), B.rows());
  EXPECT_EQ(X.cols(), B.cols());
  return (X - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
}

void expectAllPathsEqualCholmod(const Eigen::SparseMatrix<double, Eigen::RowMajor>& H,
                                bool supernodal) {
  CholmodFactor factor;
  ASSERT_TRUE(factor.factorizeSymmetric(H, false)) << factor.error();
  ASSERT_EQ(factor.supernodal(), supernodal);
  for (SimdPath path : {SimdPath::Generic, SimdPath::Avx2, SimdPath::Avx512}) {
    if (!simdPathAvailable(path)) continue;
    for (int m : {1, 3, 4, 5, 6, 8, 9, 12, 16, 17, 19}) {
      // measured: <= 9.6e-16 (supernodal), <= 5.9e-16 (simplicial)
      EXPECT_LE(worstRelativeDifference(factor, m, path), 1e-12)
          << simdPathName(path) << ", " << m << " right-hand sides";
    }
  }
}

TEST(PdTriangularSolve, SupernodalTetFactorEqualsCholmodsSolve) {
  expectAllPathsEqualCholmod(deformedHessian(makeBox(0.08, 0.08, 0.08, 0.01)), true);
}

TEST(PdTriangularSolve, SimplicialTriangleFactorEqualsCholmodsSolve) {
  expectAllPathsEqualCholmod(deformedHessian(makeRectangle(0.1, 0.1, 0.01)), false);
}

// L read in single precision: close to the double solve (to float rounding amplified by the
// conditioning), on every path, but not equal (the copy is really used).
TEST(PdTriangularSolve, SinglePrecisionFactorSolvesCloseToTheDoubleOne) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor> H =
      deformedHessian(makeBox(0.08, 0.08, 0.08, 0.01));
  CholmodFactor factor;
  ASSERT_TRUE(factor.factorizeSymmetric(H, false));
  Eigen::MatrixXd B = Eigen::MatrixXd::Random(H.rows(), 6), reference, X;
  factor.solve(B, reference, nullptr, SimdPath::Off);
  factor.setSinglePrecisionSolves(true);
  for (SimdPath path : {SimdPath::Generic, SimdPath::Avx2, SimdPath::Avx512}) {
    if (!simdPathAvailable(path)) continue;
    factor.solve(B, X, nullptr, path);
    const double difference =
        (X - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
    std::printf("%s: single vs double %.3e\n", simdPathName(path), difference);
    EXPECT_LE(difference, 1e-6) << simdPathName(path);  // measured 7.0e-8 on every path
    EXPECT_GE(difference, 1e-12) << simdPathName(path);
  }
  // CHOLMOD's own solve (path Off) ignores the copy
  factor.solve(B, X, nullptr, SimdPath::Off);
  EXPECT_EQ((X - reference).cwiseAbs().maxCoeff(), 0.0);
}

// Negative control: the solve is of the factored matrix, not of a neighbouring one (a solve
// with the factor of 2 H differs from CHOLMOD's solve with H by the factor 2).
TEST(PdTriangularSolve, ASolveWithAnotherFactorDiffers) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor> H =
      deformedHessian(makeBox(0.08, 0.08, 0.08, 0.01));
  const Eigen::SparseMatrix<double, Eigen::RowMajor> H2 = 2.0 * H;
  CholmodFactor f1, f2;
  ASSERT_TRUE(f1.factorizeSymmetric(H, false));
  ASSERT_TRUE(f2.factorizeSymmetric(H2, false));
  Eigen::MatrixXd B = Eigen::MatrixXd::Ones(H.rows(), 6), X1, X2;
  f1.solve(B, X1, nullptr, SimdPath::Off);
  f2.solve(B, X2, nullptr, bestSimdPath());
  EXPECT_NEAR((X1 - 2.0 * X2).cwiseAbs().maxCoeff() / X1.cwiseAbs().maxCoeff(), 0.0, 1e-12);
  EXPECT_GT((X1 - X2).cwiseAbs().maxCoeff() / X1.cwiseAbs().maxCoeff(), 0.4);
  // and the residual of the new solve is at rounding level
  const Eigen::MatrixXd residual = H2 * X2 - B;
  EXPECT_LE(residual.cwiseAbs().maxCoeff(), 1e-9 * B.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace softafford::pd
