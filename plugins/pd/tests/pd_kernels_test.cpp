// Projections and their derivatives against finite differences; polar decompositions;
// the bending stencil.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <random>

#include "constraint_group.hpp"
#include "mesh_constraints.hpp"
#include "rotation_kernels.hpp"
#include "volume_spectrum.hpp"

namespace softafford::pd {
namespace {

ConstraintGroup group(ProjectionKind kind, int d, int K, double lo = 1.0, double hi = 1.0) {
  ConstraintGroup g;
  g.kind = kind;
  g.dim = d;
  g.cols = K;
  g.nodes_per = K == 1 ? 4 : K + 1;
  g.range_min = lo;
  g.range_max = hi;
  g.rest_norm = {0.3};
  return g;
}

Eigen::MatrixXd randomF(int d, int K, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd F = Eigen::MatrixXd::Identity(d, K);
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < K; ++c) F(r, c) += amplitude * u(rng);
  // a rigid rotation on top, so that rotations are not near the identity
  if (d == 3) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.7 + seed * 0.1, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
    F = R * F;
  } else {
    Eigen::Matrix2d R;
    const double t = 0.9;
    R << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
    F = R * F;
  }
  return F;
}

// max |dP_analytic - dP_fd| / max |dP_fd|
double derivativeError(const ConstraintGroup& g, const Eigen::MatrixXd& F) {
  const int d = static_cast<int>(F.rows()), K = static_cast<int>(F.cols());
  const Eigen::MatrixXd dP = projectionDerivative(g, 0, F, nullptr);
  Eigen::MatrixXd fd(d * K, d * K);
  const double eps = 1e-6;
  for (int m = 0; m < d; ++m)
    for (int n = 0; n < K; ++n) {
      Eigen::MatrixXd Fp = F, Fm = F;
      Fp(m, n) += eps;
      Fm(m, n) -= eps;
      const Eigen::MatrixXd D =
          (projectOne(g, 0, Fp, nullptr) - projectOne(g, 0, Fm, nullptr)) / (2 * eps);
      for (int r = 0; r < d; ++r)
        for (int c = 0; c < K; ++c) fd(r * K + c, m * K + n) = D(r, c);
    }
  return (dP - fd).cwiseAbs().maxCoeff() / std::max(fd.cwiseAbs().maxCoeff(), 1e-12);
}

struct Shape {
  int d, K;
};

TEST(PdKernels, RotationDerivativeMatchesFiniteDifferences) {
  for (Shape s : {Shape{2, 2}, Shape{3, 3}, Shape{3, 2}})
    for (double amplitude : {0.05, 0.3})
      for (unsigned seed = 1; seed <= 3; ++seed) {
        const ConstraintGroup g = group(ProjectionKind::Rotation, s.d, s.K);
        EXPECT_LT(derivativeError(g, randomF(s.d, s.K, amplitude, seed)), 1e-7)
            << s.d << "x" << s.K << " amplitude " << amplitude << " seed " << seed;
      }
}

TEST(PdKernels, VolumeDerivativeMatchesFiniteDifferences) {
  for (Shape s : {Shape{2, 2}, Shape{3, 3}, Shape{3, 2}})
    for (auto [lo, hi] : {std::pair{1.0, 1.0}, std::pair{0.95, 1.05}})
      for (unsigned seed = 1; seed <= 3; ++seed) {
        const ConstraintGroup g = group(ProjectionKind::Volume, s.d, s.K, lo, hi);
        const Eigen::MatrixXd F = randomF(s.d, s.K, 0.25, seed);
        EXPECT_LT(derivativeError(g, F), 1e-7)
            << s.d << "x" << s.K << " range [" << lo << ", " << hi << "] seed " << seed;
      }
}

// Past det F 3, below half the product (volume_spectrum.hpp's exact path): on the minus root
// of the smallest singular value and on the plus roots, F = rotation diag(s) rotation, fused
// and volume alone. The derivative jumps where the closest point switches roots; these
// stretches are far from it (the plus-roots stretches have one KKT point).
TEST(PdKernels, VolumeDerivativeMatchesFiniteDifferencesPastDetThree) {
  struct Stretch {
    int d, K;
    Eigen::Vector3d s;
    bool minus;
  };
  for (const Stretch& c :
       {Stretch{2, 2, {4.0, 1.0, 0.0}, true}, Stretch{2, 2, {1.8, 1.78, 0.0}, false},
        Stretch{3, 3, {3.0, 1.3, 1.2}, true}, Stretch{3, 3, {1.6, 1.55, 1.5}, false},
        Stretch{3, 2, {4.0, 1.0, 0.0}, true}, Stretch{3, 2, {1.8, 1.78, 0.0}, false}}) {
    const Eigen::MatrixXd Q = randomF(c.d, c.d, 0.0, 3);  // rotations
    const Eigen::MatrixXd W = randomF(c.K, c.K, 0.0, 5);
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(c.d, c.K);
    for (int k = 0; k < c.K; ++k) S(k, k) = c.s(k);
    const Eigen::MatrixXd F = Q * S * W;
    const double det = c.s.head(c.K).prod();
    ASSERT_GT(det, 3.0);
    ASSERT_FALSE(plusRootsAreExact(det, 1.0));
    if (c.K == 2)
      EXPECT_EQ(volumeSpectrum<2>(c.s.head<2>(), 1.0, 1.0, false).minus >= 0, c.minus);
    else
      EXPECT_EQ(volumeSpectrum<3>(c.s, 1.0, 1.0, false).minus >= 0, c.minus);
    ConstraintGroup volume = group(ProjectionKind::Volume, c.d, c.K);
    ConstraintGroup fused = group(ProjectionKind::Rotation, c.d, c.K);
    fused.weight = {3.0};
    fused.volume_weight = {2.0};
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(projectOne(volume, 0, F, nullptr));
    EXPECT_NEAR(svd.singularValues().prod(), 1.0, 1e-13);
    for (const ConstraintGroup* g : {&volume, &fused}) {
      const double error = derivativeError(*g, F);
      std::printf("%dx%d s %s%s: %.2e\n", c.d, c.K, c.minus ? "minus" : "plus",
                  g == &fused ? " fused" : "", error);
      EXPECT_LT(error, 1e-7)  // measured <= 1.2e-9 (as the test above: bound 1e-7)
          << c.d << "x" << c.K << " s " << c.s.transpose() << (g == &fused ? " fused" : "");
    }
  }
}

// A rotation group with a fused volume term (strain weight 1, volume weight 2): the one
// projection is the weighted mean of the two, and its derivative matches differences.
TEST(PdKernels, FusedStrainAndVolumeIsTheWeightedMeanOfBoth) {
  for (Shape s : {Shape{2, 2}, Shape{3, 3}, Shape{3, 2}})
    for (auto [lo, hi] : {std::pair{1.0, 1.0}, std::pair{0.95, 1.05}})
      for (unsigned seed = 1; seed <= 3; ++seed) {
        ConstraintGroup fused = group(ProjectionKind::Rotation, s.d, s.K, lo, hi);
        fused.weight = {3.0};
        fused.volume_weight = {2.0};
        const ConstraintGroup rotation = group(ProjectionKind::Rotation, s.d, s.K);
        const ConstraintGroup volume = group(ProjectionKind::Volume, s.d, s.K, lo, hi);
        const Eigen::MatrixXd F = randomF(s.d, s.K, 0.25, seed);
        const Eigen::MatrixXd expected =
            (projectOne(rotation, 0, F, nullptr) + 2.0 * projectOne(volume, 0, F, nullptr)) / 3.0;
        EXPECT_LT((projectOne(fused, 0, F, nullptr) - expected).norm(), 1e-13);
        EXPECT_LT(derivativeError(fused, F), 1e-7)
            << s.d << "x" << s.K << " range [" << lo << ", " << hi << "] seed " << seed;
      }
}

TEST(PdKernels, VolumeDerivativeOnTheManifoldIsTheTangentProjector) {
  // F with det F = 1 exactly: range [1, 1] must not give the identity.
  const ConstraintGroup g = group(ProjectionKind::Volume, 2, 2);
  Eigen::MatrixXd F(2, 2);
  F << 2.0, 0.0, 0.0, 0.5;
  EXPECT_LT(derivativeError(g, F), 1e-7);
  const Eigen::MatrixXd dP = projectionDerivative(g, 0, F, nullptr);
  EXPECT_NEAR((dP - Eigen::MatrixXd::Identity(4, 4)).norm(), 1.0, 1e-9);  // rank-1 deficit
}

TEST(PdKernels, VolumeProjectionIsTheClosestPointOnTheManifold) {
  for (Shape s : {Shape{2, 2}, Shape{3, 3}, Shape{3, 2}}) {
    const ConstraintGroup g = group(ProjectionKind::Volume, s.d, s.K, 1.0, 1.0);
    const Eigen::MatrixXd F = randomF(s.d, s.K, 0.3, 7);
    const Eigen::MatrixXd P = projectOne(g, 0, F, nullptr);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(P);
    EXPECT_NEAR(svd.singularValues().prod(), 1.0, 1e-12);
    // Optimality: no nearby point of the manifold is closer (random tangent perturbations).
    std::mt19937 rng(3);
    std::normal_distribution<double> n01;
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd Q = P;
      for (int k = 0; k < Q.size(); ++k) Q(k) += 1e-3 * n01(rng);
      const Eigen::JacobiSVD<Eigen::MatrixXd> sq(Q, Eigen::ComputeThinU | Eigen::ComputeThinV);
      Eigen::VectorXd sv = sq.singularValues();
      sv *= std::pow(1.0 / sv.prod(), 1.0 / sv.size());  // back onto prod = 1
      Q = sq.matrixU() * sv.asDiagonal() * sq.matrixV().transpose();
      EXPECT_GE((F - Q).norm(), (F - P).norm() - 1e-12);
    }
  }
}

TEST(PdKernels, BendingDerivativeMatchesFiniteDifferences) {
  const ConstraintGroup g = group(ProjectionKind::Bending, 3, 1);
  Eigen::MatrixXd e(3, 1);
  e << 0.1, -0.2, 0.25;
  EXPECT_LT(derivativeError(g, e), 1e-7);
}

TEST(PdKernels, PolarDecompositionsAreProperAndSymmetric) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::Matrix3d F = randomF(3, 3, 0.4, seed);
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    const Mat3 R = polarRotation3(F, q);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-12);
    const Mat3 S = R.transpose() * F;
    EXPECT_LT((S - S.transpose()).norm(), 1e-12 * F.norm());
    // The same from a warm start far away.
    Eigen::Quaterniond far(Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitZ()));
    EXPECT_LT((polarRotation3(F, far) - R).norm(), 1e-12);
    const Svd3 svd = signedSvd3(F, R);
    EXPECT_LT((svd.U * svd.s.asDiagonal() * svd.V.transpose() - F).norm(), 1e-12);
  }
  // An inverted tet: the rotation stays proper, the last signed singular value is negative.
  Mat3 F = Mat3::Identity();
  F(2, 2) = -0.5;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const Mat3 R = polarRotation3(F, q);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  const Svd3 svd = signedSvd3(F, R);
  EXPECT_NEAR(svd.s(2), -0.5, 1e-12);
  // 2x2 and 3x2
  const Mat2 F2 = randomF(2, 2, 0.4, 2);
  const Svd2 s2 = signedSvd2(F2);
  EXPECT_LT((s2.U * s2.s.asDiagonal() * s2.V.transpose() - F2).norm(), 1e-13);
  // The half-angle branches of V (no trigonometry): each quadrant of 2 phi, the branch point
  // (a stretch along y: 2 phi = pi), an isotropic and an inverted F. U, V proper rotations,
  // s sorted descending.
  const double deg = 3.14159265358979323846 / 180.0;
  const auto mat2 = [](double a, double b, double c, double d) {
    Mat2 m;
    m << a, b, c, d;
    return m;
  };
  for (const Mat2& F :
       {mat2(1.2, 0.1, 0.1, 0.9), mat2(0.9, 0.1, 0.1, 1.2), mat2(0.9, -0.1, -0.1, 1.2),
        mat2(1.2, -0.1, -0.1, 0.9), mat2(1.0, 0.0, 0.0, 1.3), Mat2(1.1 * Mat2::Identity()),
        mat2(-0.5, 0.0, 0.0, 1.0),
        Mat2(Eigen::Rotation2Dd(40 * deg).toRotationMatrix() *
             Eigen::Vector2d(1.3, 0.8).asDiagonal() *
             Eigen::Rotation2Dd(-110 * deg).toRotationMatrix())}) {
    const Svd2 svd = signedSvd2(F);
    EXPECT_LT((svd.U * svd.s.asDiagonal() * svd.V.transpose() - F).norm(), 1e-14) << F;
    EXPECT_LT((svd.V.transpose() * svd.V - Mat2::Identity()).norm(), 1e-15) << F;
    EXPECT_NEAR(svd.V.determinant(), 1.0, 1e-15) << F;
    EXPECT_NEAR(svd.U.determinant(), 1.0, 1e-15) << F;
    EXPECT_GE(svd.s(0), svd.s(1)) << F;
    EXPECT_GE(svd.V(0, 0), 0.0) << F;  // phi in (-pi/2, pi/2]
    // Against Eigen's SVD (magnitudes; the sign goes to the last value when det F < 0).
    const Eigen::Vector2d reference = Eigen::JacobiSVD<Mat2>(F).singularValues();
    EXPECT_NEAR(svd.s(0), reference(0), 1e-14) << F;
    EXPECT_NEAR(std::abs(svd.s(1)), reference(1), 1e-14) << F;
    EXPECT_EQ(svd.s(1) < 0.0, F.determinant() < 0.0) << F;
  }
  const Mat32 F32 = randomF(3, 2, 0.4, 2);
  const Svd32 s32 = svd32(F32);
  EXPECT_LT((s32.U * s32.s.asDiagonal() * s32.V.transpose() - F32).norm(), 1e-13);
  EXPECT_NEAR(s32.normal.dot(s32.U.col(0)), 0.0, 1e-13);
}

// The warm-started Jacobi eigensolver of the volume term, against Eigen's QR-based solver:
// random symmetric matrices from a cold and from a nearby warm start, and repeated
// eigenvalues (the rest state S = I and a double eigenvalue).
TEST(PdKernels, JacobiEigenDecompositionIsExactAndWarmStartsAreCheap) {
  auto check = [](const Mat3& S, Eigen::Quaterniond& warm, const char* what) {
    Mat3 V;
    Eigen::Vector3d lambda;
    ASSERT_TRUE(symmetricEigen3(S, warm, V, lambda)) << what;
    const double scale = std::max(S.norm(), 1e-300);
    EXPECT_LT((V * lambda.asDiagonal() * V.transpose() - S).norm() / scale, 1e-14) << what;
    EXPECT_LT((V.transpose() * V - Mat3::Identity()).norm(), 1e-14) << what;
    EXPECT_NEAR(V.determinant(), 1.0, 1e-14) << what;
    Eigen::Vector3d sorted = lambda;
    std::sort(sorted.data(), sorted.data() + 3);
    const Eigen::Vector3d expected = Eigen::SelfAdjointEigenSolver<Mat3>(S).eigenvalues();
    EXPECT_LT((sorted - expected).norm() / scale, 1e-14) << what;
  };
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Mat3 F = randomF(3, 3, 0.5, seed);
    const Mat3 S = 0.5 * (F + F.transpose());
    Eigen::Quaterniond warm = Eigen::Quaterniond::Identity();
    check(S, warm, "cold");
    std::mt19937 rng(seed + 100);
    std::uniform_real_distribution<double> u(-1e-3, 1e-3);
    Mat3 dS;
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c) dS(r, c) = dS(c, r) = u(rng);
    check(S + dS, warm, "warm");
  }
  Eigen::Quaterniond warm(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  check(Mat3::Identity(), warm, "identity");
  check(Eigen::Vector3d(1.0, 1.0, 2.0).asDiagonal().toDenseMatrix(), warm, "double eigenvalue");
  check(Mat3::Zero(), warm, "zero");
}

TEST(PdKernels, HingeStencilVanishesOnPlanarHinges) {
  const Eigen::Vector3d x0(0, 0, 0), x1(1.0, 0.1, 0), x2(0.3, 0.9, 0), x3(0.6, -0.8, 0);
  const Eigen::Vector4d c = hingeStencil(x0, x1, x2, x3);
  EXPECT_NEAR(c.sum(), 0.0, 1e-14);
  // any affine image of a planar hinge is flat: the curvature vector vanishes
  Eigen::Matrix3d A;
  A << 1.2, 0.3, -0.1, 0.2, 0.8, 0.4, -0.3, 0.5, 1.1;
  const Eigen::Vector3d t(0.1, 0.2, 0.3);
  const Eigen::Vector3d e =
      c(0) * (A * x0 + t) + c(1) * (A * x1 + t) + c(2) * (A * x2 + t) + c(3) * (A * x3 + t);
  EXPECT_LT(e.norm(), 1e-13);
  // a folded hinge is not
  const Eigen::Vector3d x3_up(0.6, -0.8, 0.3);
  const Eigen::Vector3d folded = c(0) * x0 + c(1) * x1 + c(2) * x2 + c(3) * x3_up;
  EXPECT_GT(folded.norm(), 0.1);
}

}  // namespace
}  // namespace softafford::pd
