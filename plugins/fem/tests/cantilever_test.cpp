// A slender cantilever of tetrahedra under its own weight, clamped at x = 0, against
// Euler-Bernoulli beam theory: tip deflection rho g A L^4 / (8 E I) (physics.md sec. 4).
// Beam 1 x 0.1 x 0.1 m, E = 1e9 Pa, nu = 0 (no clamping Poisson effect), rho = 1000 kg/m^3:
// deflection 1.47e-3 m = 0.15% of L, so every law must agree with linear beam theory.
// Linear tets lock in bending: 80 x 8 x 8 cells (30720 tets, 8 elements across) give a ratio
// of 0.956 (Timoshenko shear would add +1% at L/h = 10); 2 elements across give 0.51.
#include <gtest/gtest.h>

#include <cstdio>

#include "fem_model.hpp"
#include "fem_test_util.hpp"

namespace softafford::fem {
namespace {

struct BeamResult {
  double tip_deflection = 0.0;  // mean z-displacement of the tip face, m (downwards > 0)
  SolveReport report;
};

BeamResult cantilever(MaterialLaw law, int cells_across, double poisson) {
  const double L = 1.0, a = 0.1;
  const int nx = 10 * cells_across;
  const Mesh mesh = testing::boxOfTets(L, a, a, nx, cells_across, cells_across);
  FemSettings settings;
  settings.elastic.law = law;
  settings.elastic.youngs_modulus = 1e9;
  settings.elastic.poisson_ratio = poisson;
  settings.elastic.density = 1000.0;
  settings.gravity = Vector3(0.0, 0.0, -9.81);
  for (int i = 0; i < mesh.nodeCount(); ++i)
    if (mesh.rest(3 * i) < 1e-12) settings.fixed.push_back(i);
  FemModel model(mesh, settings);
  BeamResult result;
  result.report = model.solveStatic(Vector());
  int tip_nodes = 0;
  for (int i = 0; i < mesh.nodeCount(); ++i)
    if (mesh.rest(3 * i) > L - 1e-12) {
      result.tip_deflection -= model.positions()(3 * i + 2) - mesh.rest(3 * i + 2);
      ++tip_nodes;
    }
  result.tip_deflection /= tip_nodes;
  return result;
}

double eulerBernoulli() {
  const double L = 1.0, a = 0.1, E = 1e9, rho = 1000.0, g = 9.81;
  const double A = a * a, I = a * a * a * a / 12.0;
  return rho * g * A * L * L * L * L / (8.0 * E * I);
}

TEST(Cantilever, TipDeflectionUnderGravityWithinFivePercentOfEulerBernoulli) {
  const double reference = eulerBernoulli();
  for (MaterialLaw law : {MaterialLaw::Linear, MaterialLaw::NeoHookean}) {
    const BeamResult r = cantilever(law, 8, 0.0);
    ASSERT_TRUE(r.report.converged) << r.report.message;
    std::printf(
        "cantilever 80x8x8 cells (%s): tip %.5e m, Euler-Bernoulli %.5e m, ratio %.4f, "
        "%d iterations\n",
        materialLawName(law), r.tip_deflection, reference, r.tip_deflection / reference,
        r.report.iterations);
    EXPECT_NEAR(r.tip_deflection, reference, 0.05 * reference) << materialLawName(law);
  }
}

TEST(Cantilever, CoarseLinearTetsLockInBending) {
  // The reason for the fine mesh above: 2 elements across are far too stiff.
  const BeamResult r = cantilever(MaterialLaw::Linear, 2, 0.3);
  ASSERT_TRUE(r.report.converged);
  std::printf("cantilever 20x2x2 cells: ratio %.4f\n", r.tip_deflection / eulerBernoulli());
  EXPECT_LT(r.tip_deflection, 0.9 * eulerBernoulli());
}

}  // namespace
}  // namespace softafford::fem
