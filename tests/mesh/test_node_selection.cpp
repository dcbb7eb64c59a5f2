// resolveNodeSet: indices, box, plane, nearest, all, unions and their errors.
#include <gtest/gtest.h>

#include "softafford/mesh_io.hpp"
#include "softafford/node_selection.hpp"
#include "value_builders.hpp"

namespace softafford {
namespace {

using namespace mesh_test;

const Mesh& sheet() {
  static const Mesh mesh = makeRectangle(0.1, 0.1, 0.01);
  return mesh;
}

NodeList resolve(const Value& v) {
  return resolveNodeSet(sheet(), rooted(v, "model.fixed"));
}

void expectConfigError(const Value& v, const std::vector<std::string>& parts,
                       const Mesh& mesh = sheet()) {
  try {
    resolveNodeSet(mesh, rooted(v, "model.fixed"));
    ADD_FAILURE() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const auto& part : parts)
      EXPECT_NE(what.find(part), std::string::npos) << "missing '" << part << "' in: " << what;
  }
}

Value box(std::vector<double> lo, std::vector<double> hi, int line) {
  return entry("box",
               Value::map({{"min", reals(lo, line)}, {"max", reals(hi, line + 1)}}, at(line)));
}

TEST(NodeSet, ExplicitIndicesSortedUnique) {
  EXPECT_EQ(resolve(integers({55, 3, 98, 3}, 1)), (NodeList{3, 55, 98}));
  EXPECT_EQ(resolve(Value::integer(7, at(1))), (NodeList{7}));
  EXPECT_EQ(resolve(integers({0, 120}, 1)), (NodeList{0, 120}));
}

TEST(NodeSet, IndexOutOfRangeNamesTheEntry) {
  expectConfigError(integers({3, 121}, 4), {"test.yaml:4:5", "model.fixed[1]",
                                            "node index 121 out of range", "121 nodes"});
  expectConfigError(Value::integer(-1, at(2)), {"test.yaml:2:3", "node index -1"});
}

TEST(NodeSet, BoxSelectsTheBottomRowAndTheLeftEdge) {
  EXPECT_EQ(resolve(box({0, 0}, {0.1, 0}, 1)), (NodeList{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(resolve(box({0, 0.01}, {0, 0.09}, 1)), (NodeList{11, 22, 33, 44, 55, 66, 77, 88, 99}));
  // Coordinates computed by the generator match values written in the file.
  EXPECT_EQ(resolve(box({0.07, 0.03}, {0.07, 0.03}, 1)), (NodeList{3 * 11 + 7}));
}

TEST(NodeSet, PlaneWithTolerance) {
  const auto plane = [](std::vector<double> point, std::vector<double> normal, double tol) {
    Value body = Value::map({{"point", reals(point, 2)}, {"normal", reals(normal, 3)}}, at(2));
    if (tol >= 0) body.set("tolerance", Value::real(tol, at(4)));
    return entry("plane", body);
  };
  EXPECT_EQ(resolve(plane({0, 0.1}, {0, 1}, -1)),
            (NodeList{110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120}));
  EXPECT_EQ(resolve(plane({0, 0.1}, {0, 2}, 0.0105)).size(), 22u);  // rows 9 and 10
  // The diagonal x = y: nodes 0, 12, 24, ..., 120.
  const NodeList diagonal = resolve(plane({0, 0}, {1, -1}, 1e-12));
  ASSERT_EQ(diagonal.size(), 11u);
  for (int i = 0; i < 11; ++i) EXPECT_EQ(diagonal[i], 12 * i);
  expectConfigError(plane({0, 0.1}, {0, 0}, -1), {"non-zero normal"});
  expectConfigError(plane({0, 0.1, 0}, {0, 1}, -1),
                    {"test.yaml:2:3", "model.fixed.plane.point", "2 numbers", "got 3"});
}

TEST(NodeSet, NearestAllAndUnion) {
  EXPECT_EQ(resolve(entry("nearest", reals({0.051, 0.079}, 1))), (NodeList{93}));
  EXPECT_EQ(resolve(entry("all", Value::boolean(true, at(1)))).size(), 121u);
  const Value union_of =
      Value::list({Value::integer(120, at(1)), box({0, 0}, {0.02, 0}, 2),
                   entry("nearest", reals({0.06, 0.09}, 4)), Value::integer(1, at(5))},
                  at(1));
  EXPECT_EQ(resolve(union_of), (NodeList{0, 1, 2, 105, 120}));
}

TEST(NodeSet, EmptySelectionsAreErrors) {
  expectConfigError(box({0.2, 0.2}, {0.3, 0.3}, 6),
                    {"test.yaml:6", "box selector matches no node"});
  expectConfigError(Value::list({}, at(3)), {"test.yaml:3:3", "selects no node"});
  expectConfigError(entry("all", Value::boolean(false, at(3))), {"expected true"});
}

TEST(NodeSet, MalformedSelectors) {
  expectConfigError(entry("boxx", Value::map({}, at(2))),
                    {"unknown key 'boxx'", "did you mean 'box'"});
  Value two = box({0, 0}, {0.1, 0}, 1);
  two.set("all", Value::boolean(true, at(3)));
  expectConfigError(two, {"exactly one of box, plane, nearest, all"});
  expectConfigError(Value::string("left", at(2)), {"test.yaml:2:3", "expected a node index"});
  expectConfigError(Value::real(3.0, at(2)), {"expected a node index"});
  expectConfigError(box({0, 0}, {0.1, 0, 0}, 1), {"'max'", "2 numbers"});
  expectConfigError(box({0.1, 0}, {0, 0}, 1), {"max >= min"});
  expectConfigError(entry("box", Value::map({{"min", reals({0, 0}, 2)}}, at(2))),
                    {"missing required key 'max'"});
  expectConfigError(entry("nearest", reals({0.05}, 2)), {"2 numbers"});
}

TEST(NodeSet, PlaneOnABoxOfTets) {
  const Mesh cube = makeBox(0.02, 0.03, 0.01, 0.01);
  const Value bottom =
      entry("plane",
            Value::map({{"point", reals({0, 0, 0}, 1)}, {"normal", reals({0, 0, 1}, 2)}}, at(1)));
  const NodeList nodes = resolveNodeSet(cube, rooted(bottom, "fixed"));
  ASSERT_EQ(nodes.size(), 3u * 4u);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(nodes[i], i);
}

}  // namespace
}  // namespace softafford
