// The PD Jacobian dq/da against central finite differences of the converged step and static
// maps (2D, tets, surfaces; at rest and deformed), and VJPs against J^T g.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/SVD>

#include "mesh_constraints.hpp"
#include "pd_test_support.hpp"
#include "volume_spectrum.hpp"

namespace softafford::pd::test {
namespace {

struct Case {
  const char* name;
  Mesh mesh;
  NodeList fixed, contacts;
  Vector gravity;
  Vector small_action, large_action;  // per step / static
};

Case square2d() {
  Case c{"2d", makeRectangle(0.1, 0.1, 0.02), {}, {}, Vector(), Vector(), Vector()};
  c.fixed = nodesAt(c.mesh, 1, 0.0);
  c.contacts = {30, 23};  // (0, 0.1) top-left corner and (0.1, 0.06) on the right edge
  c.gravity = Vector2(0.0, -9.81);
  c.small_action = Vector(4);
  c.small_action << 1e-3, 5e-4, 8e-4, -3e-4;
  c.large_action = Vector(4);
  c.large_action << -0.01, 0.02, 0.015, 0.01;
  return c;
}

Case tets() {
  Case c{"tets", makeBox(0.04, 0.02, 0.02, 0.01), {}, {}, Vector(), Vector(), Vector()};
  c.fixed = nodesAt(c.mesh, 0, 0.0);
  const NodeList tip = nodesAt(c.mesh, 0, 0.04);
  c.contacts = {tip.front(), tip.back()};
  c.gravity = Vector3(0.0, 0.0, -9.81);
  c.small_action = Vector(6);
  c.small_action << 2e-4, 1e-4, -3e-4, -1e-4, 2e-4, 1e-4;
  c.large_action = Vector(6);
  c.large_action << 0.004, 0.002, -0.006, 0.003, -0.002, -0.004;
  return c;
}

Case surface() {
  Case c{"surface", makeRectangleSurface(0.1, 0.1, 0.025), {}, {}, Vector(), Vector(), Vector()};
  c.fixed = nodesAt(c.mesh, 1, 0.0);
  c.contacts = {20, 24};  // top corners
  c.gravity = Vector3(0.0, 0.0, -9.81);
  c.small_action = Vector(6);
  c.small_action << 1e-3, 5e-4, 2e-3, -5e-4, 3e-4, 1e-3;
  c.large_action = Vector(6);
  c.large_action << -0.01, 0.01, 0.02, 0.01, 0.005, 0.03;
  return c;
}

std::unique_ptr<PdModel> build(const Case& c) {
  PdSettings s = tightSettings();
  s.gravity = c.gravity;
  auto model = std::make_unique<PdModel>(c.mesh, c.fixed, s);
  model->setContacts(c.contacts);
  return model;
}

double stepError(PdModel& model, const Vector& q0, const Vector& v0, const Vector& a) {
  const Matrix fd = finiteDifferenceJacobian(model, JacobianMode::Step, q0, v0, a, 1e-6);
  Matrix J;
  const SolveReport r = model.jacobian(JacobianMode::Step, J);
  EXPECT_TRUE(r.converged) << r.message;
  return maxRelativeColumnError(J, fd);
}

double staticError(PdModel& model, const Vector& q0, const Vector& a) {
  const Matrix fd =
      finiteDifferenceJacobian(model, JacobianMode::Static, q0, Vector::Zero(q0.size()), a, 1e-6);
  Matrix J;
  const SolveReport r = model.jacobian(JacobianMode::Static, J);
  EXPECT_TRUE(r.converged) << r.message;
  return maxRelativeColumnError(J, fd);
}

class PdJacobian : public ::testing::TestWithParam<int> {
 protected:
  Case make() const {
    switch (GetParam()) {
      case 0:
        return square2d();
      case 1:
        return tets();
      default:
        return surface();
    }
  }
};

TEST_P(PdJacobian, StepModeMatchesFiniteDifferencesAtRest) {
  const Case c = make();
  auto model = build(c);
  const double error =
      stepError(*model, c.mesh.rest, Vector::Zero(c.mesh.rest.size()), c.small_action);
  std::printf("[%s] step mode at rest: max relative column error %.3e\n", c.name, error);
  EXPECT_LE(error, 1e-5);
}

TEST_P(PdJacobian, StepModeMatchesFiniteDifferencesWhenDeformed) {
  const Case c = make();
  auto model = build(c);
  for (int k = 0; k < 5; ++k) {
    const SolveReport r = model->step(c.large_action / 5.0);
    ASSERT_TRUE(r.converged) << r.message << " after " << r.iterations;
  }
  const Vector q0 = model->positions(), v0 = model->velocities();
  ASSERT_GT(v0.norm(), 0.0);
  const double error = stepError(*model, q0, v0, c.small_action);
  std::printf("[%s] step mode deformed: max relative column error %.3e\n", c.name, error);
  EXPECT_LE(error, 1e-5);
}

TEST_P(PdJacobian, StaticModeMatchesFiniteDifferencesAtRestAndDeformed) {
  const Case c = make();
  auto model = build(c);
  const double at_rest = staticError(*model, c.mesh.rest, c.small_action);
  ASSERT_TRUE(model->solveStatic(c.large_action).converged);
  const Vector deformed_state = model->positions();  // a copy: the FD runs change the state
  const double deformed = staticError(*model, deformed_state, c.small_action);
  std::printf("[%s] static mode: max relative column error %.3e at rest, %.3e deformed\n", c.name,
              at_rest, deformed);
  EXPECT_LE(at_rest, 1e-5);
  EXPECT_LE(deformed, 1e-5);
}

TEST_P(PdJacobian, VjpMatchesJacobianTransposeTimesG) {
  const Case c = make();
  auto model = build(c);
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(model->step(c.large_action / 3.0).converged);
  std::mt19937 rng(42);
  std::normal_distribution<double> n01;
  Vector g(model->positions().size());
  for (Index i = 0; i < g.size(); ++i) g(i) = n01(rng);
  for (JacobianMode mode : {JacobianMode::Step, JacobianMode::Static}) {
    Matrix J;
    ASSERT_TRUE(model->jacobian(mode, J).converged);
    Vector vjp;
    const SolveReport r = model->vectorJacobianProduct(mode, g, vjp);
    ASSERT_TRUE(r.converged) << r.message;
    const Vector expected = J.transpose() * g;
    const double rel = (vjp - expected).norm() / expected.norm();
    std::printf("[%s] %s VJP relative error %.3e\n", c.name, jacobianModeName(mode), rel);
    EXPECT_LE(rel, 1e-8);
  }
}

TEST_P(PdJacobian, FixedPointSchemeAgreesWithKrylov) {
  const Case c = make();
  auto model = build(c);
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(model->step(c.large_action / 3.0).converged);
  Matrix J_krylov, J_fixed;
  ASSERT_TRUE(model->jacobian(JacobianMode::Step, J_krylov).converged);
  model->mutableSettings().jacobian.solver = SensitivitySolver::FixedPoint;
  model->clearWarmStart();  // from zero, not from the Krylov solution
  const SolveReport r = model->jacobian(JacobianMode::Step, J_fixed);
  EXPECT_GT(r.iterations, 10);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(r.method, "fixed-point");
  const double error = maxRelativeColumnError(J_fixed, J_krylov);
  std::printf("[%s] fixed point (%d iterations) vs Krylov: %.3e\n", c.name, r.iterations, error);
  EXPECT_LE(error, 1e-9);
}

TEST_P(PdJacobian, WarmStartedJacobianEqualsTheColdOne) {
  const Case c = make();
  auto model = build(c);
  ASSERT_TRUE(model->step(c.large_action / 3.0).converged);
  Matrix J_previous, J_warm, J_cold;
  ASSERT_TRUE(model->jacobian(JacobianMode::Step, J_previous).converged);
  ASSERT_TRUE(model->step(c.small_action).converged);  // the state moves on
  const SolveReport warm = model->jacobian(JacobianMode::Step, J_warm);
  model->clearWarmStart();
  const SolveReport cold = model->jacobian(JacobianMode::Step, J_cold);
  ASSERT_TRUE(warm.converged && cold.converged);
  std::printf("[%s] warm start: %d PCG iterations (cold %d), difference %.3e\n", c.name,
              warm.iterations, cold.iterations, maxRelativeColumnError(J_warm, J_cold));
  EXPECT_LE(warm.iterations, cold.iterations);
  EXPECT_LE(maxRelativeColumnError(J_warm, J_cold), 1e-9);
}

TEST_P(PdJacobian, HessianPreconditionerMatchesFiniteDifferences) {
  const Case c = make();
  auto model = build(c);
  model->mutableSettings().jacobian.preconditioner = SensitivityPreconditioner::Hessian;
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(model->step(c.large_action / 3.0).converged);
  const Vector q0 = model->positions(), v0 = model->velocities();
  const double step_error = stepError(*model, q0, v0, c.small_action);
  Matrix J;
  const SolveReport r = model->jacobian(JacobianMode::Step, J);
  EXPECT_EQ(r.method, "krylov-hessian");
  EXPECT_LE(r.iterations, 2);  // the factor of this very Hessian: PCG is done in one step
  ASSERT_TRUE(model->solveStatic(c.large_action).converged);
  const Vector deformed_state = model->positions();
  const double static_error = staticError(*model, deformed_state, c.small_action);
  std::printf("[%s] hessian preconditioner: step %.3e, static %.3e (%d PCG iterations)\n", c.name,
              step_error, static_error, r.iterations);
  EXPECT_LE(step_error, 1e-5);
  EXPECT_LE(static_error, 1e-5);
}

// The Hessian factor applied in single precision (as for factors of >= 2^20 entries, here
// forced on every mesh): the same finite-difference bound, and the Jacobian of the
// double-precision factor to the PCG tolerance; a fresh factor then needs 2 iterations.
TEST_P(PdJacobian, SinglePrecisionHessianFactorMatchesFiniteDifferences) {
  const double saved = HessianPreconditioner::singlePrecisionMinimum();
  struct Restore {
    double entries;
    ~Restore() { HessianPreconditioner::setSinglePrecisionMinimum(entries); }
  } restore{saved};
  const Case c = make();
  Matrix J_double, J_single;
  double step_error = 0.0;
  SolveReport r_double, r_single;
  for (const bool single : {false, true}) {
    HessianPreconditioner::setSinglePrecisionMinimum(single ? 0.0 : 1e300);
    auto model = build(c);
    model->mutableSettings().jacobian.preconditioner = SensitivityPreconditioner::Hessian;
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(model->step(c.large_action / 3.0).converged);
    (single ? r_single : r_double) =
        model->jacobian(JacobianMode::Step, single ? J_single : J_double);
    if (single) {
      const Vector q0 = model->positions(), v0 = model->velocities();
      step_error = stepError(*model, q0, v0, c.small_action);
    }
  }
  ASSERT_TRUE(r_single.converged) << r_single.message;
  EXPECT_EQ(r_single.method, "krylov-hessian");
  const double difference = maxRelativeColumnError(J_single, J_double);
  std::printf(
      "[%s] single-precision factor: %d PCG iterations (double: %d), step %.3e, "
      "vs double %.3e\n",
      c.name, r_single.iterations, r_double.iterations, step_error, difference);
  EXPECT_LE(r_single.iterations, 3);
  EXPECT_GE(r_single.iterations, 2);  // negative control: the float factor is not exact
  EXPECT_LE(step_error, 1e-5);        // measured 1.4e-10 to 5.5e-10, as with the double factor
  EXPECT_LE(difference, 1e-10);       // measured 2.8e-15 to 6.4e-14
}

TEST_P(PdJacobian, AnOldHessianFactorIsRenewedWhenItStopsHelping) {
  const Case c = make();
  auto lagged = build(c), reference = build(c);
  lagged->mutableSettings().jacobian.preconditioner = SensitivityPreconditioner::Hessian;
  // Newton's steps would renew the shared factor; here only the Jacobian's policy is tested.
  for (PdModel* m : {lagged.get(), reference.get()})
    m->mutableSettings().step.preconditioner = SensitivityPreconditioner::PdMatrix;
  Matrix J, J_reference;
  ASSERT_TRUE(lagged->jacobian(JacobianMode::Step, J).converged);  // factor at rest
  ASSERT_EQ(lagged->hessianFactorizations(JacobianMode::Step), 1);
  for (int k = 0; k < 5; ++k) {  // far from rest
    ASSERT_TRUE(lagged->step(c.large_action / 5.0).converged);
    ASSERT_TRUE(reference->step(c.large_action / 5.0).converged);
  }
  const SolveReport r = lagged->jacobian(JacobianMode::Step, J);
  ASSERT_TRUE(r.converged) << r.message;
  ASSERT_TRUE(reference->jacobian(JacobianMode::Step, J_reference).converged);
  std::printf("[%s] old factor: %d PCG iterations, %d factorisations\n", c.name, r.iterations,
              lagged->hessianFactorizations(JacobianMode::Step));
  // The factor from rest does not reach 1e-12 within the iterations a factorisation costs.
  EXPECT_EQ(lagged->hessianFactorizations(JacobianMode::Step), 2);
  EXPECT_LE(maxRelativeColumnError(J, J_reference), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, PdJacobian, ::testing::Values(0, 1, 2), [](const ::testing::TestParamInfo<int>& info) {
      return std::string(info.param == 0 ? "Planar" : info.param == 1 ? "Tets" : "Surface");
    });

// Each tet's volume branch at positions q: the coordinate on the minus root (-1: plus roots),
// and how many tets past det F 3 are on plus roots and on a minus root.
struct Branches {
  std::vector<int> minus;
  int past_three_plus = 0, past_three_minus = 0;
};

Branches volumeBranches(const Mesh& mesh, const MaterialSettings& material, const Vector& q) {
  const ConstraintGroup g = buildMeshConstraints(mesh, material).groups.at(0);
  Branches out;
  for (int i = 0; i < g.count(); ++i) {
    const Eigen::Map<const Eigen::Matrix<double, 4, 3>> G(g.gOf(i));
    Eigen::Matrix<double, 4, 3> Xe;
    for (int a = 0; a < 4; ++a) Xe.row(a) = q.segment<3>(3 * g.nodesOf(i)[a]).transpose();
    const Eigen::Matrix3d F = Xe.transpose() * G;
    const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::Matrix3d>(F).singularValues();
    const int minus = volumeSpectrum<3>(s, 1.0, 1.0, false).minus;
    out.minus.push_back(minus);
    if (F.determinant() > 3.0) ++(minus >= 0 ? out.past_three_minus : out.past_three_plus);
  }
  return out;
}

// Tets driven past det F 3 (volume_spectrum.hpp's exact path): the box expanded about its
// centre, free but for two contact nodes, one step from rest velocity. Stretched by (2.6,
// 1.35, 1.25) the closest point collapses the smallest stretch (a minus root); by 1.6 in every
// direction it is the uniform shrink (plus roots, the one KKT point). The derivative jumps
// where the projection switches between the two; every difference point here has each
// element on the branch it has at a0.
TEST(PdJacobianStructure, StepModeMatchesFiniteDifferencesPastDetThree) {
  const Case c = tets();
  for (const Eigen::Vector3d& scale :
       {Eigen::Vector3d(2.6, 1.35, 1.25), Eigen::Vector3d(1.6, 1.6, 1.6)}) {
    PdSettings s = tightSettings();
    s.material.youngs_modulus = 10.0;
    auto model = std::make_unique<PdModel>(c.mesh, NodeList{}, s);
    model->setContacts(c.contacts);
    Vector q0 = c.mesh.rest;
    for (int i = 0; i < c.mesh.nodeCount(); ++i)
      q0.segment<3>(3 * i) =
          (c.mesh.rest.segment<3>(3 * i) - Eigen::Vector3d(0.02, 0.01, 0.01)).cwiseProduct(scale);
    const Vector v0 = Vector::Zero(q0.size());
    const double eps = 1e-6;
    const Matrix fd =
        finiteDifferenceJacobian(*model, JacobianMode::Step, q0, v0, c.small_action, eps);
    const Branches at = volumeBranches(c.mesh, s.material, model->positions());
    int crossings = 0;
    for (Index j = 0; j < c.small_action.size(); ++j)
      for (double sign : {1.0, -1.0}) {
        Vector a = c.small_action;
        a(j) += sign * eps;
        model->setState(q0, v0);
        ASSERT_TRUE(model->step(a).converged);
        crossings += volumeBranches(c.mesh, s.material, model->positions()).minus != at.minus;
      }
    model->setState(q0, v0);
    ASSERT_TRUE(model->step(c.small_action).converged);
    Matrix J;
    const SolveReport r = model->jacobian(JacobianMode::Step, J);
    ASSERT_TRUE(r.converged) << r.message;
    const double error = maxRelativeColumnError(J, fd);
    const bool isotropic = scale(0) == scale(1);
    std::printf(
        "scale %s: of %zu tets past det F 3 %d on plus roots, %d on a minus root; step "
        "Jacobian against differences %.3e\n",
        isotropic ? "isotropic" : "anisotropic", at.minus.size(), at.past_three_plus,
        at.past_three_minus, error);
    EXPECT_EQ(crossings, 0);
    const int half = static_cast<int>(at.minus.size()) / 2;
    EXPECT_GT(isotropic ? at.past_three_plus : at.past_three_minus, half);
    // measured 6.2e-7 (minus roots), 4.1e-9 (plus roots); with one entry of dh/ds 10% off
    // (tried by hand) 2e-3 and 4e-3
    EXPECT_LE(error, 2e-6);
  }
}

TEST(PdJacobianStructure, FixedRowsAreZeroAndContactRowsIdentity) {
  const Case c = square2d();
  auto model = build(c);
  ASSERT_TRUE(model->step(c.small_action).converged);
  Matrix J;
  ASSERT_TRUE(model->jacobian(JacobianMode::Step, J).converged);
  for (int f : c.fixed) EXPECT_EQ(J.middleRows(2 * f, 2).norm(), 0.0);
  for (size_t j = 0; j < c.contacts.size(); ++j) {
    Matrix e = Matrix::Zero(2, J.cols());
    e.block(0, 2 * j, 2, 2).setIdentity();
    EXPECT_EQ((J.middleRows(2 * c.contacts[j], 2) - e).norm(), 0.0);
  }
}

TEST(PdJacobianStructure, NonConvergenceIsReported) {
  const Case c = square2d();
  auto model = build(c);
  model->mutableSettings().jacobian = {SensitivitySolver::Krylov, 1e-14, 1};
  ASSERT_TRUE(model->step(c.large_action).converged);
  Matrix J;
  const SolveReport r = model->jacobian(JacobianMode::Static, J);
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.message.empty());
  EXPECT_GT(r.residual, 1e-14);
}

// Along a smooth trajectory (the bench's set-up on the 441-node sheet: 0.2 mm contact steps)
// the guess from the span of the last Jacobians (the energy-norm closest combination, which
// holds their extrapolations) gives the same Jacobian with fewer PCG iterations than the last
// Jacobian alone.
TEST(PdJacobianStructure, SubspaceWarmStartNeedsFewerIterations) {
  const Mesh mesh = makeRectangle(0.1, 0.1, 0.005);
  const NodeList top = nodesAt(mesh, 1, 0.1);
  PdSettings s = tightSettings();
  s.jacobian.tolerance = 1e-8;
  auto extrapolating = std::make_unique<PdModel>(mesh, nodesAt(mesh, 1, 0.0), s);
  auto warm_only = std::make_unique<PdModel>(mesh, nodesAt(mesh, 1, 0.0), s);
  Vector a(4);
  a << -1e-4, 2e-4, 0.0, 2e-4;
  SolveReport last[2];
  Matrix J[2];
  for (int k = 0; k < 12; ++k) {
    if (k == 10) warm_only->clearWarmStart();  // cycle 12 then has one previous Jacobian only
    int i = 0;
    for (PdModel* m : {extrapolating.get(), warm_only.get()}) {
      if (k == 0) m->setContacts({top.front(), top.back()});
      ASSERT_TRUE(m->step(a).converged);
      last[i] = m->jacobian(JacobianMode::Step, J[i]);
      ASSERT_TRUE(last[i].converged) << last[i].message;
      ++i;
    }
  }
  std::printf("last cycle: %d PCG iterations from the span, %d from the last Jacobian\n",
              last[0].iterations, last[1].iterations);
  EXPECT_LE(last[0].iterations, 14);  // measured 12 (the former pick of the last or its
  EXPECT_LE(last[0].iterations, last[1].iterations - 8);  // extrapolation: 17), 22 from the last
  EXPECT_LE(maxRelativeColumnError(J[0], J[1]), 1e-6);
}

// Along a control trajectory (0.2 mm contact steps, the bench's set-up on a 512-node box)
// the Hessian factor is kept for several cycles, and every Jacobian still meets the tolerance:
// equal to the PD-preconditioned one to the tolerance. (On the tiny meshes above a
// factorisation costs less than the extra iterations, so it is renewed nearly every call.)
TEST(PdJacobianStructure, HessianFactorIsReusedAlongATrajectory) {
  const Mesh mesh = makeBox(0.07, 0.07, 0.07, 0.01);
  const NodeList top = nodesAt(mesh, 2, 0.07);
  PdSettings s = tightSettings();
  s.jacobian.tolerance = 1e-8;  // the plugin's default
  // Newton's steps would renew the shared factor; here only the Jacobian's policy is tested.
  s.step.preconditioner = SensitivityPreconditioner::PdMatrix;
  auto lagged = std::make_unique<PdModel>(mesh, nodesAt(mesh, 2, 0.0), s);
  auto reference = std::make_unique<PdModel>(mesh, nodesAt(mesh, 2, 0.0), s);
  lagged->mutableSettings().jacobian.preconditioner = SensitivityPreconditioner::Hessian;
  for (PdModel* m : {lagged.get(), reference.get()}) m->setContacts({top.front(), top.back()});
  Vector a(6);
  a << -1e-4, 0.0, 2e-4, 0.0, 0.0, 2e-4;
  const int cycles = 12;
  double worst = 0.0;
  int iterations = 0;
  for (int k = 0; k < cycles; ++k) {
    ASSERT_TRUE(lagged->step(a).converged);
    ASSERT_TRUE(reference->step(a).converged);
    ASSERT_EQ((lagged->positions() - reference->positions()).norm(), 0.0);
    Matrix J_lagged, J_reference;
    const SolveReport r = lagged->jacobian(JacobianMode::Step, J_lagged);
    ASSERT_TRUE(r.converged) << r.message;
    ASSERT_TRUE(reference->jacobian(JacobianMode::Step, J_reference).converged);
    worst = std::max(worst, maxRelativeColumnError(J_lagged, J_reference));
    iterations += r.iterations;
  }
  const int factorizations = lagged->hessianFactorizations(JacobianMode::Step);
  std::printf("%d Jacobians: %d Hessian factorisations, %d PCG iterations, difference %.3e\n",
              cycles, factorizations, iterations, worst);
  EXPECT_GE(factorizations, 1);
  EXPECT_LE(factorizations, cycles / 3);
  EXPECT_LE(worst, 1e-6);
}

// Two models of the 2D square at a state where the exact Hessian is indefinite (squashed to
// half height with a wavy shear): `lagged` with the Hessian preconditioner, `reference` with
// the PD matrix.
struct IndefiniteState {
  Case c = square2d();
  std::unique_ptr<PdModel> lagged = build(c), reference = build(c);
  IndefiniteState() {
    Vector q = c.mesh.rest;
    for (Index i = 0; i < q.size(); i += 2) {
      q(i + 1) *= 0.5;
      q(i) += 0.02 * std::sin(40.0 * q(i + 1));
    }
    lagged->mutableSettings().jacobian.preconditioner = SensitivityPreconditioner::Hessian;
    lagged->setState(q, Vector::Zero(q.size()));
    reference->setState(q, Vector::Zero(q.size()));
  }
};

// Away from equilibrium (here a state squashed to half height with a wavy shear) the exact
// Hessian is indefinite: its Cholesky factorisation fails, and the solve falls back to the PD
// preconditioner (with MINRES), reported in the method, and still meets the tolerance.
TEST(PdJacobianStructure, IndefiniteHessianFallsBackToThePdPreconditioner) {
  IndefiniteState state;
  PdModel* lagged = state.lagged.get();
  PdModel* reference = state.reference.get();
  Matrix J, J_reference;
  const SolveReport r = lagged->jacobian(JacobianMode::Static, J);
  const SolveReport expected = reference->jacobian(JacobianMode::Static, J_reference);
  ASSERT_TRUE(r.converged) << r.message;
  ASSERT_TRUE(expected.converged) << expected.message;
  EXPECT_EQ(r.method, "krylov-pd-fallback+minres");
  EXPECT_EQ(expected.method, "krylov+minres");
  EXPECT_LE(maxRelativeColumnError(J, J_reference), 1e-9);
}

// An H that stays indefinite is retried after 1, 2, 4, ... calls, not on every call; once the
// state is healthy again the Hessian preconditioner comes back.
TEST(PdJacobianStructure, AnIndefiniteHessianIsNotRefactorisedOnEveryCall) {
  IndefiniteState state;
  const Case& c = state.c;
  PdModel* lagged = state.lagged.get();
  PdModel* reference = state.reference.get();
  Matrix J, J_reference;
  ASSERT_TRUE(reference->jacobian(JacobianMode::Static, J_reference).converged);
  for (int call = 1; call <= 11; ++call) {
    const SolveReport r = lagged->jacobian(JacobianMode::Static, J);
    ASSERT_TRUE(r.converged) << r.message;
    // (+minres where PCG meets negative curvature; warm-started calls may converge first)
    EXPECT_EQ(r.method.rfind("krylov-pd-fallback", 0), 0u) << r.method << ", call " << call;
    EXPECT_LE(maxRelativeColumnError(J, J_reference), 1e-9) << "call " << call;
  }
  // Attempts at calls 1, 3, 6 and 11 (skips of 1, 2 and 4 calls between them).
  EXPECT_EQ(lagged->hessianFactorizations(JacobianMode::Static), 4);
  lagged->setState(c.mesh.rest, Vector::Zero(c.mesh.rest.size()));
  std::string method;
  int calls = 0;
  while (method != "krylov-hessian" && calls < 10) {
    method = lagged->jacobian(JacobianMode::Static, J).method;
    ++calls;
  }
  EXPECT_EQ(method, "krylov-hessian");
  EXPECT_EQ(calls, 9);  // the 8 calls skipped after the fourth failure, then a success
  EXPECT_EQ(lagged->hessianFactorizations(JacobianMode::Static), 5);
}

}  // namespace
}  // namespace softafford::pd::test
