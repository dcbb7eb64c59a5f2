// Parsers of the node and element sections of Gmsh .msh files, versions 1, 2.x and 4.1.
#include <string>

#include "gmsh_text.hpp"

namespace softafford::detail {
namespace {

/// Fails unless the current line is the closing line `end` of a section.
void expectEnd(MshText& text, const std::string& end, const std::string& what, std::int64_t read,
               std::int64_t expected) {
  if (!text.next()) text.fail("unexpected end of file: missing " + end + " (file truncated?)");
  if (text.tokens()[0] != end)
    text.fail("expected " + end + " after " + std::to_string(expected) + " " + what + ", got '" +
              text.excerpt() + "'" + (read == expected ? "" : " (count mismatch)"));
}

/// Advances to the next record of a section that should hold `expected` records; fails with a
/// clear "truncated" message if the file or the section ends early.
void nextRecord(MshText& text, const std::string& section, const std::string& what,
                std::int64_t read, std::int64_t expected) {
  const std::string status = section + " ends after " + std::to_string(read) + " of " +
                             std::to_string(expected) + " " + what;
  if (!text.next()) text.fail("unexpected end of file: " + status + " (file truncated?)");
  if (text.isSection()) text.fail(status + " (got '" + text.excerpt() + "')");
}

MshNode readNode(const MshText& text, std::size_t first, std::int64_t id) {
  MshNode node{id, {0, 0, 0}, text.lineNumber()};
  for (int k = 0; k < 3; ++k)
    node.x[k] = text.real(
        first + k, "coordinate " + std::string(1, "xyz"[k]) + " of node " + std::to_string(id));
  return node;
}

/// Records one element of `type` with its node ids (at `nodes`, `count` of them).
void addElement(const MshText& text, MshContents& out, std::int64_t id, int type, std::size_t nodes,
                std::size_t count) {
  const MshElementType* known = mshElementType(type);
  const std::string name = "element " + std::to_string(id);
  if (known && static_cast<std::size_t>(known->nodes) != count)
    text.fail(name + ": a " + known->name + " (type " + std::to_string(type) + ") has " +
              std::to_string(known->nodes) + " nodes, the line gives " + std::to_string(count));
  if (type != 2 && type != 4) {
    MshSkipped& skipped = out.skipped[type];
    if (skipped.count++ == 0) skipped.first_line = text.lineNumber();
    return;
  }
  MshElement element{id, type, text.lineNumber(), {0, 0, 0, 0}};
  for (std::size_t k = 0; k < count; ++k)
    element.nodes[k] = text.integer(nodes + k, "node id of " + name);
  out.elements.push_back(element);
}

int elementType(const MshText& text, std::size_t i, const std::string& what) {
  const std::int64_t type = text.integer(i, "type of " + what);
  if (type < 0 || type > 100000) text.fail(what + ": invalid element type " + std::to_string(type));
  return static_cast<int>(type);
}

/// $NOD / $Nodes of versions 1 and 2: a count, then "id x y z" lines.
void parseLegacyNodes(MshText& text, MshContents& out, const std::string& section,
                      const std::string& end) {
  text.require("the node count of " + section);
  text.expectTokens(1, "the node count of " + section);
  const std::int64_t n = text.count(0, "node count");
  out.nodes.reserve(out.nodes.size() + n);
  for (std::int64_t i = 0; i < n; ++i) {
    nextRecord(text, section, "nodes", i, n);
    text.expectTokens(4, "a node line 'id x y z'");
    out.nodes.push_back(readNode(text, 1, text.integer(0, "node id")));
  }
  expectEnd(text, end, "nodes", n, n);
}

}  // namespace

void parseMsh1Nodes(MshText& text, MshContents& out) {
  parseLegacyNodes(text, out, "$NOD", "$ENDNOD");
}

void parseMsh2Nodes(MshText& text, MshContents& out) {
  parseLegacyNodes(text, out, "$Nodes", "$EndNodes");
}

void parseMsh1Elements(MshText& text, MshContents& out) {
  text.require("the element count of $ELM");
  text.expectTokens(1, "the element count of $ELM");
  const std::int64_t n = text.count(0, "element count");
  for (std::int64_t i = 0; i < n; ++i) {
    nextRecord(text, "$ELM", "elements", i, n);
    // id type physical-region elementary-region node-count node ids...
    if (text.size() < 5)
      text.fail("expected 'id type reg-phys reg-elem node-count nodes...', got '" + text.excerpt() +
                "'");
    const std::int64_t id = text.integer(0, "element id");
    const int type = elementType(text, 1, "element " + std::to_string(id));
    const std::int64_t count = text.integer(4, "node count of element " + std::to_string(id));
    if (count != static_cast<std::int64_t>(text.size()) - 5)
      text.fail("element " + std::to_string(id) + ": node count " + std::to_string(count) +
                " but the line lists " + std::to_string(text.size() - 5) + " nodes");
    addElement(text, out, id, type, 5, text.size() - 5);
  }
  expectEnd(text, "$ENDELM", "elements", n, n);
}

void parseMsh2Elements(MshText& text, MshContents& out) {
  text.require("the element count of $Elements");
  text.expectTokens(1, "the element count of $Elements");
  const std::int64_t n = text.count(0, "element count");
  for (std::int64_t i = 0; i < n; ++i) {
    nextRecord(text, "$Elements", "elements", i, n);
    // id type tag-count tags... node ids...
    if (text.size() < 3)
      text.fail("expected 'id type tag-count tags... nodes...', got '" + text.excerpt() + "'");
    const std::int64_t id = text.integer(0, "element id");
    const int type = elementType(text, 1, "element " + std::to_string(id));
    const std::int64_t tags = text.integer(2, "tag count of element " + std::to_string(id));
    if (tags < 0 || tags > static_cast<std::int64_t>(text.size()) - 3)
      text.fail("element " + std::to_string(id) + ": tag count " + std::to_string(tags) +
                " does not fit the line");
    const std::size_t first = 3 + static_cast<std::size_t>(tags);
    addElement(text, out, id, type, first, text.size() - first);
  }
  expectEnd(text, "$EndElements", "elements", n, n);
}

void parseMsh4Nodes(MshText& text, MshContents& out) {
  text.require("the $Nodes header");
  text.expectTokens(4, "'numEntityBlocks numNodes minNodeTag maxNodeTag'");
  const std::int64_t blocks = text.count(0, "entity block count");
  const std::int64_t n = text.count(1, "node count");
  out.nodes.reserve(out.nodes.size() + n);
  std::int64_t read = 0;
  std::vector<std::int64_t> tags;
  for (std::int64_t b = 0; b < blocks; ++b) {
    nextRecord(text, "$Nodes", "nodes", read, n);
    text.expectTokens(4, "a node block header 'entityDim entityTag parametric numNodesInBlock'");
    const std::int64_t dim = text.integer(0, "entity dimension");
    const std::int64_t parametric = text.integer(2, "parametric flag");
    const std::int64_t in_block = text.count(3, "node count of the block");
    if (dim < 0 || dim > 3) text.fail("entity dimension " + std::to_string(dim) + " not in 0..3");
    if (parametric != 0 && parametric != 1)
      text.fail("parametric flag must be 0 or 1, got " + std::to_string(parametric));
    if (in_block > n - read)
      text.fail("node blocks hold more nodes than the $Nodes header's " + std::to_string(n));
    tags.clear();
    while (static_cast<std::int64_t>(tags.size()) < in_block) {
      nextRecord(text, "$Nodes", "node tags of a block", tags.size(), in_block);
      for (std::size_t k = 0; k < text.size(); ++k) {
        if (static_cast<std::int64_t>(tags.size()) == in_block)
          text.fail("more node tags than the block's " + std::to_string(in_block));
        tags.push_back(text.integer(k, "node tag"));
      }
    }
    const std::size_t fields = 3 + (parametric ? static_cast<std::size_t>(dim) : 0);
    for (std::int64_t k = 0; k < in_block; ++k) {
      nextRecord(text, "$Nodes", "nodes", read, n);
      text.expectTokens(fields, "coordinates of node " + std::to_string(tags[k]));
      out.nodes.push_back(readNode(text, 0, tags[k]));
      ++read;
    }
  }
  if (read != n)
    text.fail("$Nodes header announces " + std::to_string(n) + " nodes, the blocks hold " +
              std::to_string(read));
  expectEnd(text, "$EndNodes", "nodes", read, n);
}

void parseMsh4Elements(MshText& text, MshContents& out) {
  text.require("the $Elements header");
  text.expectTokens(4, "'numEntityBlocks numElements minElementTag maxElementTag'");
  const std::int64_t blocks = text.count(0, "entity block count");
  const std::int64_t n = text.count(1, "element count");
  std::int64_t read = 0;
  for (std::int64_t b = 0; b < blocks; ++b) {
    nextRecord(text, "$Elements", "elements", read, n);
    text.expectTokens(4,
                      "an element block header 'entityDim entityTag elementType "
                      "numElementsInBlock'");
    const int type = elementType(text, 2, "element block");
    const std::int64_t in_block = text.count(3, "element count of the block");
    if (in_block > n - read)
      text.fail("element blocks hold more elements than the $Elements header's " +
                std::to_string(n));
    for (std::int64_t k = 0; k < in_block; ++k) {
      nextRecord(text, "$Elements", "elements", read, n);
      const std::int64_t id = text.integer(0, "element tag");
      addElement(text, out, id, type, 1, text.size() - 1);
      ++read;
    }
  }
  if (read != n)
    text.fail("$Elements header announces " + std::to_string(n) + " elements, the blocks hold " +
              std::to_string(read));
  expectEnd(text, "$EndElements", "elements", read, n);
}

}  // namespace softafford::detail
