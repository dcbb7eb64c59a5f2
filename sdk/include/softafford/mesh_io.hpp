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
/// Every cell is split along its bottom-left to top-right diagonal. nx = round(lx / h) (and
/// so on) must match lx / h within 1e-9 relative, else MeshError; the spacing actually used
/// is lx / nx so that the last column lies exactly at lx. Same rule for the other generators.
Mesh makeRectangle(double lx, double ly, double h);
/// The same rectangle as a triangle surface in 3D (z = 0), same numbering.
Mesh makeRectangleSurface(double lx, double ly, double h);
/// Box [0, lx] x [0, ly] x [0, lz] of tetrahedra (each cube cell split into 6 tets, positive
/// orientation); node = (k * (ny + 1) + j) * (nx + 1) + i.
Mesh makeBox(double lx, double ly, double lz, double h);

struct GmshOptions {
  double scale = 1.0;  ///< applied first; must be finite and > 0
  Vector translate;    ///< size d or empty; applied after scale (m)
  /// A triangle-only file whose z coordinates are all exactly 0 becomes a planar (d = 2) mesh.
  bool planar_if_flat = true;
  /// Negatively oriented tetrahedra (and clockwise planar triangles) are an error by default;
  /// with `reorient` two of their nodes are swapped instead and the count is noted. (Gmsh and
  /// the SOFA liver meshes are positively oriented; this is for files from other writers.)
  bool reorient = false;
};
/// Reads Gmsh .msh version 1 ($NOD/$ELM), 2.x ASCII or 4.1 ASCII. Keeps tetrahedra if any,
/// else triangles (planar when every z is 0 and `planar_if_flat`); lower-dimensional element
/// types (lines, points, boundary triangles of a tet mesh) are skipped and counted in `notes`.
/// Unsupported element types of the kept dimension (quads, hexahedra, second-order
/// elements, ...) are an error, since dropping them would leave holes. Node ids may be
/// non-contiguous; nodes not used by any kept element are dropped and the rest renumbered in
/// id order. Throws MeshError (message "FILE:LINE: ..." naming the node or element id) for
/// degenerate or inverted elements, NaN/Inf coordinates, undefined or repeated node ids, no
/// elements, unusable mixed dimensions (triangles off the tetrahedra), binary files,
/// unsupported versions, truncated files or any other malformed content.
Mesh readGmsh(const std::string& path, const GmshOptions& options = {},
              std::string* notes = nullptr);
/// The same for the contents of a .msh file already in memory; `name` stands for the file in
/// messages. Lines may end with LF, CRLF or CR.
Mesh readGmshText(const std::string& text, const std::string& name, const GmshOptions& options = {},
                  std::string* notes = nullptr);

/// Checks every element: indices in range and distinct, finite coordinates, measure above
/// a tolerance relative to the mesh size, and (for d = 2 triangles and tets) positive
/// orientation. Throws MeshError naming `what` (a file or generator) and the element.
void validateMesh(const Mesh& mesh, const std::string& what);

/// Schema of the `mesh:` section of a model plugin:
///   generate: rectangle | rectangle_surface | box   with size: [..] and spacing: h
///   file: path.msh  with scale (default 1), translate, reorient (default false)
/// All keys are optional in the schema; buildMesh checks which combination was given.
std::shared_ptr<const ParameterSchema> meshSchema();
/// Builds the mesh of a validated `mesh:` section. Throws ConfigError anchored at the section
/// (MeshError messages are wrapped so they carry the YAML location too).
Mesh buildMesh(const Value& mesh_section);

}  // namespace softafford
