// Cook's membrane (vertices (0,0), (48,44), (48,60), (0,44); left edge clamped; uniform
// vertical shear on the right edge, total force 1) against published values (physics.md
// sec. 4), on structured meshes of n x n cells, two linear triangles each.
//
// Which point and which plane assumption each reference belongs to (checked here):
// - Linear, plane stress, E = 1, nu = 1/3, thickness 1: 23.96 is u_y at the MIDPOINT of the
//   loaded edge, (48, 52) (FinEtools cookstress.m: convutip = 23.97 at Mid_edge = [48, 52]).
//   The converged u_y at the corner (48, 60) is about 25.2 (this code: 24.96 / 25.09 on
//   64x64 / 128x128 cells, still rising), so "23.96 at (48, 60)" cannot both hold.
// - Linear, E = 70, nu = 1/3, traction 6.25 (total 100): u_y(48, 60) = 32.27 (CalculiX,
//   CoFEA; also Code_Aster 32.20, Elmer 32.28) is the PLANE STRAIN corner value: scaled by
//   F / (E t) = 100/70 it is 22.59 in the units of the first case.
// - Compressible neo-Hookean (deal.II code gallery, Quasi_static_Finite_strain_Compressible_
//   Elasticity): mu = 422.5 kPa, nu = 0.3, mm geometry (scale 1e-3 m), thickness 1 mm, total
//   force 1 N, energy mu/2 (J^-2/3 I1 - 3) + kappa/4 (J^2 - 1 - 2 ln J): u_y(48, 60) = 14.33
//   mm. The README says plane strain, but the code that produced its table never constrained
//   the z faces (the boundary id was chosen by center()[0] instead of center()[2]; dealii/
//   code-gallery issue #89), so the slab one element thick with free faces is effectively
//   PLANE STRESS. Here plane stress gives 14.33 and true plane strain about 13.76.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem_model.hpp"
#include "fem_test_util.hpp"

namespace softafford::fem {
namespace {

using testing::cookLeftEdge;
using testing::cookMembrane;
using testing::cookRightEdge;
using testing::cookTip;

struct CookResult {
  double tip_uy = 0.0;       // u_y(48, 60)
  double mid_edge_uy = 0.0;  // u_y(48, 52)
  SolveReport report;
  std::vector<double> residuals;
};

CookResult solveCook(int n, double scale, const ElasticParameters& elastic) {
  FemSettings settings;
  settings.elastic = elastic;
  settings.fixed = cookLeftEdge(n);
  LoadSpec shear;
  shear.kind = LoadSpec::Kind::TotalForce;
  shear.nodes = cookRightEdge(n);
  shear.value = Vector2(0.0, 1.0);
  settings.loads = {shear};
  FemModel model(cookMembrane(n, scale), settings);
  CookResult result;
  result.report = model.solveStatic(Vector());
  result.residuals = model.residualHistory();
  const Vector u = model.positions() - model.mesh().rest;
  result.tip_uy = u(2 * cookTip(n) + 1);
  result.mid_edge_uy = u(2 * ((n / 2) * (n + 1) + n) + 1);
  return result;
}

ElasticParameters linearCook(PlaneMode plane) {
  ElasticParameters elastic;
  elastic.law = MaterialLaw::Linear;
  elastic.youngs_modulus = 1.0;
  elastic.poisson_ratio = 1.0 / 3.0;
  elastic.thickness = 1.0;
  elastic.plane = plane;
  return elastic;
}

ElasticParameters neoHookeanCook(PlaneMode plane) {
  ElasticParameters elastic;
  elastic.law = MaterialLaw::NeoHookeanIsochoric;
  const double mu = 422.5e3, nu = 0.3;
  elastic.youngs_modulus = 2.0 * mu * (1.0 + nu);
  elastic.poisson_ratio = nu;
  elastic.thickness = 1e-3;
  elastic.plane = plane;
  return elastic;
}

TEST(CookMembrane, LinearPlaneStressMidEdgeWithinHalfAPercentOf2396) {
  const CookResult r = solveCook(64, 1.0, linearCook(PlaneMode::Stress));
  ASSERT_TRUE(r.report.converged) << r.report.message;
  std::printf(
      "linear plane stress 64x64 (8192 triangles): u_y(48,52) = %.4f (ref 23.96), "
      "u_y(48,60) = %.4f\n",
      r.mid_edge_uy, r.tip_uy);
  // Measured 23.903 (-0.24 %: linear triangles converge from below); bound 0.5 %.
  EXPECT_NEAR(r.mid_edge_uy, 23.96, 0.005 * 23.96);
  // Linear triangles converge from below: the corner value on this mesh is already above
  // 23.96, so 23.96 is not the corner value of this problem.
  EXPECT_GT(r.tip_uy, 1.03 * 23.96);
}

TEST(CookMembrane, LinearPlaneStrainCornerWithinHalfAPercentOfCoFea) {
  const CookResult r = solveCook(128, 1.0, linearCook(PlaneMode::Strain));
  ASSERT_TRUE(r.report.converged) << r.report.message;
  const double reference = 32.27 * 70.0 / 100.0;  // CalculiX, scaled to E = 1, F = 1
  std::printf("linear plane strain 128x128: u_y(48,60) = %.4f (ref %.4f)\n", r.tip_uy, reference);
  // Measured 22.517 (-0.32 %); bound 0.5 %.
  EXPECT_NEAR(r.tip_uy, reference, 0.005 * reference);
}

TEST(CookMembrane, LinearSolveTakesOneNewtonStep) {
  const CookResult r = solveCook(16, 1.0, linearCook(PlaneMode::Stress));
  ASSERT_TRUE(r.report.converged);
  EXPECT_LE(r.report.iterations, 2);  // predictor solves it; at most one correction
  EXPECT_LT(r.report.residual, 1e-10);
}

TEST(CookMembrane, NeoHookeanTipWithinPointOnePercentOf1433) {
  const CookResult r = solveCook(64, 1e-3, neoHookeanCook(PlaneMode::Stress));
  ASSERT_TRUE(r.report.converged) << r.report.message;
  std::printf(
      "neo-Hookean (deal.II energy), plane stress 64x64: u_y(48,60) = %.4f mm (ref "
      "14.33), %d iterations\n",
      1e3 * r.tip_uy, r.report.iterations);
  // Measured 14.3257 mm (-0.03 %, within the rounding of the 4-digit reference, 0.035 %);
  // bound 0.1 %.
  EXPECT_NEAR(1e3 * r.tip_uy, 14.33, 0.001 * 14.33);
  // True plane strain is stiffer (reported, and checked to be clearly different).
  const CookResult strain = solveCook(64, 1e-3, neoHookeanCook(PlaneMode::Strain));
  ASSERT_TRUE(strain.report.converged) << strain.report.message;
  std::printf("neo-Hookean (deal.II energy), plane strain 64x64: u_y(48,60) = %.4f mm\n",
              1e3 * strain.tip_uy);
  // Measured 13.7573 mm, 0.960 of plane stress; bound 0.97.
  EXPECT_LT(strain.tip_uy, 0.97 * r.tip_uy);
}

TEST(CookMembrane, NewtonConvergesQuadratically) {
  // Large deformation (tip moves by ~30% of the edge length) in a single load step.
  const CookResult r = solveCook(16, 1e-3, neoHookeanCook(PlaneMode::Stress));
  ASSERT_TRUE(r.report.converged) << r.report.message;
  const std::vector<double>& res = r.residuals;
  ASSERT_GE(res.size(), 3u);
  std::printf("Newton residuals (N):");
  for (double x : res) std::printf(" %.3e", x);
  std::printf("\n");
  EXPECT_LE(res.size(), 10u);
  // Once in the quadratic regime (relative residual < 1e-2), each step at least squares the
  // relative residual (up to a constant), until round-off (~1e-13 relative) is reached.
  const double r0 = res.front();
  int quadratic_steps = 0;
  for (size_t k = 0; k + 1 < res.size(); ++k) {
    const double rk = res[k] / r0, rk1 = res[k + 1] / r0;
    if (rk < 1e-2 && rk1 > 1e-11) {
      EXPECT_LT(rk1, 10.0 * rk * rk) << "step " << k;
      ++quadratic_steps;
    }
  }
  EXPECT_GE(quadratic_steps, 1);
  EXPECT_LT(res.back() / r0, 1e-10);
}

}  // namespace
}  // namespace softafford::fem
