// The `mesh:` section of model plugins: schema and construction.
#include <memory>

#include "softafford/log.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford {

std::shared_ptr<const ParameterSchema> meshSchema() {
  static const std::shared_ptr<const ParameterSchema> schema = [] {
    auto s = std::make_shared<ParameterSchema>();
    s->choice("generate", {"rectangle", "rectangle_surface", "box"})
        .optional()
        .doc(
            "structured mesh: planar rectangle (2D), rectangle as a surface in 3D (z = 0), or "
            "box of tetrahedra; give size and spacing. Exclusive with file");
    s->realVector("size", 2, 3)
        .unit("m")
        .greaterThan(0)
        .optional()
        .doc("edge lengths [Lx, Ly] (rectangle) or [Lx, Ly, Lz] (box), from the origin");
    s->real("spacing").unit("m").greaterThan(0).optional().doc(
        "node spacing h; must divide every edge length (within 1e-9 relative)");
    s->path("file").optional().doc(
        "Gmsh .msh file (version 1, 2.2 or 4.1 ASCII): tetrahedra if any, else triangles");
    s->real("scale").unit("").greaterThan(0).optional().doc(
        "factor applied to the file's coordinates (default 1)");
    s->realVector("translate", 2, 3)
        .unit("m")
        .optional()
        .doc("offset added after scaling (size d)");
    s->boolean("reorient")
        .optional()
        .doc("swap two nodes of inverted elements instead of rejecting the file (default false)");
    return std::shared_ptr<const ParameterSchema>(std::move(s));
  }();
  return schema;
}

namespace {

Mesh generate(const Value& section) {
  for (const char* key : {"scale", "translate", "reorient"})
    if (section.has(key))
      throw section.errorAt(key, std::string("'") + key + "' applies to file:, not generate:");
  const std::string& kind = section.getString("generate");
  if (!section.has("size"))
    throw section.errorAt("size",
                          "missing required key 'size' (edge lengths, m) for generate: " + kind);
  if (!section.has("spacing"))
    throw section.errorAt("spacing",
                          "missing required key 'spacing' (node spacing, m) for generate: " + kind);
  const Vector size = section.getVector("size");
  const double h = section.getReal("spacing");
  const int expected = kind == "box" ? 3 : 2;
  if (size.size() != expected)
    throw section.errorAt("size", "generate: " + kind + " needs " + std::to_string(expected) +
                                      " edge lengths, got " + std::to_string(size.size()));
  try {
    if (kind == "rectangle") return makeRectangle(size[0], size[1], h);
    if (kind == "rectangle_surface") return makeRectangleSurface(size[0], size[1], h);
    if (kind == "box") return makeBox(size[0], size[1], size[2], h);
  } catch (const MeshError& e) {
    throw section.errorAt("spacing", e.what());
  }
  throw section.errorAt("generate", "unknown generator '" + kind +
                                        "' (expected rectangle, rectangle_surface or box)");
}

Mesh load(const Value& section) {
  for (const char* key : {"size", "spacing"})
    if (section.has(key))
      throw section.errorAt(key, std::string("'") + key + "' applies to generate:, not file:");
  GmshOptions options;
  if (section.has("scale")) options.scale = section.getReal("scale");
  if (section.has("translate")) options.translate = section.getVector("translate");
  if (section.has("reorient")) options.reorient = section.getBool("reorient");
  std::string notes;
  Mesh mesh;
  try {
    mesh = readGmsh(section.getString("file"), options, &notes);
  } catch (const MeshError& e) {
    throw section.errorAt("file", e.what());
  }
  stderrLogger().info("mesh", notes);
  return mesh;
}

}  // namespace

Mesh buildMesh(const Value& mesh_section) {
  if (!mesh_section.isMap())
    throw mesh_section.error("expected a map with generate: (and size, spacing) or file:, got " +
                             mesh_section.describe());
  const bool generated = mesh_section.has("generate");
  const bool from_file = mesh_section.has("file");
  if (generated && from_file)
    throw mesh_section.errorAt("file", "give either generate: or file:, not both");
  if (!generated && !from_file)
    throw mesh_section.error(
        "expected generate: (rectangle, rectangle_surface or box, with size and spacing) or "
        "file: (a Gmsh .msh)");
  return generated ? generate(mesh_section) : load(mesh_section);
}

}  // namespace softafford
