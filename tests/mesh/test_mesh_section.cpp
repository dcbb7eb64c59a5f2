// The `mesh:` section: meshSchema() validation and buildMesh() (generators and files).
#include <gtest/gtest.h>

#include "gmsh_samples.hpp"
#include "mesh_test_util.hpp"
#include "softafford/mesh_io.hpp"
#include "value_builders.hpp"

namespace softafford {
namespace {

using namespace mesh_test;

Value section(Value::MapEntries entries) {
  return rooted(Value::map(std::move(entries), at(1, 1)), "model.mesh");
}

/// Validates against meshSchema() (expecting no diagnostics) and builds.
Mesh validatedBuild(Value v) {
  std::vector<Diagnostic> diagnostics;
  meshSchema()->validate(v, "sim_tissue", diagnostics);
  for (const auto& d : diagnostics) ADD_FAILURE() << d.str();
  return buildMesh(v);
}

void expectConfigError(const Value& v, const std::vector<std::string>& parts) {
  try {
    buildMesh(v);
    ADD_FAILURE() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const auto& part : parts)
      EXPECT_NE(what.find(part), std::string::npos) << "missing '" << part << "' in: " << what;
  }
}

TEST(MeshSection, GeneratesTheAuthorsRectangle) {
  const Mesh m = validatedBuild(section({{"generate", Value::string("rectangle", at(2))},
                                         {"size", reals({0.1, 0.1}, 3)},
                                         {"spacing", Value::real(0.01, at(4))}}));
  EXPECT_EQ(m.dimension, 2);
  EXPECT_EQ(m.nodeCount(), 121);
  EXPECT_EQ(m.elementCount(), 200);
  EXPECT_NEAR(m.node(98)[0], 0.1, 1e-15);
  EXPECT_NEAR(m.node(98)[1], 0.08, 1e-15);
}

TEST(MeshSection, GeneratesSurfacesAndBoxes) {
  const Mesh surface =
      validatedBuild(section({{"generate", Value::string("rectangle_surface", at(2))},
                              {"size", reals({0.1, 0.1}, 3)},
                              {"spacing", Value::real(0.01, at(4))}}));
  EXPECT_TRUE(surface.isSurface());
  EXPECT_EQ(surface.nodeCount(), 121);
  const Mesh box = validatedBuild(section({{"generate", Value::string("box", at(2))},
                                           {"size", reals({0.04, 0.02, 0.01}, 3)},
                                           {"spacing", Value::real(0.01, at(4))}}));
  EXPECT_EQ(box.element_type, ElementType::Tetrahedron);
  EXPECT_EQ(box.nodeCount(), 5 * 3 * 2);
}

TEST(MeshSection, ReadsAFileWithScaleTranslateAndReorient) {
  std::string text = kMsh1TwoTets;
  text.replace(text.find("2 4 1 1 4 20 30 40 50"), 21, "2 4 1 1 4 30 20 40 50");
  const std::string path = writeTemp("section.msh", text);
  const Mesh m = validatedBuild(section({{"file", Value::string(path, at(2))},
                                         {"scale", Value::real(0.5, at(3))},
                                         {"translate", reals({1, 0, 0}, 4)},
                                         {"reorient", Value::boolean(true, at(5))}}));
  EXPECT_EQ(m.nodeCount(), 5);
  EXPECT_NEAR(m.node(1)[0], 1.5, 1e-15);
  EXPECT_NEAR(m.elementMeasure(1), 0.125 / 3, 1e-15);
  // Without reorient the file is rejected, anchored at the file key and naming the element.
  expectConfigError(section({{"file", Value::string(path, at(2))}}),
                    {"test.yaml:2:3", "model.mesh.file", path + ":13: element 2", "inverted"});
}

TEST(MeshSection, Errors) {
  expectConfigError(section({{"generate", Value::string("rectangle", at(2))},
                             {"size", reals({0.1, 0.1}, 3)},
                             {"spacing", Value::real(0.03, at(4))}}),
                    {"test.yaml:4:3", "model.mesh.spacing", "does not divide"});
  expectConfigError(section({{"generate", Value::string("box", at(2))},
                             {"size", reals({0.1, 0.1}, 3)},
                             {"spacing", Value::real(0.01, at(4))}}),
                    {"test.yaml:3:3", "model.mesh.size", "needs 3 edge lengths"});
  expectConfigError(
      section({{"generate", Value::string("rectangle", at(2))}, {"size", reals({0.1, 0.1}, 3)}}),
      {"test.yaml:1:1", "model.mesh.spacing", "missing required key 'spacing'"});
  expectConfigError(section({{"generate", Value::string("rectangle", at(2))},
                             {"file", Value::string("a.msh", at(3))}}),
                    {"test.yaml:3:3", "either generate: or file:"});
  expectConfigError(section({}), {"test.yaml:1:1", "expected generate:"});
  expectConfigError(section({{"generate", Value::string("rectangle", at(2))},
                             {"size", reals({0.1, 0.1}, 3)},
                             {"spacing", Value::real(0.01, at(4))},
                             {"scale", Value::real(2.0, at(5))}}),
                    {"test.yaml:5:3", "'scale' applies to file:"});
  expectConfigError(section({{"file", Value::string("/nonexistent.msh", at(2))},
                             {"spacing", Value::real(0.01, at(3))}}),
                    {"test.yaml:3:3", "'spacing' applies to generate:"});
  expectConfigError(section({{"file", Value::string("/nonexistent.msh", at(2))}}),
                    {"test.yaml:2:3", "/nonexistent.msh: cannot open"});
  expectConfigError(rooted(Value::string("rectangle", at(7)), "model.mesh"),
                    {"test.yaml:7:3", "expected a map"});
}

TEST(MeshSection, SchemaRejectsBadValues) {
  Value v = section({{"generate", Value::string("hexagon", at(2))},
                     {"size", reals({0.1, -0.1}, 3)},
                     {"spacing", Value::real(0.01, at(4))}});
  std::vector<Diagnostic> diagnostics;
  meshSchema()->validate(v, "sim_tissue", diagnostics);
  EXPECT_GE(diagnostics.size(), 2u);
  ASSERT_NE(meshSchema()->find("reorient"), nullptr);
  EXPECT_EQ(meshSchema()->find("file")->type(), ParameterType::Path);
}

}  // namespace
}  // namespace softafford
