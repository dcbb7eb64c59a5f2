// A bar in uniaxial tension with free lateral faces, nu = 0.3: the exact solution of
// linear elasticity, written in E and nu, against the fem model (physics.md sec. 4).
//
// Bar [0, L] x [0, a] (x [0, a]) of linear elements. The end x = 0 is held (contacts) at the
// positions of the exact solution, the end x = L carries the dead load sigma A along x, the
// lateral faces are free. For the axial strain eps = sigma / E' the exact displacement is
//   u = (eps x, -nu' eps (y - a/2), -nu' eps (z - a/2)),
// with, in 3D and plane stress, E' = E and nu' = nu, and in plane strain E' = E / (1 - nu^2)
// and nu' = nu / (1 - nu). The field is linear, so linear elements hold it exactly: the
// nodal displacements of the linear law agree to round-off. Unlike the cantilevers (nu = 0)
// this depends on lambda: a model with the wrong nu, or one 10 % too soft, is off by
// 3e-3 or 1e-1 of the largest displacement (the negative controls below).
#include <gtest/gtest.h>

#include <cstdio>

#include "fem_model.hpp"
#include "fem_test_util.hpp"

namespace softafford::fem {
namespace {

constexpr double kLength = 0.1, kWidth = 0.02;  // m
constexpr double kYoung = 5e3, kPoisson = 0.3;  // Pa, -
constexpr double kThickness = 0.01;             // m, planar meshes

enum class BarKind { Solid, PlaneStress, PlaneStrain };

struct BarResult {
  double max_error = 0.0;         // max_i |u_i - u_exact,i|, m
  double max_displacement = 0.0;  // max_i |u_exact,i|, m
  SolveReport report;
  double relativeError() const { return max_error / max_displacement; }
};

// Solves the bar with the model's material (law, E, nu) and compares it with the exact
// solution for the reference's E and nu.
BarResult solveBar(BarKind setup, MaterialLaw law, double model_young, double model_poisson,
                   double strain) {
  const bool solid = setup == BarKind::Solid;
  const Mesh mesh = solid ? testing::boxOfTets(kLength, kWidth, kWidth, 10, 2, 2)
                          : testing::rectangle(kLength, kWidth, 10, 2);
  const int d = mesh.dimension;
  // The exact solution (reference E and nu).
  const double nu = setup == BarKind::PlaneStrain ? kPoisson / (1.0 - kPoisson) : kPoisson;
  const double young =
      setup == BarKind::PlaneStrain ? kYoung / (1.0 - kPoisson * kPoisson) : kYoung;
  auto exact = [&](int node) {
    Vector u = -nu * strain * (mesh.node(node).array() - 0.5 * kWidth).matrix();
    u(0) = strain * mesh.rest(d * node);
    return u;
  };

  FemSettings settings;
  settings.elastic.law = law;
  settings.elastic.youngs_modulus = model_young;
  settings.elastic.poisson_ratio = model_poisson;
  settings.elastic.thickness = kThickness;
  settings.elastic.plane = setup == BarKind::PlaneStress ? PlaneMode::Stress : PlaneMode::Strain;
  settings.mode = StepMode::QuasiStatic;
  NodeList held, loaded;
  for (int i = 0; i < mesh.nodeCount(); ++i) {
    if (mesh.rest(d * i) < 1e-12) held.push_back(i);
    if (mesh.rest(d * i) > kLength - 1e-12) loaded.push_back(i);
  }
  LoadSpec pull;
  pull.kind = LoadSpec::Kind::TotalForce;
  pull.nodes = loaded;
  pull.value = Vector::Zero(d);
  pull.value(0) = young * strain * kWidth * (solid ? kWidth : kThickness);  // sigma A, N
  settings.loads = {pull};
  FemModel model(mesh, settings);
  model.setContacts(held);
  Vector action(d * held.size());
  for (std::size_t j = 0; j < held.size(); ++j) action.segment(d * j, d) = exact(held[j]);
  BarResult result;
  result.report = model.solveStatic(action);
  for (int i = 0; i < mesh.nodeCount(); ++i) {
    const Vector u = model.positions().segment(d * i, d) - mesh.node(i);
    result.max_error = std::max(result.max_error, (u - exact(i)).norm());
    result.max_displacement = std::max(result.max_displacement, exact(i).norm());
  }
  return result;
}

const char* setupName(BarKind setup) {
  return setup == BarKind::Solid         ? "tets"
         : setup == BarKind::PlaneStress ? "plane stress"
                                         : "plane strain";
}

TEST(UniaxialBar, LinearLawIsExactInEveryDimensionAndPlaneMode) {
  for (BarKind setup : {BarKind::Solid, BarKind::PlaneStress, BarKind::PlaneStrain}) {
    const BarResult r = solveBar(setup, MaterialLaw::Linear, kYoung, kPoisson, 1e-3);
    ASSERT_TRUE(r.report.converged) << setupName(setup) << ": " << r.report.message;
    std::printf("uniaxial bar, linear, %s: max error %.3e of max |u| %.3e m\n", setupName(setup),
                r.relativeError(), r.max_displacement);
    // Measured 7e-14 to 9e-14 (round-off); bound 1e-11.
    EXPECT_LT(r.relativeError(), 1e-11) << setupName(setup);
    // Negative controls: a model with nu = 0.33 (lambda 30 % larger), or E 10 % too small;
    // measured 1.1e-2 to 3.1e-2 and 0.112 to 0.113.
    const BarResult wrong_nu = solveBar(setup, MaterialLaw::Linear, kYoung, 0.33, 1e-3);
    const BarResult soft = solveBar(setup, MaterialLaw::Linear, 0.9 * kYoung, kPoisson, 1e-3);
    ASSERT_TRUE(wrong_nu.report.converged && soft.report.converged);
    std::printf("  negative controls: nu 0.33 %.3e, E x 0.9 %.3e\n", wrong_nu.relativeError(),
                soft.relativeError());
    EXPECT_GT(wrong_nu.relativeError(), 1e-3) << setupName(setup);
    EXPECT_GT(soft.relativeError(), 5e-2) << setupName(setup);
  }
}

TEST(UniaxialBar, NonlinearLawsAgreeAtSmallStrain) {
  // At eps = 1e-6 the finite-strain laws differ from the linear one by O(eps) relative:
  // measured 7.7e-7 to 1.2e-6 (neo-Hookean), 6e-11 (corotational); bound 3e-6.
  for (MaterialLaw law :
       {MaterialLaw::NeoHookean, MaterialLaw::NeoHookeanIsochoric, MaterialLaw::Corotational})
    for (BarKind setup : {BarKind::Solid, BarKind::PlaneStress, BarKind::PlaneStrain}) {
      const BarResult r = solveBar(setup, law, kYoung, kPoisson, 1e-6);
      ASSERT_TRUE(r.report.converged) << materialLawName(law) << " " << setupName(setup);
      std::printf("uniaxial bar, %s, %s: max error %.3e of max |u|\n", materialLawName(law),
                  setupName(setup), r.relativeError());
      EXPECT_LT(r.relativeError(), 3e-6) << materialLawName(law) << " " << setupName(setup);
    }
}

}  // namespace
}  // namespace softafford::fem
