// A simulation mesh: rest positions and elements.
#pragma once

#include <Eigen/Core>
#include <string>

#include "softafford/types.hpp"

namespace softafford {

enum class ElementType {
  Triangle,     ///< 3 nodes; planar if dimension == 2, a surface in space if dimension == 3
  Tetrahedron,  ///< 4 nodes, dimension == 3
};

/// Rest geometry of a mesh. Nodes are numbered 0..n-1; coordinates in m.
struct Mesh {
  int dimension = 2;  ///< coordinates per node, 2 or 3
  ElementType element_type = ElementType::Triangle;
  Vector rest;               ///< d*n rest positions, node-major
  Eigen::MatrixXi elements;  ///< one row per element, 3 (triangle) or 4 (tet) node indices
  std::string source;        ///< "rectangle 0.1x0.1 h=0.01", a file path, ...

  int nodeCount() const { return dimension == 0 ? 0 : static_cast<int>(rest.size()) / dimension; }
  int elementCount() const { return static_cast<int>(elements.rows()); }
  int nodesPerElement() const { return element_type == ElementType::Triangle ? 3 : 4; }
  bool isSurface() const { return dimension == 3 && element_type == ElementType::Triangle; }
  /// Rest position of node i (size d).
  Vector node(int i) const { return rest.segment(dimension * i, dimension); }
  /// Rest measure of element e: area of a triangle (m^2), volume of a tet (m^3).
  double elementMeasure(int e) const;
};

}  // namespace softafford
