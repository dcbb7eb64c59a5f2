// The pre-tension scene of setup.md on the PD model (121 nodes, 200 triangles, bottom row
// fixed, contacts {55, 98}, markers at nodes {93, 105}), pre-stretched quasi-statically, and
// the MPC problem built from it the way the plugin wiring will: M = Phi J and
// S = (d eps / dq) J from DeformationModel::jacobian(Static) and strain(AreaRatio, eps, &G).
// Shared by the strain-Jacobian test and bench/mpc.
#pragma once

#include <memory>

#include "mpc_problem.hpp"
#include "pd_model.hpp"
#include "softafford/mesh_io.hpp"
#include "strain_rows.hpp"
#include "test_features.hpp"

namespace softafford::mpc::testing {

struct PretensionScene {
  std::unique_ptr<pd::PdModel> model;
  Matrix J;  // dq/da, static
  MpcProblem problem;
  Vector line_origin, line_normal;
};

/// `stretch_steps` quasi-static pushes of the contacts apart by 2e-4 m each (x), then the
/// linearisation. Horizon h, a_max = 2e-4 m (0.02 m/s * 0.01 s), det F in [0.6, 1.4].
/// `hessian_jacobian`: the Jacobian preconditioned by the kept Hessian factor (pd's
/// jacobian.preconditioner: hessian) instead of the PD matrix.
inline PretensionScene makePretensionScene(int horizon, int stretch_steps = 10,
                                           bool hessian_jacobian = false) {
  PretensionScene scene;
  Mesh mesh = makeRectangle(0.1, 0.1, 0.01);
  NodeList fixed;
  for (int i = 0; i <= 10; ++i) fixed.push_back(i);
  pd::PdSettings settings;
  settings.material.youngs_modulus = 1e4;
  settings.material.poisson_ratio = 0.4;
  if (hessian_jacobian) settings.jacobian.preconditioner = pd::SensitivityPreconditioner::Hessian;
  scene.model = std::make_unique<pd::PdModel>(mesh, fixed, settings);
  pd::PdModel& m = *scene.model;
  m.setContacts({55, 98});
  m.setMarkers({EmbeddedPoint{{93}, {1.0}}, EmbeddedPoint{{105}, {1.0}}});
  const Vector s0 = m.markerPositions();
  Vector push(4);
  push << -2e-4, 0.0, 2e-4, 0.0;
  for (int k = 0; k < stretch_steps; ++k) m.solveStatic(push);
  m.jacobian(JacobianMode::Static, scene.J);
  Vector eps;
  SparseMatrix G;
  m.strain(StrainMeasure::AreaRatio, eps, &G);

  MpcProblem& p = scene.problem;
  p.dimension = 2;
  p.contact_count = 2;
  p.horizon = horizon;
  p.discount = 0.9;
  p.max_action_norm = 2e-4;
  p.markers = m.markerPositions();
  p.marker_jacobian = m.markerMatrix() * scene.J;
  scene.line_origin = s0.head(2);
  scene.line_normal = Vector(2);
  const Vector dir = (s0.segment(2, 2) - s0.head(2)).normalized();
  scene.line_normal << -dir(1), dir(0);
  p.kappa_target = Vector(3);
  p.kappa_target << 1.1 * (s0.segment(2, 2) - s0.head(2)).norm(), 0.0, 0.0;
  p.weights = Vector(3);
  p.weights << 2.0, 2e3, 2e3;  // distance, and the line deviations (weight 1e3, Q = 2 diag)
  LinearStrain strain;
  strain.current = eps;
  strain.jacobian = strainActionJacobian(G, scene.J);
  strain.min = 0.6;
  strain.max = 1.4;
  p.strain = strain;
  // setup.md's outward half-planes: contact 55 on the left edge (x <= 0), 98 on the right
  // (x >= 0).
  p.half_spaces.push_back({0, (Vector(2) << 1.0, 0.0).finished(), 0.0});
  p.half_spaces.push_back({1, (Vector(2) << -1.0, 0.0).finished(), 0.0});
  return scene;
}

inline FunctionFeatures pretensionFeatures(const PretensionScene& scene) {
  return distanceAndLine(scene.line_origin, scene.line_normal);
}

}  // namespace softafford::mpc::testing
