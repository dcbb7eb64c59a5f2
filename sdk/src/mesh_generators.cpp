// Structured mesh generators: rectangle (planar or as a surface in 3D) and box of tets.
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "softafford/mesh_io.hpp"

namespace softafford {
namespace {

constexpr double kMaxNodes = 5e7;  // refuse meshes that cannot fit in memory anyway

std::string formatNumber(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

/// Number of cells along an edge of length `length` with spacing `h`; throws MeshError
/// unless h divides length within 1e-9 relative.
int cellCount(const char* generator, const char* axis, double length, double h) {
  const std::string where = std::string(generator) + ": ";
  if (!std::isfinite(length) || length <= 0)
    throw MeshError(where + "size along " + axis + " must be finite and > 0, got " +
                    formatNumber(length));
  if (!std::isfinite(h) || h <= 0)
    throw MeshError(where + "spacing must be finite and > 0, got " + formatNumber(h));
  const double cells = std::round(length / h);
  if (cells < 1 || cells > kMaxNodes)
    throw MeshError(where + "spacing " + formatNumber(h) + " gives " + formatNumber(cells) +
                    " cells along " + axis + " (size " + formatNumber(length) + ")");
  if (std::abs(cells * h - length) > 1e-9 * length)
    throw MeshError(where + "spacing " + formatNumber(h) + " does not divide the size " +
                    formatNumber(length) + " along " + axis + " (" + formatNumber(length / h) +
                    " cells)");
  return static_cast<int>(cells);
}

Mesh rectangle(double lx, double ly, double h, int dimension, const char* generator) {
  const int nx = cellCount(generator, "x", lx, h);
  const int ny = cellCount(generator, "y", ly, h);
  if (double(nx + 1) * double(ny + 1) > kMaxNodes)
    throw MeshError(std::string(generator) + ": too many nodes (" +
                    formatNumber(double(nx + 1) * double(ny + 1)) + ")");
  const double hx = lx / nx, hy = ly / ny;
  Mesh mesh;
  mesh.dimension = dimension;
  mesh.element_type = ElementType::Triangle;
  mesh.rest = Vector::Zero(dimension * (nx + 1) * (ny + 1));
  for (int row = 0; row <= ny; ++row)
    for (int col = 0; col <= nx; ++col) {
      const int node = row * (nx + 1) + col;
      mesh.rest[dimension * node] = col * hx;
      mesh.rest[dimension * node + 1] = row * hy;
    }
  // Every cell is split along the diagonal from its bottom-left to its top-right corner.
  mesh.elements.resize(2 * nx * ny, 3);
  int e = 0;
  for (int row = 0; row < ny; ++row)
    for (int col = 0; col < nx; ++col) {
      const int a = row * (nx + 1) + col, b = a + 1, d = a + nx + 1, c = d + 1;
      mesh.elements.row(e++) << a, b, c;
      mesh.elements.row(e++) << a, c, d;
    }
  mesh.source = std::string(generator) + " " + formatNumber(lx) + "x" + formatNumber(ly) +
                " h=" + formatNumber(h);
  return mesh;
}

}  // namespace

Mesh makeRectangle(double lx, double ly, double h) {
  return rectangle(lx, ly, h, 2, "rectangle");
}

Mesh makeRectangleSurface(double lx, double ly, double h) {
  return rectangle(lx, ly, h, 3, "rectangle_surface");
}

Mesh makeBox(double lx, double ly, double lz, double h) {
  const int nx = cellCount("box", "x", lx, h);
  const int ny = cellCount("box", "y", ly, h);
  const int nz = cellCount("box", "z", lz, h);
  if (double(nx + 1) * double(ny + 1) * double(nz + 1) > kMaxNodes)
    throw MeshError("box: too many nodes (" +
                    formatNumber(double(nx + 1) * double(ny + 1) * double(nz + 1)) + ")");
  const double spacing[3] = {lx / nx, ly / ny, lz / nz};
  const auto index = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  Mesh mesh;
  mesh.dimension = 3;
  mesh.element_type = ElementType::Tetrahedron;
  mesh.rest.resize(3 * (nx + 1) * (ny + 1) * (nz + 1));
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const int node = index(i, j, k);
        mesh.rest[3 * node] = i * spacing[0];
        mesh.rest[3 * node + 1] = j * spacing[1];
        mesh.rest[3 * node + 2] = k * spacing[2];
      }
  // Kuhn (Freudenthal) split: the 6 tets of a cell are the monotone paths from corner
  // (0,0,0) to (1,1,1), one per axis order. Every face is split along the diagonal through
  // its lowest corner, so neighbouring cells conform. Odd axis orders are listed with their
  // last two nodes swapped so that every tet is positively oriented.
  static constexpr std::array<std::array<int, 3>, 6> kAxisOrders = {
      {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {1, 0, 2}, {2, 1, 0}}};
  mesh.elements.resize(6 * nx * ny * nz, 4);
  int e = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (int order = 0; order < 6; ++order) {
          std::array<int, 3> corner = {i, j, k};
          std::array<int, 4> tet;
          tet[0] = index(corner[0], corner[1], corner[2]);
          for (int step = 0; step < 3; ++step) {
            ++corner[kAxisOrders[order][step]];
            tet[step + 1] = index(corner[0], corner[1], corner[2]);
          }
          if (order >= 3) std::swap(tet[2], tet[3]);
          mesh.elements.row(e++) << tet[0], tet[1], tet[2], tet[3];
        }
  mesh.source = "box " + formatNumber(lx) + "x" + formatNumber(ly) + "x" + formatNumber(lz) +
                " h=" + formatNumber(h);
  return mesh;
}

}  // namespace softafford
