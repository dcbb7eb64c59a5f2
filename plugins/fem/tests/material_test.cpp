// Constitutive laws: stress = d(energy)/dF and tangent = d(stress)/dF by central differences,
// rest state, rotation invariance, and the plane-stress reduction of the linear law.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "fem_material.hpp"
#include "fem_planar.hpp"

namespace softafford::fem {
namespace {

constexpr double kYoung = 1e4, kPoisson = 0.4;  // Pa, -
const Lame kLame = Lame::fromYoungPoisson(kYoung, kPoisson);
constexpr MaterialLaw kLaws[] = {MaterialLaw::NeoHookean, MaterialLaw::NeoHookeanIsochoric,
                                 MaterialLaw::Corotational, MaterialLaw::Linear};

Matrix3 sampleF() {
  Matrix3 F;
  F << 1.10, 0.20, -0.05, -0.10, 0.95, 0.15, 0.07, -0.12, 1.20;
  return F;
}

class Laws : public ::testing::TestWithParam<MaterialLaw> {};

TEST_P(Laws, StressIsTheEnergyGradientAndTangentTheStressGradient3D) {
  const MaterialLaw law = GetParam();
  const Matrix3 F = sampleF();
  StressResponse3 r;
  ASSERT_TRUE(evaluateMaterial3(law, kLame, F, true, r));
  const double h = 1e-6;
  double worst_stress = 0.0, worst_tangent = 0.0;
  for (int k = 0; k < 9; ++k) {
    Matrix3 Fp = F, Fm = F;
    Fp(k % 3, k / 3) += h;
    Fm(k % 3, k / 3) -= h;
    StressResponse3 rp, rm;
    ASSERT_TRUE(evaluateMaterial3(law, kLame, Fp, false, rp));
    ASSERT_TRUE(evaluateMaterial3(law, kLame, Fm, false, rm));
    const double dpsi = (rp.energy - rm.energy) / (2 * h);
    worst_stress = std::max(worst_stress, std::abs(dpsi - r.stress(k % 3, k / 3)));
    const Matrix3 dP = (rp.stress - rm.stress) / (2 * h);
    const Eigen::Map<const Eigen::Matrix<double, 9, 1>> column(dP.data());
    worst_tangent = std::max(worst_tangent, (column - r.tangent.col(k)).cwiseAbs().maxCoeff());
  }
  const double scale = r.stress.norm() + kLame.mu;
  EXPECT_LT(worst_stress / scale, 1e-7) << materialLawName(law);
  EXPECT_LT(worst_tangent / r.tangent.norm(), 1e-7) << materialLawName(law);
  // Symmetric tangent (hyperelastic).
  EXPECT_LT((r.tangent - r.tangent.transpose()).norm() / r.tangent.norm(), 1e-12);
}

TEST_P(Laws, PlanarReductionsAreConsistent) {
  const MaterialLaw law = GetParam();
  Matrix2 F;
  F << 1.15, 0.10, -0.08, 0.92;
  for (PlaneMode mode : {PlaneMode::Strain, PlaneMode::Stress}) {
    StressResponse2 r;
    ASSERT_TRUE(evaluateMaterial2(law, kLame, mode, F, true, r));
    const double h = 1e-6;
    for (int k = 0; k < 4; ++k) {
      Matrix2 Fp = F, Fm = F;
      Fp(k % 2, k / 2) += h;
      Fm(k % 2, k / 2) -= h;
      StressResponse2 rp, rm;
      ASSERT_TRUE(evaluateMaterial2(law, kLame, mode, Fp, false, rp));
      ASSERT_TRUE(evaluateMaterial2(law, kLame, mode, Fm, false, rm));
      EXPECT_NEAR((rp.energy - rm.energy) / (2 * h), r.stress(k % 2, k / 2),
                  1e-7 * (r.stress.norm() + kLame.mu))
          << materialLawName(law) << " plane " << planeModeName(mode) << " k=" << k;
      const Matrix2 dP = (rp.stress - rm.stress) / (2 * h);
      const Eigen::Map<const Eigen::Vector4d> column(dP.data());
      EXPECT_LT((column - r.tangent.col(k)).norm(), 1e-6 * r.tangent.norm())
          << materialLawName(law) << " plane " << planeModeName(mode) << " k=" << k;
    }
    if (mode == PlaneMode::Stress) {
      EXPECT_NE(r.out_of_plane_stretch, 1.0);
    }
  }
}

/// Hooke's isotropic elasticity tensor in E and nu (not the code's Lame parameters), as the
/// 9 x 9 matrix of dP/dF at rest in the layout of StressResponse3::tangent (entry (r, k) is
/// dP(r % 3, r / 3) / dF(k % 3, k / 3)):
///   C_ijkl = E / (1 + nu) (nu / (1 - 2 nu) d_ij d_kl + (d_ik d_jl + d_il d_jk) / 2).
Eigen::Matrix<double, 9, 9> hookeTensor(double E, double nu) {
  auto delta = [](int a, int b) { return a == b ? 1.0 : 0.0; };
  Eigen::Matrix<double, 9, 9> C;
  for (int r = 0; r < 9; ++r)
    for (int k = 0; k < 9; ++k) {
      const int i = r % 3, j = r / 3, m = k % 3, n = k / 3;
      C(r, k) = E / (1.0 + nu) *
                (nu / (1.0 - 2.0 * nu) * delta(i, j) * delta(m, n) +
                 0.5 * (delta(i, m) * delta(j, n) + delta(i, n) * delta(j, m)));
    }
  return C;
}

TEST_P(Laws, RestIsStressFreeAndTheSmallStrainLimitIsHooke) {
  const MaterialLaw law = GetParam();
  StressResponse3 r;
  ASSERT_TRUE(evaluateMaterial3(law, kLame, Matrix3::Identity(), true, r));
  EXPECT_NEAR(r.energy, 0.0, 1e-12 * kLame.mu);
  EXPECT_LT(r.stress.norm(), 1e-12 * kLame.mu);
  // Every law linearises at rest to Hooke's law of the same E and nu: measured 1.2e-16
  // relative (round-off) for every law, bound 1e-14.
  const Eigen::Matrix<double, 9, 9> hooke = hookeTensor(kYoung, kPoisson);
  EXPECT_LT((r.tangent - hooke).norm(), 1e-14 * hooke.norm()) << materialLawName(law);
  // Negative control: against the tensor of nu = 0.401 (lambda 1.7 % larger) the same
  // comparison is off by 9.6e-3 relative.
  EXPECT_GT((r.tangent - hookeTensor(kYoung, 0.401)).norm(), 1e-3 * hooke.norm());
}

TEST(Material, NonlinearLawsAreRotationInvariant) {
  const Matrix3 R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  for (MaterialLaw law :
       {MaterialLaw::NeoHookean, MaterialLaw::NeoHookeanIsochoric, MaterialLaw::Corotational}) {
    StressResponse3 a, b;
    ASSERT_TRUE(evaluateMaterial3(law, kLame, sampleF(), false, a));
    ASSERT_TRUE(evaluateMaterial3(law, kLame, R * sampleF(), false, b));
    EXPECT_NEAR(a.energy, b.energy, 1e-12 * std::abs(a.energy)) << materialLawName(law);
    EXPECT_LT((R * a.stress - b.stress).norm(), 1e-10 * a.stress.norm()) << materialLawName(law);
  }
}

INSTANTIATE_TEST_SUITE_P(Fem, Laws, ::testing::ValuesIn(kLaws),
                         [](const auto& info) { return std::string(materialLawName(info.param)); });

TEST(Material, PlaneStressLinearUsesTheReducedLameModulus) {
  Matrix2 F;
  F << 1.001, 0.0004, 0.0002, 0.9995;
  StressResponse2 r;
  ASSERT_TRUE(evaluateMaterial2(MaterialLaw::Linear, kLame, PlaneMode::Stress, F, true, r));
  const double lambda_star = 2 * kLame.mu * kLame.lambda / (kLame.lambda + 2 * kLame.mu);
  const Matrix2 eps = 0.5 * (F + F.transpose()) - Matrix2::Identity();
  const Matrix2 expected = 2 * kLame.mu * eps + lambda_star * eps.trace() * Matrix2::Identity();
  EXPECT_LT((r.stress - expected).norm(), 1e-10 * expected.norm());
  // Out-of-plane strain eps33 = -lambda tr(eps) / (lambda + 2 mu).
  EXPECT_NEAR(r.out_of_plane_stretch - 1.0,
              -kLame.lambda * eps.trace() / (kLame.lambda + 2 * kLame.mu), 1e-12);
}

TEST(Material, NeoHookeanRejectsInvertedElements) {
  Matrix3 F = Matrix3::Identity();
  F(2, 2) = -0.5;
  StressResponse3 r;
  EXPECT_FALSE(evaluateMaterial3(MaterialLaw::NeoHookean, kLame, F, true, r));
  EXPECT_TRUE(std::isinf(r.energy));
  EXPECT_FALSE(evaluateMaterial3(MaterialLaw::NeoHookeanIsochoric, kLame, F, true, r));
}

TEST(Material, LawNamesRoundTrip) {
  for (MaterialLaw law : kLaws) EXPECT_EQ(*materialLawFromName(materialLawName(law)), law);
  EXPECT_FALSE(materialLawFromName("hooke").has_value());
}

}  // namespace
}  // namespace softafford::fem
