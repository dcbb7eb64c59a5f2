// resolveNodeSet: node indices, boxes, planes, nearest nodes and unions of them.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "mesh_geometry.hpp"
#include "softafford/node_selection.hpp"
#include "softafford/parameter_schema.hpp"

namespace softafford {
namespace {

const std::vector<std::string> kSelectors = {"box", "plane", "nearest", "all"};
constexpr double kDefaultPlaneTolerance = 1e-9;  // m, as filled in by the schema

/// A point-like value of exactly d numbers.
Vector pointOf(const Mesh& mesh, const Value& v, const std::string& what) {
  if (!v.isList() && !v.isNumber())
    throw v.error("expected " + what + " as a list of " + std::to_string(mesh.dimension) +
                  " numbers, got " + v.describe());
  const Vector p = v.asVector();
  if (p.size() != mesh.dimension)
    throw v.error("expected " + what + " with " + std::to_string(mesh.dimension) +
                  " numbers (the mesh is " + std::to_string(mesh.dimension) + "D), got " +
                  std::to_string(p.size()));
  if (!p.allFinite()) throw v.error("expected finite numbers for " + what);
  return p;
}

const Value& required(const Value& map, const std::string& key, const std::string& meaning) {
  if (!map.has(key)) throw map.errorAt(key, "missing required key '" + key + "' (" + meaning + ")");
  return map.at(key);
}

void rejectUnknownKeys(const Value& map, const std::vector<std::string>& allowed,
                       const std::string& what) {
  for (const auto& [key, child] : map.asMap()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    const std::string suggestion = closestMatch(key, allowed);
    throw map.errorAt(key, "unknown key '" + key + "' in " + what +
                               (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
  }
}

Eigen::Map<const Eigen::MatrixXd> points(const Mesh& mesh) {
  return Eigen::Map<const Eigen::MatrixXd>(mesh.rest.data(), mesh.dimension, mesh.nodeCount());
}

NodeList selectBox(const Mesh& mesh, const Value& box) {
  if (!box.isMap()) throw box.error("expected {min: [..], max: [..]}, got " + box.describe());
  rejectUnknownKeys(box, {"min", "max"}, "box");
  const Vector lo = pointOf(mesh, required(box, "min", "lower corner"), "'min'");
  const Vector hi = pointOf(mesh, required(box, "max", "upper corner"), "'max'");
  if ((lo.array() > hi.array()).any())
    throw box.errorAt("max", "expected max >= min on every axis");
  // Nodes on the faces of the box count as inside, up to rounding of the coordinates.
  const double slack = 1e-9 * std::max(1.0, detail::boundingBoxDiagonal(mesh));
  NodeList out;
  const auto p = points(mesh);
  for (int i = 0; i < mesh.nodeCount(); ++i)
    if ((p.col(i).array() >= lo.array() - slack).all() &&
        (p.col(i).array() <= hi.array() + slack).all())
      out.push_back(i);
  return out;
}

NodeList selectPlane(const Mesh& mesh, const Value& plane) {
  if (!plane.isMap())
    throw plane.error("expected {point: [..], normal: [..], tolerance: x}, got " +
                      plane.describe());
  rejectUnknownKeys(plane, {"point", "normal", "tolerance"}, "plane");
  const Vector point = pointOf(mesh, required(plane, "point", "a point on the plane"), "'point'");
  const Vector normal = pointOf(mesh, required(plane, "normal", "the plane normal"), "'normal'");
  if (!(normal.norm() > 0)) throw plane.errorAt("normal", "expected a non-zero normal");
  const double tolerance =
      plane.has("tolerance") ? plane.at("tolerance").asReal() : kDefaultPlaneTolerance;
  if (!(tolerance >= 0) || !std::isfinite(tolerance))
    throw plane.errorAt("tolerance", "expected a finite distance >= 0 (m)");
  const Vector unit = normal.normalized();
  NodeList out;
  const auto p = points(mesh);
  for (int i = 0; i < mesh.nodeCount(); ++i)
    if (std::abs((p.col(i) - point).dot(unit)) <= tolerance) out.push_back(i);
  return out;
}

NodeList selectNearest(const Mesh& mesh, const Value& target) {
  const Vector point = pointOf(mesh, target, "'nearest'");
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  const auto p = points(mesh);
  for (int i = 0; i < mesh.nodeCount(); ++i) {
    const double distance = (p.col(i) - point).squaredNorm();
    if (distance < best_distance) {
      best = i;
      best_distance = distance;
    }
  }
  return best < 0 ? NodeList{} : NodeList{best};
}

NodeList selectWith(const Mesh& mesh, const Value& selector) {
  rejectUnknownKeys(selector, kSelectors, "node selector");
  if (selector.asMap().size() != 1)
    throw selector.error(
        "expected exactly one of box, plane, nearest, all (use a list for a union), got " +
        std::to_string(selector.asMap().size()));
  const auto& [key, body] = selector.asMap().front();
  NodeList out;
  if (key == "box") {
    out = selectBox(mesh, body);
  } else if (key == "plane") {
    out = selectPlane(mesh, body);
  } else if (key == "nearest") {
    out = selectNearest(mesh, body);
  } else if (body.isBool() && body.asBool()) {
    out.resize(mesh.nodeCount());
    for (int i = 0; i < mesh.nodeCount(); ++i) out[i] = i;
  } else {
    throw body.error("expected true (select every node), got " + body.describe());
  }
  if (out.empty()) throw selector.error("the " + key + " selector matches no node of the mesh");
  return out;
}

void collect(const Mesh& mesh, const Value& v, NodeList& out) {
  if (v.isInt()) {
    const std::int64_t i = v.asInt();
    if (i < 0 || i >= mesh.nodeCount())
      throw v.error("node index " + std::to_string(i) + " out of range (the mesh has " +
                    std::to_string(mesh.nodeCount()) + " nodes, 0.." +
                    std::to_string(mesh.nodeCount() - 1) + ")");
    out.push_back(static_cast<int>(i));
  } else if (v.isList()) {
    for (const Value& item : v.asList()) collect(mesh, item, out);
  } else if (v.isMap()) {
    const NodeList selected = selectWith(mesh, v);
    out.insert(out.end(), selected.begin(), selected.end());
  } else {
    throw v.error(
        "expected a node index, a list of node indices, or one of {box: ..}, {plane: ..}, "
        "{nearest: ..}, {all: true}, got " +
        v.describe());
  }
}

}  // namespace

NodeList resolveNodeSet(const Mesh& mesh, const Value& node_set) {
  NodeList out;
  collect(mesh, node_set, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (out.empty()) throw node_set.error("the node set selects no node");
  return out;
}

}  // namespace softafford
