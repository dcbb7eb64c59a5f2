#include "affordance_candidates.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "softafford/config_error.hpp"

namespace softafford::core {
namespace {

constexpr const char* kWho = "pipeline";

std::shared_ptr<const ParameterSchema> boundarySchema() {
  auto s = std::make_shared<ParameterSchema>();
  s->integer("every").optional().min(1).doc(
      "take every k-th free boundary node (ascending node index, the first one included)");
  s->real("spacing").unit("m").optional().greaterThan(0).doc(
      "take the free boundary nodes (ascending index) at least this far from every one taken");
  return s;
}

/// Unit outward normal of the boundary facet `facet` (2 nodes in 2D, 3 in 3D) of an element
/// whose remaining node is `inner`.
Vector facetNormal(const Mesh& mesh, const std::vector<int>& facet, int inner) {
  Vector n;
  if (mesh.dimension == 2) {
    const Vector t = mesh.node(facet[1]) - mesh.node(facet[0]);
    n = Vector(2);
    n << t(1), -t(0);
  } else {
    const Eigen::Vector3d a = mesh.node(facet[1]) - mesh.node(facet[0]);
    const Eigen::Vector3d b = mesh.node(facet[2]) - mesh.node(facet[0]);
    n = a.cross(b);  // |n| = twice the face area: area-weighted
  }
  if (n.dot(mesh.node(inner) - mesh.node(facet[0])) > 0) n = -n;
  return n;  // weighted by the edge's length (2D) or twice the face's area (3D)
}

}  // namespace

std::shared_ptr<const ParameterSchema> candidateGroupSchema() {
  static const auto schema = [] {
    auto s = std::make_shared<ParameterSchema>();
    s->intList("nodes").optional().doc("model nodes (exactly one of nodes and boundary)");
    s->section("boundary", boundarySchema())
        .optional()
        .doc("sample the mesh boundary (fixed nodes excluded): {every: k} or {spacing: m}");
    s->choice("action_set", std::vector<std::string>{"ball", "half_ball"})
        .defaultValue("ball")
        .doc(
            "each candidate's allowed displacement per step: a ball of affordance.action_radius, "
            "or its outward half (setup.md's half-planes), plus an optional inward ball");
    s->realVector("outward", 2, 3)
        .optional()
        .lengthInDimensions()
        .doc("outward direction of every node of the group (default: the mesh boundary's normal)");
    s->real("inward_radius")
        .unit("m")
        .defaultValue(0.0)
        .min(0.0)
        .doc("half_ball: radius of the inward ball also allowed (< action_radius; 0: none)");
    return std::shared_ptr<const ParameterSchema>(std::move(s));
  }();
  return schema;
}

MeshBoundary meshBoundary(const Mesh& mesh) {
  if (mesh.isSurface())
    throw RuntimeFault("a 3D surface mesh has no inside: give the candidates' nodes and outward");
  const int per = mesh.nodesPerElement();
  // facet (sorted nodes) -> (count, the element's other node, facet in element order)
  std::map<std::vector<int>, std::pair<int, int>> facets;
  for (int e = 0; e < mesh.elementCount(); ++e)
    for (int skip = 0; skip < per; ++skip) {
      std::vector<int> facet;
      for (int k = 0; k < per; ++k)
        if (k != skip) facet.push_back(mesh.elements(e, k));
      std::sort(facet.begin(), facet.end());
      auto [it, inserted] = facets.try_emplace(facet, 0, mesh.elements(e, skip));
      ++it->second.first;
    }
  std::map<int, Vector> normal;
  for (const auto& [facet, use] : facets) {
    if (use.first != 1) continue;
    const Vector n = facetNormal(mesh, facet, use.second);
    for (int node : facet) {
      auto [it, inserted] = normal.try_emplace(node, n);
      if (!inserted) it->second += n;
    }
  }
  MeshBoundary out;
  for (auto& [node, n] : normal) {
    out.nodes.push_back(node);
    out.normals.push_back(n.normalized());
  }
  return out;
}

std::vector<Candidate> resolveCandidates(const DeformationModel& model, const Value& groups,
                                         double radius) {
  const Mesh& mesh = model.mesh();
  const int d = mesh.dimension;
  const std::set<int> fixed(model.fixedNodes().begin(), model.fixedNodes().end());
  std::optional<MeshBoundary> boundary;
  auto boundaryNormals = [&]() -> const MeshBoundary& {
    if (!boundary) boundary = meshBoundary(mesh);
    return *boundary;
  };
  std::vector<Candidate> out;
  std::map<int, std::size_t> seen;  // node -> candidate index
  for (const Value& group : groups.asList()) {
    const bool has_nodes = group.has("nodes"), has_boundary = group.has("boundary");
    if (has_nodes == has_boundary)
      throw group.error("expected exactly one of `nodes` and `boundary`", kWho);
    const bool half = group.getString("action_set") == "half_ball";
    const double inward = group.getReal("inward_radius");
    if (inward > 0 && !half)
      throw group.errorAt("inward_radius", "expected 0 with action_set: ball", kWho);
    if (inward >= radius)
      throw group.errorAt("inward_radius",
                          "expected less than the outward radius " + std::to_string(radius) + " m",
                          kWho);
    // (node, the entry to blame)
    std::vector<std::pair<int, const Value*>> nodes;
    if (has_nodes) {
      for (const Value& entry : group.at("nodes").asList()) {
        const int node = static_cast<int>(entry.asInt());
        if (node < 0 || node >= mesh.nodeCount())
          throw entry.error("candidate node " + std::to_string(node) +
                                " is out of range (the model's mesh has " +
                                std::to_string(mesh.nodeCount()) + " nodes)",
                            kWho);
        if (fixed.count(node))
          throw entry.error("candidate node " + std::to_string(node) + " is a fixed node", kWho);
        nodes.emplace_back(node, &entry);
      }
    } else {
      const Value& b = group.at("boundary");
      if (b.has("every") == b.has("spacing"))
        throw b.error("expected exactly one of `every` and `spacing`", kWho);
      const MeshBoundary& mb = boundaryNormals();
      std::vector<int> free_nodes;
      for (int node : mb.nodes)
        if (!fixed.count(node)) free_nodes.push_back(node);
      if (b.has("every")) {
        const auto every = static_cast<std::size_t>(b.getInt("every"));
        for (std::size_t k = 0; k < free_nodes.size(); k += every)
          nodes.emplace_back(free_nodes[k], &b);
      } else {
        const double spacing = b.getReal("spacing");
        std::vector<Vector> taken;
        for (int node : free_nodes) {
          const Vector x = mesh.node(node);
          const bool far = std::all_of(taken.begin(), taken.end(), [&](const Vector& y) {
            return (x - y).norm() >= spacing * (1 - 1e-9);
          });
          if (!far) continue;
          taken.push_back(x);
          nodes.emplace_back(node, &b);
        }
      }
      if (nodes.empty()) throw b.error("selects no free boundary node", kWho);
    }
    for (const auto& [node, entry] : nodes) {
      if (auto it = seen.find(node); it != seen.end())
        throw entry->error("candidate node " + std::to_string(node) + " is listed twice", kWho);
      Candidate c;
      c.node = node;
      c.position = mesh.node(node);
      c.entry = &group;
      c.action_set.radius = radius;
      if (half) {
        Vector outward;
        if (group.has("outward")) {
          outward = group.getVector("outward");
          if (!(outward.norm() > 0))
            throw group.errorAt("outward", "expected a non-zero vector", kWho);
        } else {
          const MeshBoundary& mb = boundaryNormals();
          const auto at = std::lower_bound(mb.nodes.begin(), mb.nodes.end(), node);
          if (at == mb.nodes.end() || *at != node)
            throw entry->error("candidate node " + std::to_string(node) +
                                   " is not on the mesh boundary: give `outward` for a half_ball",
                               kWho);
          outward = mb.normals[at - mb.nodes.begin()];
        }
        c.action_set.halfspace_normals.push_back(-outward.normalized());  // n . u <= 0
        c.action_set.inward_radius = inward;
      }
      if (c.position.size() != d) throw entry->error("unexpected dimension", kWho);
      seen.emplace(node, out.size());
      out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace softafford::core
