// Gmsh import of malformed files: every case is a MeshError naming the file, the line and the
// node or element; truncated, mutated and random files never crash or hang.
#include <gtest/gtest.h>

#include <random>

#include "gmsh_samples.hpp"
#include "mesh_test_util.hpp"
#include "softafford/mesh_io.hpp"

namespace softafford {
namespace {

using namespace mesh_test;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// Reads `text` as a file and expects a MeshError containing the file path and each part
/// ("@LINE" stands for "path:LINE:").
void expectMeshError(const std::string& text, const std::vector<std::string>& parts,
                     const GmshOptions& options = {}) {
  const std::string path = writeTemp("bad.msh", text);
  try {
    readGmsh(path, options);
    ADD_FAILURE() << "expected a MeshError for:\n" << text;
  } catch (const MeshError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path, 0), 0u) << what;
    for (std::string part : parts) {
      if (part[0] == '@') part = path + ":" + part.substr(1) + ":";
      EXPECT_NE(what.find(part), std::string::npos) << "missing '" << part << "' in: " << what;
    }
  }
}

TEST(GmshMalformed, DegenerateTet) {
  expectMeshError(replaced(kMsh1TwoTets, "40 0 0 1\n", "40 1 1 0\n"),
                  {"@12", "element 1 (tetrahedron", "degenerate"});
}

TEST(GmshMalformed, InvertedTetVersion41) {
  expectMeshError(replaced(kMsh41TwoTets, "4 20 30 40 50", "4 30 20 40 50"),
                  {"@32", "element 4 (tetrahedron, node ids 30 20 40 50)", "inverted"});
}

TEST(GmshMalformed, NanAndInfCoordinates) {
  expectMeshError(replaced(kMsh1TwoTets, "30 0 1 0", "30 0 nan 0"),
                  {"@5", "node 30", "coordinate y", "NaN or infinite"});
  expectMeshError(replaced(kMsh22Square, "7 1 0 0", "7 inf 0 0"), {"@11", "node 7", "NaN"});
  expectMeshError(replaced(kMsh22Square, "7 1 0 0", "7 1 1e999 0"),
                  {"@11", "coordinate y of node 7", "out of the range"});
  expectMeshError(replaced(kMsh41TwoTets, "40 50\n0 0 1\n", "40 50\n0 0 -nan\n"),
                  {"node 40", "NaN"});
}

TEST(GmshMalformed, UndefinedNodeIds) {
  expectMeshError(replaced(kMsh1TwoTets, "1 4 1 1 4 10 20 30 40", "1 4 1 1 4 10 20 30 77"),
                  {"@12", "element 1 (tetrahedron)", "node id 77 is not defined"});
  expectMeshError(replaced(kMsh22Square, "3 2 2 0 1 3 7 8", "3 2 2 0 1 3 7 -8"),
                  {"@19", "element 3 (triangle)", "node id -8"});
  expectMeshError(replaced(kMsh41TwoTets, "3 10 20 30 40", "3 10 20 30 41"),
                  {"@31", "element 3", "node id 41"});
}

TEST(GmshMalformed, RepeatedNodeIdsWithinAnElement) {
  expectMeshError(replaced(kMsh1TwoTets, "2 4 1 1 4 20 30 40 50", "2 4 1 1 4 20 30 20 50"),
                  {"@13", "element 2 (tetrahedron)", "node id 20 appears twice"});
  expectMeshError(replaced(kMsh22Square, "4 2 2 0 1 3 8 12", "4 2 2 0 1 3 8 8"),
                  {"@20", "element 4 (triangle)", "node id 8 appears twice"});
}

TEST(GmshMalformed, DuplicateNodeIds) {
  expectMeshError(replaced(kMsh1TwoTets, "99 5 5 5", "20 5 5 5"),
                  {"@6", "node id 20 defined twice (first at line 4)"});
  expectMeshError(replaced(kMsh41TwoTets, "40 50\n", "40 10\n"), {"node id 10 defined twice"});
}

TEST(GmshMalformed, NoElements) {
  expectMeshError("$NOD\n1\n1 0 0 0\n$ENDNOD\n$ELM\n0\n$ENDELM\n", {"no elements"});
  expectMeshError(
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n2 1 0 0\n"
      "$EndNodes\n$Elements\n1\n1 1 0 1 2\n$EndElements\n",
      {"no elements", "1 line (type 1)"});
  expectMeshError("$NOD\n1\n1 0 0 0\n$ENDNOD\n", {"no element section"});
  expectMeshError("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n", {"no node section"});
  expectMeshError("", {"no node section"});
}

TEST(GmshMalformed, UnusableMixedDimensions) {
  // A triangle that is not on the tetrahedra: a separate 2D part would be silently lost.
  expectMeshError(replaced(kMsh1TwoTets, "3 1 1 1 2 10 20", "3 2 1 1 3 10 20 99"),
                  {"@14", "element 3 (triangle)", "node id 99", "mix of dimensions"});
  // Hexahedra next to tetrahedra cannot be represented.
  expectMeshError(replaced(kMsh1TwoTets, "3 1 1 1 2 10 20", "3 5 1 1 8 10 20 30 40 50 99 10 20"),
                  {"@14", "1 hexahedron (type 5)", "only 4-node tetrahedra"});
  // Quadrangles in a triangle mesh.
  expectMeshError(replaced(kMsh22Square, "2 1 2 0 1 3 7", "2 3 2 0 1 3 7 8 12"),
                  {"@18", "1 quadrangle (type 3)", "only 3-node triangles"});
  // Second-order tetrahedra only.
  expectMeshError("$NOD\n1\n1 0 0 0\n$ENDNOD\n$ELM\n1\n1 11 0 0 10 1 1 1 1 1 1 1 1 1 1\n$ENDELM\n",
                  {"@7", "10-node tetrahedron (type 11)"});
}

TEST(GmshMalformed, WrongNodeCounts) {
  expectMeshError(replaced(kMsh1TwoTets, "1 4 1 1 4 10 20 30 40", "1 4 1 1 3 10 20 30 40"),
                  {"@12", "element 1", "node count 3 but the line lists 4"});
  expectMeshError(replaced(kMsh22Square, "3 2 2 0 1 3 7 8", "3 2 2 0 1 3 7 8 12"),
                  {"@19", "element 3", "triangle (type 2) has 3 nodes, the line gives 4"});
  expectMeshError(replaced(kMsh41TwoTets, "3 10 20 30 40", "3 10 20 30"),
                  {"@31", "element 3", "tetrahedron (type 4) has 4 nodes, the line gives 3"});
  expectMeshError(replaced(kMsh22Square, "3 2 2 0 1 3 7 8", "3 2 9 0 1 3 7 8"),
                  {"@19", "element 3", "tag count 9"});
}

TEST(GmshMalformed, TruncatedSections) {
  expectMeshError(kMsh1TwoTets.substr(0, kMsh1TwoTets.find("40 0 0 1")),
                  {"@2", "node count 6 is more than the rest of the file can hold", "truncated"});
  expectMeshError(kMsh1TwoTets.substr(0, kMsh1TwoTets.find("40 0 0 1")) + "\n\n\n\n",
                  {"$NOD ends after 4 of 6 nodes", "truncated"});
  expectMeshError(replaced(kMsh1TwoTets, "6\n10 0 0 0", "7\n10 0 0 0"),
                  {"@9", "$NOD ends after 6 of 7 nodes"});
  expectMeshError(kMsh22Square.substr(0, kMsh22Square.find("$EndElements")),
                  {"missing $EndElements"});
  expectMeshError(kMsh41TwoTets.substr(0, kMsh41TwoTets.find("4 20 30 40 50")),
                  {"$Elements ends after 3 of 4 elements"});
  expectMeshError(replaced(kMsh41TwoTets, "3 5 10 50", "3 6 10 50"),
                  {"announces 6 nodes, the blocks hold 5"});
  expectMeshError(replaced(kMsh41TwoTets, "3 1 0 2\n", "3 1 0 9\n"),
                  {"node blocks hold more nodes"});
}

TEST(GmshMalformed, CountsAreCappedByTheFileSize) {
  expectMeshError("$NOD\n99999999999\n1 0 0 0\n$ENDNOD\n",
                  {"@2", "node count 99999999999 is more than the rest of the file can hold"});
  expectMeshError("$NOD\n-5\n$ENDNOD\n", {"@2", "negative"});
  expectMeshError(replaced(kMsh41TwoTets, "3 4 1 4", "3000000000 4 1 4"), {"entity block count"});
  expectMeshError(replaced(kMsh22Square, "$Elements\n4\n", "$Elements\n123456789012345678901\n"),
                  {"expected an integer element count"});
}

TEST(GmshMalformed, GarbageAndUnsupportedFormats) {
  expectMeshError("hello world\n", {"@1", "not an ASCII Gmsh .msh file"});
  expectMeshError("solid cube\nfacet normal 0 0 1\n", {"@1", "expected a section header"});
  expectMeshError(replaced(kMsh22Square, "2.2 0 8", "2.2 1 8"), {"@2", "binary"});
  expectMeshError(replaced(kMsh41TwoTets, "4.1 0 8", "4 0 8"), {"unsupported .msh version 4"});
  expectMeshError(replaced(kMsh41TwoTets, "4.1 0 8", "3.0 0 8"), {"unsupported .msh version"});
  expectMeshError("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Comments\nsome text\n",
                  {"@4", "section $Comments is not closed"});
  expectMeshError("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$EndNodes\n", {"@4", "unexpected"});
  expectMeshError("$Nodes\n1\n1 0 0 0\n$EndNodes\n", {"@1", "$Nodes before $MeshFormat"});
  expectMeshError(kMsh1TwoTets + "$NOD\n0\n$ENDNOD\n", {"a second $NOD"});
  expectMeshError(replaced(kMsh1TwoTets, "10 0 0 0", "10 0 0x1 0"),
                  {"@3", "expected a number for coordinate y of node 10"});
  expectMeshError(replaced(kMsh1TwoTets, "10 0 0 0", "10 0 0"), {"@3", "'id x y z'"});
  expectMeshError(
      std::string("$NOD\n1\n1 0 0 0\n") + std::string(2000, 'x') + " " + std::string(3000, '1'),
      {"@4"});
  std::string many_fields = "$NOD\n1\n";
  for (int i = 0; i < 2000; ++i) many_fields += "1 ";
  expectMeshError(many_fields, {"@3", "more than 1024 fields"});
  expectMeshError(std::string("$NOD\n1\n1 0 \0 0\n$ENDNOD\n", 23), {"@3"});
}

TEST(GmshMalformed, MissingFile) {
  try {
    readGmsh("/nonexistent/folder/mesh.msh");
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/folder/mesh.msh: cannot open"),
              std::string::npos)
        << e.what();
  }
}

/// Every result is a mesh or a MeshError: nothing else escapes, nothing crashes.
void readOrMeshError(const std::string& path, int& errors) {
  try {
    readGmsh(path);
  } catch (const MeshError& e) {
    ++errors;
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
  }
}

TEST(GmshMalformed, EveryTruncationIsAnErrorOrAMesh) {
  for (const std::string* sample : {&kMsh1TwoTets, &kMsh22Square, &kMsh41TwoTets}) {
    int errors = 0;
    for (std::size_t length = 0; length < sample->size(); ++length)
      readOrMeshError(writeTemp("prefix.msh", sample->substr(0, length)), errors);
    // Only prefixes that end inside the final closing line's trailing newline can succeed.
    EXPECT_GE(errors, static_cast<int>(sample->size()) - 1);
  }
}

TEST(GmshMalformed, RandomMutationsAndRandomBytes) {
  std::mt19937 random(12345);
  const std::string alphabet = "0123456789 -.e$\n\tnaifEndNOD";
  int errors = 0;
  for (const std::string* sample : {&kMsh1TwoTets, &kMsh22Square, &kMsh41TwoTets})
    for (int trial = 0; trial < 150; ++trial) {
      std::string text = *sample;
      const int edits = 1 + static_cast<int>(random() % 4);
      for (int k = 0; k < edits; ++k)
        text[random() % text.size()] = alphabet[random() % alphabet.size()];
      readOrMeshError(writeTemp("mutated.msh", text), errors);
    }
  for (int trial = 0; trial < 100; ++trial) {
    std::string bytes(1 + random() % 3000, '\0');
    for (char& c : bytes) c = static_cast<char>(random() % 256);
    if (trial % 2 == 0) bytes = "$NOD\n" + bytes;
    const int before = errors;
    readOrMeshError(writeTemp("random.msh", bytes), errors);
    EXPECT_EQ(errors, before + 1);
  }
}

}  // namespace
}  // namespace softafford
