// Meshes and helpers shared by the fem tests.
#pragma once

#include <Eigen/LU>
#include <cmath>

#include "fem_model.hpp"
#include "softafford/mesh.hpp"

namespace softafford::fem::testing {

/// Cook's membrane: the unit square mapped onto the quadrilateral (0,0), (48,44), (48,60),
/// (0,44) (times `scale`), n x n cells, each split into two counter-clockwise triangles along
/// alternating diagonals. Node (i, j) = j * (n + 1) + i, i along x.
inline Mesh cookMembrane(int n, double scale = 1.0) {
  Mesh mesh;
  mesh.dimension = 2;
  mesh.element_type = ElementType::Triangle;
  mesh.rest.resize(2 * (n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = 48.0 * i / n;
      const double lower = 44.0 / 48.0 * x, upper = 44.0 + 16.0 / 48.0 * x;
      const double v = static_cast<double>(j) / n;
      const int node = j * (n + 1) + i;
      mesh.rest(2 * node) = scale * x;
      mesh.rest(2 * node + 1) = scale * ((1.0 - v) * lower + v * upper);
    }
  mesh.elements.resize(2 * n * n, 3);
  int e = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      if ((i + j) % 2 == 0) {
        mesh.elements.row(e++) << a, b, d;
        mesh.elements.row(e++) << a, d, c;
      } else {
        mesh.elements.row(e++) << a, b, c;
        mesh.elements.row(e++) << b, d, c;
      }
    }
  mesh.source = "cook membrane " + std::to_string(n) + "x" + std::to_string(n);
  return mesh;
}

inline NodeList cookLeftEdge(int n) {
  NodeList nodes;
  for (int j = 0; j <= n; ++j) nodes.push_back(j * (n + 1));
  return nodes;
}

inline NodeList cookRightEdge(int n) {
  NodeList nodes;
  for (int j = 0; j <= n; ++j) nodes.push_back(j * (n + 1) + n);
  return nodes;
}

inline int cookTip(int n) {
  return (n + 1) * (n + 1) - 1;
}  // (48, 60)

/// Structured box [0,lx]x[0,ly]x[0,lz] of tets, nx x ny x nz cells, 6 tets per cell (Kuhn
/// split along the main diagonal), positively oriented. node = (k*(ny+1) + j)*(nx+1) + i.
inline Mesh boxOfTets(double lx, double ly, double lz, int nx, int ny, int nz) {
  Mesh mesh;
  mesh.dimension = 3;
  mesh.element_type = ElementType::Tetrahedron;
  auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  mesh.rest.resize(3 * (nx + 1) * (ny + 1) * (nz + 1));
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        mesh.rest.segment<3>(3 * id(i, j, k)) << lx * i / nx, ly * j / ny, lz * k / nz;
  mesh.elements.resize(6 * nx * ny * nz, 4);
  // The 6 monotone paths from corner 0 to corner 7 of the cube (bit 0: x, 1: y, 2: z).
  static const int kPaths[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4},
                                   {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
  int e = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& path : kPaths) {
          int corner = 0;
          int nodes[4];
          nodes[0] = id(i, j, k);
          for (int s = 0; s < 3; ++s) {
            corner |= path[s];
            nodes[s + 1] = id(i + (corner & 1), j + ((corner >> 1) & 1), k + ((corner >> 2) & 1));
          }
          Eigen::Matrix3d D;
          for (int s = 0; s < 3; ++s)
            D.col(s) = mesh.rest.segment<3>(3 * nodes[s + 1]) - mesh.rest.segment<3>(3 * nodes[0]);
          if (D.determinant() < 0) std::swap(nodes[2], nodes[3]);
          mesh.elements.row(e++) << nodes[0], nodes[1], nodes[2], nodes[3];
        }
  mesh.source = "box of tets";
  return mesh;
}

/// Planar rectangle [0,lx]x[0,ly], nx x ny cells split into two triangles each.
inline Mesh rectangle(double lx, double ly, int nx, int ny) {
  Mesh mesh;
  mesh.dimension = 2;
  mesh.element_type = ElementType::Triangle;
  mesh.rest.resize(2 * (nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const int node = j * (nx + 1) + i;
      mesh.rest(2 * node) = lx * i / nx;
      mesh.rest(2 * node + 1) = ly * j / ny;
    }
  mesh.elements.resize(2 * nx * ny, 3);
  int e = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
      mesh.elements.row(e++) << a, b, d;
      mesh.elements.row(e++) << a, d, c;
    }
  mesh.source = "rectangle";
  return mesh;
}

}  // namespace softafford::fem::testing
