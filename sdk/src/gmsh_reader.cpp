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

/// Turns parsed contents into a checked Mesh, step by step; every failure names the file, the
/// line and the node or element id.
class Assembler {
 public:
  Assembler(const std::string& path, const MshContents& contents, const GmshOptions& options)
      : path_(path), contents_(contents), options_(options) {}

  Mesh run(std::string* notes) {
    indexNodes();
    chooseElementType();
    collectElements();
    checkSkippedTriangles();
    Mesh mesh = toMesh();
    checkShapes(mesh);
    validateMesh(mesh, path_);
    if (notes) *notes = describe(mesh);
    return mesh;
  }

 private:
  [[noreturn]] void failAt(int line, const std::string& message) const {
    throw MeshError(path_ + ":" + std::to_string(line) + ": " + message);
  }
  std::string elementName(const detail::MshElement& e) const {
    return "element " + std::to_string(e.id) + " (" + (e.type == 4 ? "tetrahedron" : "triangle");
  }

  /// Finite coordinates and unique ids.
  void indexNodes() {
    position_of_.reserve(contents_.nodes.size());
    for (int i = 0; i < static_cast<int>(contents_.nodes.size()); ++i) {
      const detail::MshNode& node = contents_.nodes[i];
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(node.x[k]))
          failAt(node.line, "node " + std::to_string(node.id) + ": coordinate " + "xyz"[k] +
                                " is NaN or infinite");
      const auto [it, inserted] = position_of_.emplace(node.id, i);
      if (!inserted)
        failAt(node.line, "node id " + std::to_string(node.id) + " defined twice (first at line " +
                              std::to_string(contents_.nodes[it->second].line) + ")");
    }
  }

  /// The highest dimension present, which must be all tets or all triangles.
  void chooseElementType() {
    int top = -1;
    for (const auto& e : contents_.elements) top = std::max(top, e.type == 4 ? 3 : 2);
    for (const auto& [type, skipped] : contents_.skipped)
      if (const auto* known = detail::mshElementType(type)) top = std::max(top, known->dimension);
    if (top < 2) {
      std::string found;
      for (const auto& [type, skipped] : contents_.skipped)
        found += (found.empty() ? "" : ", ") + detail::mshTypeDescription(type, skipped.count);
      throw MeshError(path_ + ": no elements: the file has no triangles or tetrahedra" +
                      (found.empty() ? std::string() : " (found " + found + ")"));
    }
    for (const auto& [type, skipped] : contents_.skipped) {
      const auto* known = detail::mshElementType(type);
      if (known && known->dimension == top)
        failAt(skipped.first_line,
               detail::mshTypeDescription(type, skipped.count) + ": only " +
                   (top == 3 ? "4-node tetrahedra (type 4)" : "3-node triangles (type 2)") +
                   " are supported at the mesh's top dimension; dropping these would leave holes");
    }
    kept_type_ = top == 3 ? 4 : 2;
  }

  /// Kept elements: defined, distinct node ids; marks the nodes they use.
  void collectElements() {
    used_.assign(contents_.nodes.size(), 0);
    for (const auto& e : contents_.elements) {
      if (e.type != kept_type_) continue;
      const int k = e.type == 4 ? 4 : 3;
      for (int a = 0; a < k; ++a) {
        if (!position_of_.count(e.nodes[a]))
          failAt(e.line,
                 elementName(e) + "): node id " + std::to_string(e.nodes[a]) + " is not defined");
        for (int b = 0; b < a; ++b)
          if (e.nodes[b] == e.nodes[a])
            failAt(e.line,
                   elementName(e) + "): node id " + std::to_string(e.nodes[a]) + " appears twice");
      }
      for (int a = 0; a < k; ++a) used_[position_of_.at(e.nodes[a])] = 1;
      kept_.push_back(&e);
    }
  }

  /// Triangles of a tet mesh are skipped, but only if they lie on the tets.
  void checkSkippedTriangles() {
    if (kept_type_ != 4) return;
    for (const auto& e : contents_.elements) {
      if (e.type != 2) continue;
      ++skipped_triangles_;
      for (int a = 0; a < 3; ++a) {
        const auto it = position_of_.find(e.nodes[a]);
        if (it == position_of_.end() || !used_[it->second])
          failAt(e.line, elementName(e) + "): node id " + std::to_string(e.nodes[a]) +
                             " is not a node of any tetrahedron; a file mixing tetrahedra with "
                             "separate triangles is an unusable mix of dimensions");
      }
    }
  }

  /// Used nodes renumbered in id order, scaled and translated.
  Mesh toMesh() {
    for (int i = 0; i < static_cast<int>(used_.size()); ++i)
      if (used_[i]) order_.push_back(i);
    std::sort(order_.begin(), order_.end(),
              [&](int a, int b) { return contents_.nodes[a].id < contents_.nodes[b].id; });
    std::vector<int> new_index(contents_.nodes.size(), -1);
    for (int i = 0; i < static_cast<int>(order_.size()); ++i) new_index[order_[i]] = i;

    Mesh mesh;
    mesh.source = path_;
    mesh.element_type = kept_type_ == 4 ? ElementType::Tetrahedron : ElementType::Triangle;
    bool flat = kept_type_ == 2 && options_.planar_if_flat;
    for (int i : order_) flat = flat && contents_.nodes[i].x[2] == 0.0;
    mesh.dimension = flat ? 2 : 3;
    const int d = mesh.dimension;
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    const Index t = options_.translate.size();
    if (t == 3 || (t == 2 && d == 2)) {
      shift.head(t) = options_.translate;
    } else if (t != 0) {
      throw MeshError(path_ + ": translate has " + std::to_string(t) + " components, the mesh is " +
                      std::to_string(d) + "D");
    }
    if (d == 2 && shift.z() != 0.0)
      throw MeshError(path_ + ": the mesh is planar (all z = 0); translate z must be 0");
    mesh.rest.resize(d * static_cast<Index>(order_.size()));
    for (int i = 0; i < static_cast<int>(order_.size()); ++i)
      for (int k = 0; k < d; ++k)
        mesh.rest[d * i + k] = contents_.nodes[order_[i]].x[k] * options_.scale + shift[k];
    const int per_element = mesh.nodesPerElement();
    mesh.elements.resize(static_cast<Index>(kept_.size()), per_element);
    for (int e = 0; e < static_cast<int>(kept_.size()); ++e)
      for (int a = 0; a < per_element; ++a)
        mesh.elements(e, a) = new_index[position_of_.at(kept_[e]->nodes[a])];
    return mesh;
  }

  /// Degenerate elements fail; inverted ones fail or, with `reorient`, get two nodes swapped.
  void checkShapes(Mesh& mesh) {
    const double diagonal = detail::boundingBoxDiagonal(mesh);
    for (int e = 0; e < mesh.elementCount(); ++e) {
      bool inverted = false;
      const std::string problem = detail::elementProblem(mesh, e, diagonal, &inverted);
      if (problem.empty()) continue;
      if (inverted && options_.reorient) {
        std::swap(mesh.elements(e, 1), mesh.elements(e, 2));
        ++reoriented_;
        continue;
      }
      std::ostringstream ids;
      for (int a = 0; a < mesh.nodesPerElement(); ++a) ids << " " << kept_[e]->nodes[a];
      failAt(kept_[e]->line, elementName(*kept_[e]) + ", node ids" + ids.str() + "): " + problem +
                                 (inverted ? "; set reorient: true to swap two of its nodes" : ""));
    }
  }

  std::string describe(const Mesh& mesh) const {
    std::ostringstream out;
    out << path_ << ": Gmsh " << contents_.version << ", " << mesh.nodeCount() << " nodes, "
        << mesh.elementCount() << " " << (kept_type_ == 4 ? "tetrahedra" : "triangles")
        << (kept_type_ == 2 ? (mesh.dimension == 2 ? " (planar)" : " (surface in 3D)") : "");
    std::string skipped;
    if (skipped_triangles_ > 0) skipped = detail::mshTypeDescription(2, skipped_triangles_);
    for (const auto& [type, s] : contents_.skipped)
      skipped += (skipped.empty() ? "" : ", ") + detail::mshTypeDescription(type, s.count);
    if (!skipped.empty()) out << "; skipped " << skipped;
    const std::size_t dropped = contents_.nodes.size() - order_.size();
    if (dropped > 0) out << "; dropped " << dropped << " nodes not used by any element";
    if (reoriented_ > 0) out << "; reoriented " << reoriented_ << " inverted elements";
    return out.str();
  }

  const std::string& path_;
  const MshContents& contents_;
  const GmshOptions& options_;
  std::unordered_map<std::int64_t, int> position_of_;  ///< node id -> index in contents_.nodes
  int kept_type_ = 0;                                  ///< Gmsh type 2 or 4
  std::vector<char> used_;                             ///< per contents_.nodes entry
  std::vector<const detail::MshElement*> kept_;
  std::vector<int> order_;  ///< used nodes in id order (indices into contents_.nodes)
  std::int64_t skipped_triangles_ = 0;
  int reoriented_ = 0;
};

}  // namespace

Mesh readGmshText(const std::string& data, const std::string& path, const GmshOptions& options,
                  std::string* notes) {
  if (!std::isfinite(options.scale) || options.scale <= 0)
    throw MeshError(path + ": scale must be finite and > 0, got " + std::to_string(options.scale));
  if (!options.translate.allFinite()) throw MeshError(path + ": translate must be finite");
  MshText text(path, data);
  const MshContents contents = parseSections(text);
  return Assembler(path, contents, options).run(notes);
}

Mesh readGmsh(const std::string& path, const GmshOptions& options, std::string* notes) {
  if (!std::isfinite(options.scale) || options.scale <= 0)
    throw MeshError(path + ": scale must be finite and > 0, got " + std::to_string(options.scale));
  return readGmshText(readWholeFile(path), path, options, notes);
}

}  // namespace softafford
