// `settle: true`: the initial state is the static equilibrium under gravity. Checked against
// an independent reference, the Euler-Bernoulli sag of a cantilever plate under its own
// weight, which also calibrates the surface bending term against plate theory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "pd_test_support.hpp"

namespace softafford::pd {
namespace {

using test::nodesAt;

// A strip 0.02 m wide (x) and L = 0.1 m long (y) as a triangle surface
// in 3D under gravity -z: surface density rho t = 10 kg/m^2 (0.1 kg on 0.1 x 0.1 m, the
// authors' plant), bending stiffness k = 0.5 J (the authors' weight). Clamped: the node rows
// y = 0 and y = h are fixed (one fixed row is a pin line: the hinges across it see no bending
// when the strip rotates about it), so the free length is L - h.
struct Strip {
  double width = 0.02, length = 0.1, spacing = 0.0025;
  double density = 10.0, thickness = 1.0, g = 9.8, bending = 0.5;
};

PdSettings settleSettings(const Strip& strip, bool settle = true) {
  PdSettings s;
  s.material.youngs_modulus = 1.0e4;
  s.material.poisson_ratio = 0.4;
  s.material.density = strip.density;
  s.material.thickness = strip.thickness;
  s.material.bending_stiffness = strip.bending;
  s.gravity = Vector3(0.0, 0.0, -strip.g);
  s.statics = {ForwardSolver::Newton, 100, 1e-12};
  s.jacobian = {SensitivitySolver::Krylov, 1e-10, 2000};
  s.settle = settle;
  return s;
}

double meanTipDeflection(const PdModel& model, const Strip& strip) {
  const Mesh& mesh = model.mesh();
  const NodeList tip = nodesAt(mesh, 1, strip.length);
  double sum = 0.0;
  for (int node : tip) sum += model.positions()(3 * node + 2) - mesh.rest(3 * node + 2);
  return sum / static_cast<double>(tip.size());
}

// Cylindrical bending of a plate of flexural rigidity D per unit width under the uniform load
// q = rho t g: tip deflection q L^4 / (8 D) (Euler-Bernoulli per unit width). Returns the
// settled tip deflection over that with D = k (the hinge weight read as a rigidity).
double settledTipRatio(const Strip& strip, double model_bending) {
  Strip modelled = strip;
  modelled.bending = model_bending;
  const Mesh mesh = makeRectangleSurface(strip.width, strip.length, strip.spacing);
  NodeList clamp = nodesAt(mesh, 1, 0.0);
  for (int node : nodesAt(mesh, 1, strip.spacing)) clamp.push_back(node);
  PdModel model(mesh, clamp, settleSettings(modelled));
  model.setContacts({});
  const double q = strip.density * strip.thickness * strip.g;
  const double free_length = strip.length - strip.spacing;
  const double expected = -q * std::pow(free_length, 4) / (8.0 * strip.bending);
  const double tip = meanTipDeflection(model, strip);
  std::printf("settled cantilever plate: tip %.6e m, Euler-Bernoulli %.6e m, ratio %.4f\n", tip,
              expected, tip / expected);
  return tip / expected;
}

// The settled sag follows Euler-Bernoulli's q L^4 / (8 D): the same ratio for a strip half as
// long (the L^4 law; a membrane or a pinned edge would scale otherwise) and for half the load.
// The constant: on this grid (all diagonals one way) the hinge weight k acts as a plate
// rigidity D = k / ratio = 2.4 k (measured ratio 0.424 at h = 2.5 mm; 0.444 at 5 mm, 0.415 at
// 1.25 mm; a 0.1 m wide plate: 0.419, 0.398, 0.389), so the authors' 0.5 J is D ~ 1.2 N m.
// Tip sag 0.94 mm, 1 % of L: the linear regime.
TEST(PdSettle, CantileverPlateSagFollowsEulerBernoulli) {
  const Strip strip;
  const double ratio = settledTipRatio(strip, strip.bending);
  EXPECT_NEAR(ratio, 0.424, 0.01);  // measured 0.4242
  Strip shorter = strip;
  shorter.length = 0.05;
  EXPECT_NEAR(settledTipRatio(shorter, shorter.bending) / ratio, 1.0, 0.05);  // L^4, measured 1.028
  Strip lighter = strip;
  lighter.g = 0.5 * strip.g;
  EXPECT_NEAR(settledTipRatio(lighter, lighter.bending) / ratio, 1.0, 0.01);  // linear in q
}

TEST(PdSettle, AWrongBendingStiffnessFailsTheSagCheck) {
  // Negative control: the model with twice the plate's bending stiffness sags half as much.
  const Strip strip;
  const double stiffer = settledTipRatio(strip, 2.0 * strip.bending);
  EXPECT_GT(std::abs(stiffer - 0.424), 0.15);  // measured 0.2121
  EXPECT_NEAR(stiffer / 0.4242, 0.5, 0.01);
}

TEST(PdSettle, TheSettledStateIsAnEquilibriumAndResetReturnsToIt) {
  const Strip strip;
  const Mesh mesh = makeRectangleSurface(strip.width, strip.length, strip.spacing);
  PdSettings s = settleSettings(strip);
  s.step = {ForwardSolver::Newton, 50, 1e-13};
  PdModel model(mesh, nodesAt(mesh, 1, 0.0), s);
  const NodeList contact = {static_cast<int>(mesh.nodeCount()) - 1};  // a tip corner
  model.setContacts(contact);
  const Vector settled = model.positions();
  // The held contact stays at rest; the strip, pinned at y = 0 and held at a tip corner, sags.
  EXPECT_NEAR((settled - mesh.rest).segment(3 * contact[0], 3).norm(), 0.0, 1e-15);
  EXPECT_GT((settled - mesh.rest).cwiseAbs().maxCoeff(), 5e-5);  // measured 9.6e-5 m
  // An implicit step from the settled state (zero velocity, tools holding) stays put.
  ASSERT_TRUE(model.step(Vector::Zero(3)).converged);
  EXPECT_LT((model.positions() - settled).cwiseAbs().maxCoeff(), 1e-9);  // measured ~1e-12
  model.step(Vector3(0.0, 0.0, 0.01));
  model.reset();
  EXPECT_EQ((model.positions() - settled).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(model.velocities().cwiseAbs().maxCoeff(), 0.0);
}

TEST(PdSettle, WithoutSettleTheInitialStateIsTheRestMesh) {
  const Strip strip;
  const Mesh mesh = makeRectangleSurface(strip.width, strip.length, strip.spacing);
  PdModel model(mesh, nodesAt(mesh, 1, 0.0), settleSettings(strip, false));
  model.setContacts({});
  EXPECT_EQ((model.positions() - mesh.rest).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace softafford::pd
