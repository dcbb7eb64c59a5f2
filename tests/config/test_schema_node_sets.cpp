// Structural validation of NodeSet and PointRefs parameters.
#include <gtest/gtest.h>

#include "softafford/parameter_schema.hpp"
#include "yaml_value.hpp"

namespace softafford {
namespace {

struct Checked {
  Value root;
  std::vector<std::string> messages;
};

Checked check(const std::string& yaml) {
  ParameterSchema s;
  s.nodeSet("fixed").optional();
  s.pointRefs("markers").optional();
  Checked c{core::parseYamlString(yaml, "n.yaml"), {}};
  std::vector<Diagnostic> out;
  s.validate(*c.root.find("model"), "fem", out);
  for (const Diagnostic& d : out) c.messages.push_back(d.str());
  return c;
}

using Messages = std::vector<std::string>;

TEST(NodeSetSchema, AcceptsEveryDocumentedForm) {
  for (const char* form : {"3", "[0, 4, 9]", "[]", "{all: true}", "{nearest: [0.1, 0.2]}",
                           "{box: {min: [0, 0, 0], max: [1, 0.1, 1]}}",
                           "{plane: {point: [0, 0], normal: [0, 1], tolerance: 0.001}}",
                           "[2, {box: {min: [0, 0], max: [1, 1]}}, {nearest: [1, 2, 3]}]"}) {
    const Checked c = check(std::string("model: {fixed: ") + form + "}\n");
    EXPECT_TRUE(c.messages.empty()) << form << ": " << c.messages[0];
  }
}

TEST(NodeSetSchema, PlaneToleranceDefaultsAndNumbersBecomeReals) {
  const Checked c = check("model: {fixed: {plane: {point: [0, 0], normal: [0, 1]}}}\n");
  ASSERT_TRUE(c.messages.empty());
  const Value& plane = c.root.at("model").at("fixed").at("plane");
  EXPECT_DOUBLE_EQ(plane.getReal("tolerance"), 1e-9);
  EXPECT_TRUE(plane.at("normal").asList()[1].type() == Value::Type::Real);
  EXPECT_EQ(plane.at("tolerance").path(), "model.fixed.plane.tolerance");
}

TEST(NodeSetSchema, ReportsStructuralProblems) {
  EXPECT_EQ(check("model: {fixed: -1}\n").messages,
            Messages{"n.yaml:1:16: error: model.fixed (fem): expected a node index >= 0, got -1"});
  EXPECT_EQ(check("model: {fixed: abc}\n").messages,
            Messages{"n.yaml:1:16: error: model.fixed (fem): expected a node index, a list of "
                     "node indices, or one of {box: {min: [..], max: [..]}}, {plane: {point: "
                     "[..], normal: [..]}}, {nearest: [..]}, {all: true}, got string \"abc\""});
  EXPECT_EQ(check("model: {fixed: {boxx: {}}}\n").messages,
            Messages{"n.yaml:1:17: error: model.fixed.boxx (fem): unknown key 'boxx' in node "
                     "selector; did you mean 'box'? (valid keys: box, plane, nearest, all)"});
  EXPECT_EQ(check("model: {fixed: {all: true, nearest: [0, 0]}}\n").messages,
            Messages{"n.yaml:1:16: error: model.fixed (fem): expected exactly one of box, "
                     "plane, nearest, all; got all and nearest"});
  EXPECT_EQ(check("model: {fixed: {}}\n").messages,
            Messages{"n.yaml:1:16: error: model.fixed (fem): expected exactly one of box, "
                     "plane, nearest, all; got none"});
  EXPECT_EQ(check("model: {fixed: {all: false}}\n").messages,
            Messages{"n.yaml:1:22: error: model.fixed.all (fem): expected true (select every "
                     "node), got bool false"});
  EXPECT_EQ(check("model: {fixed: {nearest: [1, 2, 3, 4]}}\n").messages,
            Messages{"n.yaml:1:26: error: model.fixed.nearest (fem): expected 2 to 3 numbers, "
                     "got 4"});
  EXPECT_EQ(
      check("model:\n  fixed:\n    box: {min: [0, 0], maxx: [1, 1]}\n").messages,
      (Messages{"n.yaml:3:24: error: model.fixed.box.maxx (fem): unknown key 'maxx' in box; did "
                "you mean 'max'? (valid keys: min, max)",
                "n.yaml:3:5: error: model.fixed.box.max (fem): missing required key 'max' "
                "(upper corner [x, y(, z)], m)"}));
  EXPECT_EQ(check("model: {fixed: {box: {min: [0, 0, 0], max: [1, 1]}}}\n").messages,
            Messages{"n.yaml:1:44: error: model.fixed.box.max (fem): expected 3 numbers like "
                     "'min', got 2"});
  EXPECT_EQ(check("model: {fixed: {box: {min: [0, 2], max: [1, 1]}}}\n").messages,
            Messages{"n.yaml:1:41: error: model.fixed.box.max (fem): expected max >= min on "
                     "every axis, got min [0.0, 2.0], max [1.0, 1.0]"});
  EXPECT_EQ(
      check("model: {fixed: {plane: {point: [0, 0], normal: [0, 0], tolerance: -1}}}\n").messages,
      (Messages{"n.yaml:1:48: error: model.fixed.plane.normal (fem): expected a non-zero "
                "normal, got [0.0, 0.0]",
                "n.yaml:1:67: error: model.fixed.plane.tolerance (fem): expected a distance "
                ">= 0 (m), got integer -1"}));
  EXPECT_EQ(check("model: {fixed: [1, x, [2]]}\n").messages,
            (Messages{"n.yaml:1:20: error: model.fixed[1] (fem): expected a node index >= 0 or a "
                      "selector map ({box: ..}, {plane: ..}, {nearest: ..}, {all: true}), got "
                      "string \"x\"",
                      "n.yaml:1:23: error: model.fixed[2] (fem): expected a node index >= 0 or a "
                      "selector map ({box: ..}, {plane: ..}, {nearest: ..}, {all: true}), got "
                      "list [2]"}));
}

TEST(PointRefsSchema, IndicesAndPositions) {
  const Checked ok =
      check("model: {markers: [3, {position: [0.1, 0.2]}, {position: [1, 2, 3]}]}\n");
  EXPECT_TRUE(ok.messages.empty());
  EXPECT_TRUE(ok.root.at("model").at("markers").asList()[2].at("position").asList()[0].type() ==
              Value::Type::Real);
  EXPECT_EQ(check("model: {markers: 3}\n").messages,
            Messages{"n.yaml:1:18: error: model.markers (fem): expected a list of points (each a "
                     "node index or {position: [x, y(, z)]}), got integer 3"});
  EXPECT_EQ(
      check("model: {markers: [-1, {pos: [1, 2]}, {position: [1]}, x]}\n").messages,
      (Messages{
          "n.yaml:1:19: error: model.markers[0] (fem): expected a node index >= 0, got -1",
          "n.yaml:1:24: error: model.markers[1].pos (fem): unknown key 'pos' in point "
          "(valid keys: position)",
          "n.yaml:1:23: error: model.markers[1].position (fem): missing required key 'position' "
          "(rest coordinates [x, y(, z)], m)",
          "n.yaml:1:49: error: model.markers[2].position (fem): expected 2 to 3 numbers, got 1",
          "n.yaml:1:55: error: model.markers[3] (fem): expected a node index >= 0 or {position: "
          "[x, y(, z)]}, got string \"x\""}));
}

}  // namespace
}  // namespace softafford
