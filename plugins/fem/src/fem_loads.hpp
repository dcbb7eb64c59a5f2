// External loads of the FEM model: nodal forces and uniform tractions on boundary facets.
//
// Loads are dead loads: fixed in direction and magnitude, given in the reference
// configuration. A traction acts on the boundary facets (edges of planar triangles, faces
// of tetrahedra) whose nodes all belong to the given node set; linear elements give each
// facet node an equal share of traction * facet area (2D: edge length * thickness).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "softafford/mesh.hpp"
#include "softafford/types.hpp"

namespace softafford::fem {

struct LoadSpec {
  enum class Kind {
    NodalForce,  ///< `value` (N) on every node of the set
    Traction,    ///< `value` (Pa = N/m^2, per reference area) on the set's boundary facets
    TotalForce,  ///< `value` (N) in total, spread as a uniform traction over those facets
  };
  Kind kind = Kind::NodalForce;
  NodeList nodes;
  Vector value;  ///< size d
};

/// A boundary facet: 2 (edge) or 3 (triangle) node indices, and its reference area in m^2
/// (2D: edge length times thickness).
struct BoundaryFacet {
  std::array<int, 3> nodes{-1, -1, -1};
  int node_count = 0;
  double area = 0.0;
};

/// The facets of the mesh that belong to exactly one element.
std::vector<BoundaryFacet> boundaryFacets(const Mesh& mesh, double thickness);

/// The nodal force vector (d*n, N) of all loads. Throws std::invalid_argument naming the
/// load (by its index) for a wrong-size value or a traction set without boundary facets.
Vector assembleLoads(const Mesh& mesh, double thickness, const std::vector<LoadSpec>& loads);

}  // namespace softafford::fem
