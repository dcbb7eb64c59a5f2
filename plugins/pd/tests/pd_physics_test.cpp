// Physics of the PD model: rigid invariance, a cantilever against Euler-Bernoulli, the volume
// constraint, monotone local/global energy, strain measures, threads, parameters and errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <vector>

#include "pd_test_support.hpp"

namespace softafford::pd::test {
namespace {

Vector rigidlyMoved(const Mesh& mesh, double angle) {
  const int d = mesh.dimension;
  Vector q = mesh.rest;
  for (int i = 0; i < mesh.nodeCount(); ++i) {
    if (d == 2) {
      const Eigen::Rotation2Dd R(angle);
      q.segment<2>(2 * i) = R * mesh.rest.segment<2>(2 * i) + Vector2(0.3, -0.2);
    } else {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Vector3(1, -2, 0.5).normalized()).matrix();
      q.segment<3>(3 * i) = R * mesh.rest.segment<3>(3 * i) + Vector3(0.3, -0.2, 0.1);
    }
  }
  return q;
}

TEST(PdPhysics, RigidMotionsHaveNoElasticEnergyOrForce) {
  for (const Mesh& mesh : {makeRectangle(0.1, 0.1, 0.02), makeBox(0.04, 0.02, 0.02, 0.01),
                           makeRectangleSurface(0.1, 0.1, 0.025)}) {
    PdModel model(mesh, {}, PdSettings{});
    // reference: a 1% stretch along x
    Vector stretched = mesh.rest;
    for (int i = 0; i < mesh.nodeCount(); ++i) stretched(mesh.dimension * i) *= 1.01;
    model.setState(stretched, Vector::Zero(stretched.size()));
    const double reference_energy = model.elasticEnergy();
    const double reference_force = model.elasticForces().norm();
    ASSERT_GT(reference_energy, 0.0);
    for (double angle : {0.0, 0.8, 2.5}) {
      model.setState(rigidlyMoved(mesh, angle), Vector::Zero(stretched.size()));
      EXPECT_LE(model.elasticEnergy(), 1e-20 * reference_energy / 1e-8) << mesh.source;
      EXPECT_LE(model.elasticForces().norm(), 1e-10 * reference_force) << mesh.source;
      EXPECT_LE(model.totalStrainEnergy(), 1e-24) << mesh.source;
    }
  }
}

TEST(PdPhysics, FreeBodyStepKeepsRigidVelocity) {
  const Mesh mesh = makeBox(0.04, 0.02, 0.02, 0.01);
  PdModel model(mesh, {}, tightSettings());
  const Vector v = Vector3(0.1, -0.05, 0.2).replicate(mesh.nodeCount(), 1);
  model.setState(mesh.rest, v);
  ASSERT_TRUE(model.step(Vector()).converged);
  EXPECT_LT((model.positions() - (mesh.rest + model.timeStep() * v)).cwiseAbs().maxCoeff(), 1e-12);
}

// Cantilever of tets (0.2 x 0.02 x 0.02 m, spacing 2 mm: 101 x 11 x 11 = 12221 nodes,
// 60000 tets, 10 elements through the thickness), clamped at x = 0, under gravity -z, nu = 0
// (no volume term), E = 5e8 Pa so that the deflection is small (0.06% of L). Euler-Bernoulli:
// tip deflection rho g A L^4 / (8 E I). Measured ratio 0.974: linear tets lock in bending
// (0.83 with 4 elements through the thickness, 0.96 with 8); shear adds ~0.8% at L/h = 10.
TEST(PdPhysics, CantileverTipDeflectionMatchesEulerBernoulli) {
  const double L = 0.2, b = 0.02, h = 0.02, rho = 1000.0, g = 9.81, E = 5e8;
  const Mesh mesh = makeBox(L, b, h, 0.002);
  PdSettings s;
  s.material.youngs_modulus = E;
  s.material.poisson_ratio = 0.0;
  s.material.density = rho;
  s.gravity = Vector3(0.0, 0.0, -g);
  s.statics = {ForwardSolver::Newton, 30, 1e-10};
  s.jacobian = {SensitivitySolver::Krylov, 1e-10, 5000};
  PdModel model(mesh, nodesAt(mesh, 0, 0.0), s);
  const SolveReport r = model.solveStatic(Vector());
  ASSERT_TRUE(r.converged) << r.message;
  double tip = 0.0;
  const NodeList tip_nodes = nodesAt(mesh, 0, L);
  for (int node : tip_nodes) tip += model.positions()(3 * node + 2) - mesh.rest(3 * node + 2);
  tip /= static_cast<double>(tip_nodes.size());
  const double I = b * h * h * h / 12.0;
  const double expected = -rho * g * b * h * std::pow(L, 4) / (8.0 * E * I);
  std::printf(
      "cantilever: tip deflection %.6e m, Euler-Bernoulli %.6e m (ratio %.4f), %d Newton "
      "iterations\n",
      tip, expected, tip / expected, r.iterations);
  EXPECT_LT(std::abs(expected) / L, 0.01);  // small deflection
  EXPECT_NEAR(tip / expected, 1.0, 0.05);
}

TEST(PdPhysics, VolumeConstraintKeepsAreaRatioInItsRange) {
  // Pull the whole top edge of a sheet (bottom edge fixed) up by 10%: corotational strain
  // alone keeps the width (det F ~ 1.1); the volume term must contract it into its range.
  const Mesh mesh = makeRectangle(0.1, 0.1, 0.01);
  const NodeList top = nodesAt(mesh, 1, 0.1);
  Vector action = Vector::Zero(2 * top.size());
  for (size_t j = 0; j < top.size(); ++j) action(2 * j + 1) = 0.01;
  auto stretch = [&](bool volume_on) {
    PdSettings s = tightSettings();
    s.statics = {ForwardSolver::Newton, 200, 1e-10};
    s.material.volume_enabled = volume_on;
    s.material.volume_min = 0.97;
    s.material.volume_max = 1.03;
    s.material.volume_stiffness = 1e3 * s.material.youngs_modulus;
    PdModel model(mesh, nodesAt(mesh, 1, 0.0), s);
    model.setContacts(top);
    const SolveReport r = model.solveStatic(action);
    EXPECT_TRUE(r.converged) << r.message;
    Vector det;
    model.strain(StrainMeasure::AreaRatio, det);
    return std::pair{det.minCoeff(), det.maxCoeff()};
  };
  const auto [min_off, max_off] = stretch(false);
  const auto [min_on, max_on] = stretch(true);
  std::printf("det F range: volume off [%.4f, %.4f], on [%.4f, %.4f] (limit [0.97, 1.03])\n",
              min_off, max_off, min_on, max_on);
  EXPECT_TRUE(max_off > 1.06 || min_off < 0.94);
  EXPECT_GE(min_on, 0.97 - 5e-3);
  EXPECT_LE(max_on, 1.03 + 5e-3);
}

TEST(PdPhysics, LocalGlobalEnergyDecreasesInALargeDeformationStep) {
  for (const Mesh& mesh : {makeRectangle(0.1, 0.1, 0.01), makeBox(0.04, 0.02, 0.02, 0.005)}) {
    PdSettings s;
    s.step = {ForwardSolver::LocalGlobal, 60, 1e-14};
    const int d = mesh.dimension;
    const NodeList fixed = nodesAt(mesh, d == 2 ? 1 : 0, 0.0);
    PdModel model(mesh, fixed, s);
    model.recordObjectiveTrace(true);
    const NodeList far = nodesAt(mesh, d == 2 ? 1 : 0, d == 2 ? 0.1 : 0.04);
    model.setContacts({far.front(), far.back()});
    Vector action = Vector::Zero(2 * d);
    action(d - 1) = d == 2 ? 0.03 : 0.01;  // one big step: 30% (2D) / 25% (tets)
    action(1) = 0.01;
    action(2 * d - 1) = -0.01;
    model.step(action);
    const std::vector<double>& trace = model.lastObjectiveTrace();
    ASSERT_GE(trace.size(), 10u);
    for (size_t k = 1; k < trace.size(); ++k)
      EXPECT_LE(trace[k], trace[k - 1] + 1e-12 * std::abs(trace[0])) << "iteration " << k;
    std::printf("[%s] objective %.6e -> %.6e over %zu iterations\n", mesh.source.c_str(),
                trace.front(), trace.back(), trace.size() - 1);
    EXPECT_LT(trace.back(), 0.5 * trace.front());
  }
}

TEST(PdPhysics, LocalGlobalAndNewtonReachTheSameStep) {
  const Mesh mesh = makeRectangle(0.1, 0.1, 0.02);
  Vector action(4);
  action << 0.005, 0.01, -0.004, 0.006;
  Vector result[2];
  for (int k = 0; k < 2; ++k) {
    PdSettings s;
    s.step = k == 0 ? IterationSettings{ForwardSolver::LocalGlobal, 5000, 1e-13}
                    : IterationSettings{ForwardSolver::Newton, 50, 1e-13};
    PdModel model(mesh, nodesAt(mesh, 1, 0.0), s);
    model.setContacts({30, 35});
    ASSERT_TRUE(model.step(action).converged);
    result[k] = model.positions();
  }
  EXPECT_LT((result[0] - result[1]).cwiseAbs().maxCoeff(), 1e-10);
}

// Newton's systems preconditioned by the kept Hessian factor (the default) reach the same
// equilibria as with the PD matrix along a quasi-static push (as a simulated world solves
// it), with the factor kept across iterations and calls: far fewer factorisations than
// Newton iterations. The static Jacobian at the end shares that factor.
TEST(PdPhysics, NewtonWithTheHessianFactorMatchesAndKeepsIt) {
  const Mesh mesh = makeBox(0.05, 0.05, 0.05, 0.01);
  const NodeList top = nodesAt(mesh, 2, 0.05);
  Vector increment(6);
  increment << 0.4e-3, 0.0, 0.6e-3, -0.3e-3, 0.2e-3, 0.5e-3;  // m per solve
  const int solves = 10;
  std::vector<Vector> path[2];
  Matrix J[2];
  int newton_iterations = 0;
  for (int k = 0; k < 2; ++k) {
    PdSettings s;
    s.statics = {ForwardSolver::Newton, 100, 1e-12,
                 k == 0 ? SensitivityPreconditioner::PdMatrix : SensitivityPreconditioner::Hessian};
    s.jacobian.preconditioner = s.statics.preconditioner;
    PdModel model(mesh, nodesAt(mesh, 2, 0.0), s);
    model.setContacts({top.front(), top.back()});
    for (int n = 0; n < solves; ++n) {
      const SolveReport r = model.solveStatic(increment);
      ASSERT_TRUE(r.converged) << r.message;
      EXPECT_EQ(r.method, "newton");
      if (k == 1) newton_iterations += r.iterations;
      path[k].push_back(model.positions());
    }
    const SolveReport jr = model.jacobian(JacobianMode::Static, J[k]);
    ASSERT_TRUE(jr.converged) << jr.message;
    EXPECT_EQ(jr.method, k == 0 ? "krylov" : "krylov-hessian");
    if (k == 0) {
      EXPECT_EQ(model.hessianFactorizations(JacobianMode::Static), 0);
    } else {
      const int factorizations = model.hessianFactorizations(JacobianMode::Static);
      std::printf("%d static solves: %d Newton iterations, %d Hessian factorisations\n", solves,
                  newton_iterations, factorizations);
      EXPECT_GE(newton_iterations, 2 * solves);
      EXPECT_LE(factorizations, newton_iterations / 4);
    }
  }
  for (int n = 0; n < solves; ++n)
    EXPECT_LT((path[0][n] - path[1][n]).cwiseAbs().maxCoeff(), 1e-10) << "solve " << n;
  EXPECT_LT((J[0] - J[1]).cwiseAbs().maxCoeff(), 1e-7 * J[0].cwiseAbs().maxCoeff());
}

TEST(PdPhysics, StrainGradientsMatchFiniteDifferences) {
  for (const Mesh& mesh : {makeRectangle(0.1, 0.1, 0.05), makeBox(0.02, 0.02, 0.02, 0.01),
                           makeRectangleSurface(0.1, 0.1, 0.05)}) {
    PdModel model(mesh, {}, PdSettings{});
    Vector q = mesh.rest;
    for (Index i = 0; i < q.size(); ++i) q(i) += 0.004 * std::sin(3.0 * i + 1.0);
    for (StrainMeasure m :
         {StrainMeasure::AreaRatio, StrainMeasure::MaxStretch, StrainMeasure::Green}) {
      model.setState(q, Vector::Zero(q.size()));
      Vector s;
      SparseMatrix G;
      model.strain(m, s, &G);
      const Matrix dense = Matrix(G);
      double worst = 0.0;
      for (Index k = 0; k < q.size(); ++k) {
        Vector qp = q, qm = q, sp, sm;
        qp(k) += 1e-7;
        qm(k) -= 1e-7;
        model.setState(qp, Vector::Zero(q.size()));
        model.strain(m, sp);
        model.setState(qm, Vector::Zero(q.size()));
        model.strain(m, sm);
        worst = std::max(worst, ((sp - sm) / 2e-7 - dense.col(k)).cwiseAbs().maxCoeff());
      }
      EXPECT_LT(worst / dense.cwiseAbs().maxCoeff(), 1e-6)
          << mesh.source << " " << strainMeasureName(m);
    }
  }
}

TEST(PdPhysics, TotalStrainEnergyOfAUniformStretch) {
  const Mesh mesh = makeRectangle(0.1, 0.1, 0.02);
  PdModel model(mesh, {}, PdSettings{});
  EXPECT_NEAR(model.totalStrainEnergy(), 0.0, 1e-25);
  Vector q = mesh.rest;
  for (int i = 0; i < mesh.nodeCount(); ++i) q(2 * i) *= 1.2;
  model.setState(q, Vector::Zero(q.size()));
  // sum over triangles 1/2 A (0.2^2 + 0) = 1/2 * 0.01 * 0.04
  EXPECT_NEAR(model.totalStrainEnergy(), 0.5 * 0.01 * 0.04, 1e-15);
}

// One and two threads give the same steps and Jacobians, with both preconditioners. The box
// is large enough (1,344 free dofs) for the Jacobian columns to be solved on two threads at
// once, with supernodal (BLAS) factors: this caught OpenBLAS' serial build, which is not safe
// to call from two threads at once (PCG then stalled at its iteration limit).
TEST(PdPhysics, OneAndTwoThreadsAgree) {
  const Mesh mesh = makeBox(0.07, 0.07, 0.07, 0.01);
  for (SensitivityPreconditioner p :
       {SensitivityPreconditioner::PdMatrix, SensitivityPreconditioner::Hessian}) {
    Matrix J[2];
    Vector q[2];
    for (int t = 0; t < 2; ++t) {
      PdSettings s = tightSettings();
      s.threads = t + 1;
      s.gravity = Vector3(0, 0, -9.81);
      s.jacobian.tolerance = 1e-10;
      s.jacobian.preconditioner = p;
      PdModel model(mesh, nodesAt(mesh, 2, 0.0), s);
      const NodeList top = nodesAt(mesh, 2, 0.07);
      model.setContacts({top.front(), top.back()});
      ASSERT_GE(model.system().freeCount() * 3, 1000);
      Vector a = Vector::Constant(6, 1e-3);
      ASSERT_TRUE(model.step(a).converged);
      for (int k = 0; k < 3; ++k) {  // the Hessian factor is reused on the later calls
        ASSERT_TRUE(model.step(a).converged);
        const SolveReport r = model.jacobian(JacobianMode::Step, J[t]);
        ASSERT_TRUE(r.converged) << r.message << " (" << t + 1 << " threads)";
      }
      q[t] = model.positions();
    }
    EXPECT_LT((q[0] - q[1]).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((J[0] - J[1]).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(PdErrors, BadContactsAndActionsAreReported) {
  const Mesh mesh = makeRectangle(0.1, 0.1, 0.02);
  PdModel model(mesh, nodesAt(mesh, 1, 0.0), PdSettings{});
  EXPECT_THROW(model.setContacts({3}), ConfigError);  // a fixed node
  EXPECT_THROW(model.setContacts({30, 30}), ConfigError);
  EXPECT_THROW(model.setContacts({999}), ConfigError);
  model.setContacts({30});
  EXPECT_THROW(model.step(Vector::Zero(3)), RuntimeFault);
  Vector nan_action = Vector::Zero(2);
  nan_action(0) = std::nan("");
  EXPECT_THROW(model.step(nan_action), RuntimeFault);
  PdModel free_body(mesh, {}, PdSettings{});
  EXPECT_THROW(free_body.solveStatic(Vector()), RuntimeFault);
  Matrix J;
  EXPECT_THROW(free_body.jacobian(JacobianMode::Static, J), RuntimeFault);
}

Value plainSection() {
  Value mesh = Value::map();
  mesh.set("generate", Value::string("rectangle"));
  mesh.set("size", Value::reals({0.1, 0.1}));
  mesh.set("spacing", Value::real(0.01));
  Value fixed = Value::map();
  Value box = Value::map();
  box.set("min", Value::reals({-1.0, -0.001}));
  box.set("max", Value::reals({1.0, 0.001}));
  fixed.set("box", box);
  Value v = Value::map();
  v.set("mesh", mesh);
  v.set("fixed", fixed);
  return v;
}

TEST(PdParameters, ConstructsFromAValidatedSection) {
  Value v = plainSection();
  v.set("youngs_modulus", Value::real(5e3));
  std::vector<Diagnostic> diagnostics;
  pdSchema()->validate(v, "pd", diagnostics);
  ASSERT_TRUE(diagnostics.empty()) << diagnostics.front().str();
  PluginContext context;
  context.dt = 0.02;
  PdModel model(v, context);
  EXPECT_EQ(model.nodeCount(), 121);
  EXPECT_EQ(model.fixedNodes().size(), 11u);
  EXPECT_DOUBLE_EQ(model.timeStep(), 0.02);
  EXPECT_EQ(model.settings().step.max_iterations, 10);
  EXPECT_DOUBLE_EQ(model.settings().material.youngs_modulus, 5e3);
  model.setContacts({66, 115});
  Vector a(4);
  a << 2e-4, 0.0, 0.0, 2e-4;
  const SolveReport r = model.step(a);
  EXPECT_EQ(r.method, "pd-local-global");
  EXPECT_LE(r.iterations, 10);
  Matrix J;
  EXPECT_TRUE(model.jacobian(JacobianMode::Step, J).converged);
  EXPECT_EQ(J.rows(), 242);
  EXPECT_EQ(J.cols(), 4);
}

TEST(PdParameters, InvalidValuesGiveConfigErrors) {
  {
    Value v = plainSection();
    v.set("poisson_ratio", Value::real(0.5));
    std::vector<Diagnostic> diagnostics;
    pdSchema()->validate(v, "pd", diagnostics);
    EXPECT_FALSE(diagnostics.empty());
  }
  {
    Value v = plainSection();
    v.set("gravity", Value::reals({0.0, 0.0, -9.81}));  // 3 components on a 2D mesh
    std::vector<Diagnostic> diagnostics;
    pdSchema()->validate(v, "pd", diagnostics);
    ASSERT_TRUE(diagnostics.empty());
    EXPECT_THROW(PdModel(v, PluginContext{}), ConfigError);
  }
  {
    Value v = plainSection();
    Value volume = Value::map();
    volume.set("range", Value::reals({1.2, 0.8}));
    v.set("volume", volume);
    std::vector<Diagnostic> diagnostics;
    pdSchema()->validate(v, "pd", diagnostics);
    ASSERT_TRUE(diagnostics.empty());
    EXPECT_THROW(PdModel(v, PluginContext{}), ConfigError);
  }
  {
    Value v = plainSection();
    Value jacobian = Value::map();
    jacobian.set("solver", Value::string("fixed_point"));
    jacobian.set("preconditioner", Value::string("hessian"));
    v.set("jacobian", jacobian);
    std::vector<Diagnostic> diagnostics;
    pdSchema()->validate(v, "pd", diagnostics);
    ASSERT_TRUE(diagnostics.empty());
    try {
      PdModel model(v, PluginContext{});
      ADD_FAILURE() << "fixed_point with the hessian preconditioner was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("preconditioner: hessian needs solver: krylov"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace softafford::pd::test
