// The `mesh:` section of model plugins: schema and construction.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "softafford/log.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford {
namespace {

constexpr std::int64_t kDefaultMaxNodes = 1000000;
constexpr std::int64_t kDefaultMaxElements = 2000000;

std::int64_t limitOf(const Value& section, const char* key, std::int64_t fallback) {
  return section.has(key) ? section.getInt(key) : fallback;
}

std::string countText(double count) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, count < 1e15 ? "%.0f" : "%.3g", count);
  return buffer;
}

/// Throws ConfigError at `anchor` of `section` when `nodes` or `elements` exceed the section's
/// max_nodes / max_elements; `what` says where the counts come from.
void checkMeshSize(const Value& section, const char* anchor, double nodes, double elements,
                   int dimension, int nodes_per_element, const std::string& what) {
  const std::int64_t max_nodes = limitOf(section, "max_nodes", kDefaultMaxNodes);
  const std::int64_t max_elements = limitOf(section, "max_elements", kDefaultMaxElements);
  const bool too_many_nodes = !(nodes <= static_cast<double>(max_nodes));
  if (!too_many_nodes && elements <= static_cast<double>(max_elements)) return;
  const double megabytes =
      (nodes * dimension * sizeof(double) + elements * nodes_per_element * sizeof(int)) / 1e6;
  char size[32];
  std::snprintf(size, sizeof size, "%.3g", megabytes);
  const char* key = too_many_nodes ? "max_nodes" : "max_elements";
  const std::string prefix = section.path().empty() ? "" : section.path() + ".";
  throw section.errorAt(
      anchor, what + " gives " + countText(nodes) + " nodes and " + countText(elements) +
                  (nodes_per_element == 4 ? " tetrahedra" : " triangles") + " (about " + size +
                  " MB for the mesh alone, and a model on it needs many " +
                  "times that), over the limit " + key + " = " +
                  std::to_string(too_many_nodes ? max_nodes : max_elements) + "; raise " + prefix +
                  key + " to allow it");
}

enum class Generator { Rectangle, RectangleSurface, Box };
constexpr auto kGenerators = choiceTable<Generator>({
    {"rectangle", Generator::Rectangle},
    {"rectangle_surface", Generator::RectangleSurface},
    {"box", Generator::Box},
});

}  // namespace

std::shared_ptr<const ParameterSchema> meshSchema() {
  static const std::shared_ptr<const ParameterSchema> schema = [] {
    auto s = std::make_shared<ParameterSchema>();
    s->choice("generate", kGenerators)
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
    s->integer("max_nodes")
        .defaultValue(kDefaultMaxNodes)
        .min(1)
        .doc(
            "bound on the mesh's nodes, checked before a mesh is generated (from size and "
            "spacing) and after a file is read: a larger mesh is a configuration error, since "
            "a model on it needs time and memory far beyond the mesh's own; raise it to allow "
            "more");
    s->integer("max_elements")
        .defaultValue(kDefaultMaxElements)
        .min(1)
        .doc("bound on the mesh's elements (triangles or tetrahedra), checked like max_nodes");
    return std::shared_ptr<const ParameterSchema>(std::move(s));
  }();
  return schema;
}

namespace {

Mesh generate(const Value& section) {
  for (const char* key : {"scale", "translate", "reorient"})
    if (section.has(key))
      throw section.errorAt(key, std::string("'") + key + "' applies to file:, not generate:");
  const Generator generator = kGenerators.read(section, "generate");
  const std::string& kind = section.getString("generate");  // for messages
  if (!section.has("size"))
    throw section.errorAt("size",
                          "missing required key 'size' (edge lengths, m) for generate: " + kind);
  if (!section.has("spacing"))
    throw section.errorAt("spacing",
                          "missing required key 'spacing' (node spacing, m) for generate: " + kind);
  const Vector size = section.getVector("size");
  const double h = section.getReal("spacing");
  const bool box = generator == Generator::Box;
  const int expected = box ? 3 : 2;
  if (size.size() != expected)
    throw section.errorAt("size", "generate: " + kind + " needs " + std::to_string(expected) +
                                      " edge lengths, got " + std::to_string(size.size()));
  // The size of the mesh, known before it is built (the generators' own rounding).
  double nodes = 1.0, cells = 1.0;
  for (Index k = 0; k < size.size(); ++k) {
    const double along =
        std::isfinite(size[k] / h) ? std::max(1.0, std::round(size[k] / h)) : 1e300;
    nodes *= along + 1.0;
    cells *= along;
  }
  std::string what = "spacing " + Value::formatReal(h) + " on size [";
  for (Index k = 0; k < size.size(); ++k) what += (k ? ", " : "") + Value::formatReal(size[k]);
  checkMeshSize(section, "spacing", nodes, cells * (box ? 6.0 : 2.0),
                generator == Generator::Rectangle ? 2 : 3, box ? 4 : 3, what + "]");
  try {
    switch (generator) {
      case Generator::Rectangle:
        return makeRectangle(size[0], size[1], h);
      case Generator::RectangleSurface:
        return makeRectangleSurface(size[0], size[1], h);
      case Generator::Box:
        break;
    }
    return makeBox(size[0], size[1], size[2], h);
  } catch (const MeshError& e) {
    throw section.errorAt("spacing", e.what());
  }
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
  checkMeshSize(section, "file", mesh.nodeCount(), static_cast<double>(mesh.elements.rows()),
                mesh.dimension, static_cast<int>(mesh.elements.cols()), "the file");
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
