// readGmsh: Gmsh .msh (version 1, 2.x ASCII, 4.1 ASCII) to a Mesh.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "gmsh_text.hpp"
#include "mesh_geometry.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford {
namespace {

using detail::MshContents;
using detail::MshText;

constexpr std::int64_t kMaxFileBytes = std::int64_t(1) << 31;

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshError(path + ": cannot open the file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw MeshError(path + ": cannot read the file");
  if (size > kMaxFileBytes) throw MeshError(path + ": file larger than 2 GiB");
  in.seekg(0, std::ios::beg);
  std::string data(static_cast<std::size_t>(size), '\0');
  if (size > 0 && !in.read(data.data(), size)) throw MeshError(path + ": cannot read the file");
  return data;
}

/// Skips an unknown section `$Name` up to its `$EndName` (any case, for version 1 files).
void skipSection(MshText& text, const std::string& name) {
  const int start = text.lineNumber();
  std::string end = "$end" + name.substr(1);
  std::transform(end.begin(), end.end(), end.begin(), ::tolower);
  while (text.next()) {
    const auto& token = text.tokens()[0];
    if (token.size() != end.size()) continue;
    std::string lower(token);
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    if (lower == end) return;
  }
  text.failAt(
      start, "section " + name + " is not closed (no $End" + name.substr(1) + "; file truncated?)");
}

/// Reads `$MeshFormat`: accepts ASCII 2.x and 4.1; returns "2.2" style version text.
std::string parseMeshFormat(MshText& text) {
  text.require("the $MeshFormat version line");
  text.expectTokens(3, "'version file-type data-size' in $MeshFormat");
  const std::string version(text.tokens()[0]);
  const double number = text.real(0, "version");
  const std::int64_t file_type = text.integer(1, "file type");
  if (file_type != 0)
    text.fail("binary .msh files are not supported; save the mesh as ASCII (file type " +
              std::to_string(file_type) + ")");
  const bool v2 = number >= 2.0 && number < 3.0;
  const bool v41 = std::abs(number - 4.1) < 1e-9;
  if (!v2 && !v41)
    text.fail("unsupported .msh version " + version + "; use version 1, 2.2 or 4.1 (ASCII)");
  text.require("$EndMeshFormat");
  if (text.tokens()[0] != "$EndMeshFormat")
    text.fail("expected $EndMeshFormat, got '" + text.excerpt() + "'");
  return v41 ? "4.1" : version;
}

MshContents parseSections(MshText& text) {
  MshContents contents;
  bool nodes = false, elements = false;
  const auto once = [&](bool& seen, const std::string& name) {
    if (seen) text.fail("a second " + name + " section");
    seen = true;
  };
  while (text.next()) {
    if (!text.isSection())
      text.fail("expected a section header such as $MeshFormat, $Nodes or $NOD, got '" +
                text.excerpt() + "' (not an ASCII Gmsh .msh file?)");
    const std::string name(text.tokens()[0]);
    if (text.size() != 1) text.fail("unexpected text after " + name + ": '" + text.excerpt() + "'");
    if (name == "$MeshFormat") {
      if (!contents.version.empty()) text.fail("unexpected $MeshFormat (version already set)");
      contents.version = parseMeshFormat(text);
    } else if (name == "$NOD" || name == "$ELM") {
      if (!contents.version.empty() && contents.version != "1")
        text.fail(name + " (a version 1 section) in a version " + contents.version + " file");
      contents.version = "1";
      if (name == "$NOD") {
        once(nodes, name);
        detail::parseMsh1Nodes(text, contents);
      } else {
        once(elements, name);
        detail::parseMsh1Elements(text, contents);
      }
    } else if (name == "$Nodes" || name == "$Elements") {
      if (contents.version.empty() || contents.version == "1")
        text.fail(name + " before $MeshFormat");
      const bool v4 = contents.version == "4.1";
      if (name == "$Nodes") {
        once(nodes, name);
        v4 ? detail::parseMsh4Nodes(text, contents) : detail::parseMsh2Nodes(text, contents);
      } else {
        once(elements, name);
        v4 ? detail::parseMsh4Elements(text, contents) : detail::parseMsh2Elements(text, contents);
      }
    } else if (name.rfind("$End", 0) == 0 || name.rfind("$END", 0) == 0) {
      text.fail("unexpected " + name + " without its opening section");
    } else {
      skipSection(text, name);
    }
  }
  if (!nodes) throw MeshError(text.path() + ": no node section ($Nodes or $NOD)");
  if (!elements) throw MeshError(text.path() + ": no element section ($Elements or $ELM)");
  return contents;
}

}  // namespace

Mesh readGmsh(const std::string& path, const GmshOptions& options, std::string* notes) {
  if (!std::isfinite(options.scale) || options.scale <= 0)
    throw MeshError(path + ": scale must be finite and > 0, got " + std::to_string(options.scale));
  if (!options.translate.allFinite()) throw MeshError(path + ": translate must be finite");
  const std::string data = readWholeFile(path);
  MshText text(path, data);
  const MshContents contents = parseSections(text);
  const auto failAt = [&](int line, const std::string& message) -> void {
    throw MeshError(path + ":" + std::to_string(line) + ": " + message);
  };

  // Nodes: finite coordinates, unique ids.
  std::unordered_map<std::int64_t, int> position_of;
  position_of.reserve(contents.nodes.size());
  for (int i = 0; i < static_cast<int>(contents.nodes.size()); ++i) {
    const detail::MshNode& node = contents.nodes[i];
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(node.x[k]))
        failAt(node.line, "node " + std::to_string(node.id) + ": coordinate " + "xyz"[k] +
                              " is NaN or infinite");
    const auto [it, inserted] = position_of.emplace(node.id, i);
    if (!inserted)
      failAt(node.line, "node id " + std::to_string(node.id) + " defined twice (first at line " +
                            std::to_string(contents.nodes[it->second].line) + ")");
  }

  // Which elements to keep: the highest dimension present, which must be all tets or all
  // triangles.
  int top_dimension = -1;
  bool has[5] = {false, false, false, false, false};
  for (const auto& e : contents.elements) has[e.type] = true;
  if (has[2]) top_dimension = 2;
  if (has[4]) top_dimension = 3;
  for (const auto& [type, skipped] : contents.skipped)
    if (const auto* known = detail::mshElementType(type))
      top_dimension = std::max(top_dimension, known->dimension);
  if (top_dimension < 2) {
    std::string found;
    for (const auto& [type, skipped] : contents.skipped)
      found += (found.empty() ? "" : ", ") + detail::mshTypeDescription(type, skipped.count);
    throw MeshError(path + ": no elements: the file has no triangles or tetrahedra" +
                    (found.empty() ? std::string() : " (found " + found + ")"));
  }
  for (const auto& [type, skipped] : contents.skipped) {
    const auto* known = detail::mshElementType(type);
    if (known && known->dimension == top_dimension)
      failAt(skipped.first_line,
             detail::mshTypeDescription(type, skipped.count) + ": only " +
                 (top_dimension == 3 ? "4-node tetrahedra (type 4)" : "3-node triangles (type 2)") +
                 " are supported at the mesh's top dimension; dropping these would leave holes");
  }
  const int kept_type = top_dimension == 3 ? 4 : 2;
  const char* kept_name = top_dimension == 3 ? "tetrahedron" : "triangle";

  // Node references of kept elements.
  std::vector<char> used(contents.nodes.size(), 0);
  std::vector<const detail::MshElement*> kept;
  for (const auto& e : contents.elements) {
    if (e.type != kept_type) continue;
    const int k = e.type == 4 ? 4 : 3;
    const std::string name = "element " + std::to_string(e.id) + " (" + kept_name + ")";
    for (int a = 0; a < k; ++a) {
      if (!position_of.count(e.nodes[a]))
        failAt(e.line, name + ": node id " + std::to_string(e.nodes[a]) + " is not defined");
      for (int b = 0; b < a; ++b)
        if (e.nodes[b] == e.nodes[a])
          failAt(e.line, name + ": node id " + std::to_string(e.nodes[a]) + " appears twice");
    }
    for (int a = 0; a < k; ++a) used[position_of.at(e.nodes[a])] = 1;
    kept.push_back(&e);
  }
  std::int64_t skipped_triangles = 0;
  if (kept_type == 4)
    for (const auto& e : contents.elements) {
      if (e.type != 2) continue;
      ++skipped_triangles;
      for (int a = 0; a < 3; ++a) {
        const auto it = position_of.find(e.nodes[a]);
        if (it == position_of.end() || !used[it->second])
          failAt(e.line, "element " + std::to_string(e.id) + " (triangle): node id " +
                             std::to_string(e.nodes[a]) +
                             " is not a node of any tetrahedron; a file mixing tetrahedra with "
                             "separate triangles is an unusable mix of dimensions");
      }
    }

  // Renumber the used nodes in id order.
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(used.size()); ++i)
    if (used[i]) order.push_back(i);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return contents.nodes[a].id < contents.nodes[b].id; });
  std::vector<int> new_index(contents.nodes.size(), -1);
  for (int i = 0; i < static_cast<int>(order.size()); ++i) new_index[order[i]] = i;

  Mesh mesh;
  mesh.source = path;
  mesh.element_type = kept_type == 4 ? ElementType::Tetrahedron : ElementType::Triangle;
  bool flat = kept_type == 2 && options.planar_if_flat;
  for (int i : order) flat = flat && contents.nodes[i].x[2] == 0.0;
  mesh.dimension = flat ? 2 : 3;
  const int d = mesh.dimension;
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  const Index t = options.translate.size();
  if (t == 3 || (t == 2 && d == 2)) {
    shift.head(t) = options.translate;
  } else if (t != 0) {
    throw MeshError(path + ": translate has " + std::to_string(t) + " components, the mesh is " +
                    std::to_string(d) + "D");
  }
  if (d == 2 && shift.z() != 0.0)
    throw MeshError(path + ": the mesh is planar (all z = 0); translate z must be 0");
  mesh.rest.resize(d * static_cast<Index>(order.size()));
  for (int i = 0; i < static_cast<int>(order.size()); ++i)
    for (int k = 0; k < d; ++k)
      mesh.rest[d * i + k] = contents.nodes[order[i]].x[k] * options.scale + shift[k];
  const int per_element = mesh.nodesPerElement();
  mesh.elements.resize(static_cast<Index>(kept.size()), per_element);
  for (int e = 0; e < static_cast<int>(kept.size()); ++e)
    for (int a = 0; a < per_element; ++a)
      mesh.elements(e, a) = new_index[position_of.at(kept[e]->nodes[a])];

  // Element shapes.
  const double diagonal = detail::boundingBoxDiagonal(mesh);
  int reoriented = 0;
  for (int e = 0; e < mesh.elementCount(); ++e) {
    bool inverted = false;
    const std::string problem = detail::elementProblem(mesh, e, diagonal, &inverted);
    if (problem.empty()) continue;
    if (inverted && options.reorient) {
      std::swap(mesh.elements(e, 1), mesh.elements(e, 2));
      ++reoriented;
      continue;
    }
    std::ostringstream ids;
    for (int a = 0; a < per_element; ++a) ids << " " << kept[e]->nodes[a];
    failAt(kept[e]->line, "element " + std::to_string(kept[e]->id) + " (" + kept_name +
                              ", node ids" + ids.str() + "): " + problem +
                              (inverted ? "; set reorient: true to swap two of its nodes" : ""));
  }
  validateMesh(mesh, path);

  if (notes) {
    std::ostringstream out;
    out << path << ": Gmsh " << contents.version << ", " << mesh.nodeCount() << " nodes, "
        << mesh.elementCount() << " " << (kept_type == 4 ? "tetrahedra" : "triangles")
        << (kept_type == 2 ? (d == 2 ? " (planar)" : " (surface in 3D)") : "");
    std::string skipped;
    if (skipped_triangles > 0) skipped = detail::mshTypeDescription(2, skipped_triangles);
    for (const auto& [type, s] : contents.skipped)
      skipped += (skipped.empty() ? "" : ", ") + detail::mshTypeDescription(type, s.count);
    if (!skipped.empty()) out << "; skipped " << skipped;
    const std::size_t dropped = contents.nodes.size() - order.size();
    if (dropped > 0) out << "; dropped " << dropped << " nodes not used by any element";
    if (reoriented > 0) out << "; reoriented " << reoriented << " inverted elements";
    *notes = out.str();
  }
  return mesh;
}

}  // namespace softafford
