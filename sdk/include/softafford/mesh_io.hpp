// Mesh generators, Gmsh import and the `mesh:` YAML section.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "softafford/mesh.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/value.hpp"

namespace softafford {

/// A malformed mesh or mesh file. The message names the file and the node or element.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Planar rectangle [0, lx] x [0, ly] with spacing h (d = 2), two triangles per cell,
/// counter-clockwise. Nodes row by row from the bottom-left: node = row * (nx + 1) + col,
/// x = col * h, y = row * h. Lx = Ly = 0.1, h = 0.01 gives the authors' 121-node mesh.
Mesh makeRectangle(double lx, double ly, double h);
/// The same rectangle as a triangle surface in 3D (z = 0), same numbering.
Mesh makeRectangleSurface(double lx, double ly, double h);
/// Box [0, lx] x [0, ly] x [0, lz] of tetrahedra (each cube cell split into 6 tets, positive
/// orientation); node = (k * (ny + 1) + j) * (nx + 1) + i.
Mesh makeBox(double lx, double ly, double lz, double h);

struct GmshOptions {
  double scale = 1.0;       ///< applied first
  Vector translate;         ///< size d or empty; applied after scale
};
/// Reads Gmsh .msh version 1 ($NOD/$ELM), 2.2 ASCII or 4.1 ASCII. Keeps tetrahedra if any,
/// else triangles (planar when every z is 0 and `planar_if_flat`); other element types are
/// skipped and counted in `notes`. Node ids may be non-contiguous; nodes not used by any
/// kept element are dropped and the rest renumbered in id order.
/// Throws MeshError for degenerate or inverted elements, NaN/Inf coordinates, out-of-range
/// or repeated indices, no elements, unusable mixed dimensions, or any malformed content.
Mesh readGmsh(const std::string& path, const GmshOptions& options = {},
              std::string* notes = nullptr);

/// Checks every element: indices in range and distinct, finite coordinates, measure above
/// a tolerance relative to the mesh size, and (for d = 2 triangles and tets) positive
/// orientation. Throws MeshError naming `what` (a file or generator) and the element.
void validateMesh(const Mesh& mesh, const std::string& what);

/// Schema of the `mesh:` section of a model plugin:
///   generate: rectangle | rectangle_surface | box   with size: [..] and spacing: h
///   file: path.msh  with scale, translate
std::shared_ptr<const ParameterSchema> meshSchema();
/// Builds the mesh of a validated `mesh:` section. Throws ConfigError anchored at the section
/// (MeshError messages are wrapped so they carry the YAML location too).
Mesh buildMesh(const Value& mesh_section);

}  // namespace softafford
