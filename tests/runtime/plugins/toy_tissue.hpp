// A toy linear "tissue" shared by the runtime test plugins: a planar grid whose nodes move by
// a Gaussian-weighted sum of the contact displacements (quasi-static, linear, exact Jacobian).
// Small and analytic, so the runtime can be tested end to end before the real models exist.
#pragma once

#include <cmath>

#include "softafford/mesh.hpp"
#include "softafford/types.hpp"

namespace softafford::testing_plugins {

/// Grid [0, size]^2 with (cells+1)^2 nodes, two CCW triangles per cell.
inline Mesh toyGrid(double size, int cells) {
  Mesh mesh;
  mesh.dimension = 2;
  mesh.element_type = ElementType::Triangle;
  const int n = cells + 1;
  mesh.rest.resize(2 * n * n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      mesh.rest[2 * (r * n + c)] = size * c / cells;
      mesh.rest[2 * (r * n + c) + 1] = size * r / cells;
    }
  mesh.elements.resize(2 * cells * cells, 3);
  int e = 0;
  for (int r = 0; r < cells; ++r)
    for (int c = 0; c < cells; ++c) {
      const int a = r * n + c, b = a + 1, d = a + n, f = d + 1;
      mesh.elements.row(e++) << a, b, f;
      mesh.elements.row(e++) << a, f, d;
    }
  mesh.source = "toy grid";
  return mesh;
}

/// Influence of a contact at `contact` on a point at `point`: exp(-|p - c|^2 / r^2).
inline double toyInfluence(const Vector& point, const Vector& contact, double radius) {
  return std::exp(-(point - contact).squaredNorm() / (radius * radius));
}

/// J (2n x 2l) of the toy model for contacts at `contacts` (2l), scaled by `gain`.
inline Matrix toyJacobian(const Mesh& mesh, const Vector& contacts, double radius, double gain) {
  const int n = mesh.nodeCount(), l = static_cast<int>(contacts.size()) / 2;
  Matrix J = Matrix::Zero(2 * n, 2 * l);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < l; ++j) {
      const double w = gain * toyInfluence(mesh.node(i), contacts.segment(2 * j, 2), radius);
      J(2 * i, 2 * j) = w;
      J(2 * i + 1, 2 * j + 1) = w;
    }
  return J;
}

}  // namespace softafford::testing_plugins
