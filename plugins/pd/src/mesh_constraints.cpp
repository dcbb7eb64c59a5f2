#include "mesh_constraints.hpp"

#include <Eigen/LU>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "softafford/mesh_io.hpp"

namespace softafford::pd {

namespace {

double cotangent(const Eigen::Vector3d& apex, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = a - apex, v = b - apex;
  return u.dot(v) / std::max(u.cross(v).norm(), 1e-300);
}

void appendConstraint(ConstraintGroup& g, const int* nodes, const Eigen::MatrixXd& G,
                      double weight) {
  for (int a = 0; a < g.nodes_per; ++a) g.nodes.push_back(nodes[a]);
  for (int c = 0; c < G.cols(); ++c)
    for (int a = 0; a < G.rows(); ++a) g.G.push_back(G(a, c));
  g.weight.push_back(weight);
}

}  // namespace

Eigen::Vector4d hingeStencil(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1,
                             const Eigen::Vector3d& x2, const Eigen::Vector3d& x3) {
  const double cot_a0 = cotangent(x0, x1, x2), cot_a1 = cotangent(x1, x0, x2);  // triangle 0 1 2
  const double cot_b0 = cotangent(x0, x1, x3), cot_b1 = cotangent(x1, x0, x3);  // triangle 0 1 3
  return Eigen::Vector4d(cot_a1 + cot_b1, cot_a0 + cot_b0, -(cot_a0 + cot_a1), -(cot_b0 + cot_b1));
}

MeshConstraints buildMeshConstraints(const Mesh& mesh, const MaterialSettings& material) {
  MeshConstraints out;
  const int d = mesh.dimension, n = mesh.nodeCount(), NN = mesh.nodesPerElement();
  const bool tets = mesh.element_type == ElementType::Tetrahedron;
  const int K = tets ? 3 : 2;
  const double thickness = tets ? 1.0 : material.thickness;
  out.node_mass = Vector::Zero(n);
  out.shapes.cols = K;

  ConstraintGroup strain, volume;
  strain.kind = ProjectionKind::Rotation;
  volume.kind = ProjectionKind::Volume;
  for (ConstraintGroup* g : {&strain, &volume}) {
    g->dim = d;
    g->cols = K;
    g->nodes_per = NN;
  }
  volume.range_min = strain.range_min = material.volume_min;
  volume.range_max = strain.range_max = material.volume_max;
  const double strain_stiffness = material.strain_stiffness.value_or(2.0 * material.mu());
  const double volume_stiffness = material.volume_stiffness.value_or(K * material.lambda());

  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(NN, K);  // D_s = X_e^T B
  for (int c = 0; c < K; ++c) {
    B(0, c) = -1.0;
    B(c + 1, c) = 1.0;
  }
  for (int e = 0; e < mesh.elementCount(); ++e) {
    int nodes[4];
    for (int a = 0; a < NN; ++a) nodes[a] = mesh.elements(e, a);
    Eigen::MatrixXd Dm(K, K);
    if (!mesh.isSurface()) {
      for (int c = 0; c < K; ++c) Dm.col(c) = mesh.node(nodes[c + 1]) - mesh.node(nodes[0]);
    } else {
      const Eigen::Vector3d p0 = mesh.node(nodes[0]), d1 = mesh.node(nodes[1]) - p0,
                            d2 = mesh.node(nodes[2]) - p0;
      const Eigen::Vector3d e1 = d1.normalized();
      const Eigen::Vector3d e2 = (d2 - d2.dot(e1) * e1).normalized();
      Dm << e1.dot(d1), e1.dot(d2), e2.dot(d1), e2.dot(d2);
    }
    const double det = Dm.determinant();
    const double measure = std::abs(det) / (K == 2 ? 2.0 : 6.0);
    if (!(measure > 0.0) || !std::isfinite(det))
      throw MeshError("pd: element " + std::to_string(e) + " is degenerate (measure " +
                      std::to_string(measure) + ")");
    const Eigen::MatrixXd G = B * Dm.inverse();
    for (int c = 0; c < K; ++c)
      for (int a = 0; a < NN; ++a) out.shapes.G.push_back(G(a, c));
    out.shapes.measure.push_back(measure);
    const double V = measure * thickness;
    for (int a = 0; a < NN; ++a) out.node_mass(nodes[a]) += material.density * V / NN;
    const bool with_volume = material.volume_enabled && volume_stiffness > 0.0;
    if (material.strain_enabled && with_volume) {  // one fused constraint (constraint_group.hpp)
      appendConstraint(strain, nodes, G, (strain_stiffness + volume_stiffness) * V);
      strain.volume_weight.push_back(volume_stiffness * V);
    } else if (material.strain_enabled) {
      appendConstraint(strain, nodes, G, strain_stiffness * V);
    } else if (with_volume) {
      appendConstraint(volume, nodes, G, volume_stiffness * V);
    }
  }
  if (strain.count() > 0) out.groups.push_back(std::move(strain));
  if (volume.count() > 0) out.groups.push_back(std::move(volume));

  if (mesh.isSurface() && material.bending_enabled && material.bending_stiffness > 0.0) {
    ConstraintGroup bend;
    bend.kind = ProjectionKind::Bending;
    bend.dim = 3;
    bend.cols = 1;
    bend.nodes_per = 4;
    // edge (lo, hi) -> (opposite vertex, triangle) of the triangles sharing it
    std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges;
    for (int e = 0; e < mesh.elementCount(); ++e)
      for (int k = 0; k < 3; ++k) {
        const int a = mesh.elements(e, k), b = mesh.elements(e, (k + 1) % 3),
                  o = mesh.elements(e, (k + 2) % 3);
        edges[{std::min(a, b), std::max(a, b)}].push_back({o, e});
      }
    for (const auto& [edge, opposite] : edges) {
      if (opposite.size() != 2) continue;  // boundary or non-manifold edge
      const int nodes[4] = {edge.first, edge.second, opposite[0].first, opposite[1].first};
      const Eigen::Vector3d x0 = mesh.node(nodes[0]), x1 = mesh.node(nodes[1]),
                            x2 = mesh.node(nodes[2]), x3 = mesh.node(nodes[3]);
      const Eigen::Vector4d c = hingeStencil(x0, x1, x2, x3);
      const Eigen::Vector3d rest = c(0) * x0 + c(1) * x1 + c(2) * x2 + c(3) * x3;
      const double area0 = out.shapes.measure[opposite[0].second];
      const double area1 = out.shapes.measure[opposite[1].second];
      const double scale = c.cwiseAbs().sum() * (x1 - x0).norm();
      appendConstraint(bend, nodes, Eigen::MatrixXd(c),
                       material.bending_stiffness * 3.0 / (area0 + area1));
      bend.rest_norm.push_back(rest.norm() <= 1e-12 * scale ? 0.0 : rest.norm());
    }
    if (bend.count() > 0) out.groups.push_back(std::move(bend));
  }
  return out;
}

}  // namespace softafford::pd
