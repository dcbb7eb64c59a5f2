#include "pipeline_points.hpp"

#include <algorithm>
#include <limits>

#include "config_anchor.hpp"
#include "softafford/contact_nodes.hpp"

namespace softafford::core {
namespace {

/// Rest positions of a PointRefs list: node indices and embedded positions of the model's
/// mesh, or (without a model) world reference nodes and literal positions.
struct ResolvedPoints {
  Vector rest;                          // d*count
  std::vector<EmbeddedPoint> embedded;  // model embedding (with a model)
};

int nearestNode(const Mesh& mesh, const Vector& point) {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < mesh.nodeCount(); ++i) {
    const double distance = (mesh.node(i) - point).squaredNorm();
    if (distance < best_distance) best_distance = distance, best = i;
  }
  return best;
}

ResolvedPoints resolveOnModel(const DeformationModel& model, const Value& refs) {
  ResolvedPoints out;
  out.embedded = resolvePointRefs(model.mesh(), refs);
  const int d = model.dimension();
  out.rest = Vector::Zero(d * static_cast<int>(out.embedded.size()));
  for (std::size_t k = 0; k < out.embedded.size(); ++k)
    for (std::size_t j = 0; j < out.embedded[k].nodes.size(); ++j)
      out.rest.segment(d * k, d) +=
          out.embedded[k].weights[j] * model.mesh().node(out.embedded[k].nodes[j]);
  return out;
}

ResolvedPoints resolveWithoutModel(const SensorSource* reference, const Value& refs, int& d) {
  ResolvedPoints out;
  std::vector<Vector> points;
  for (const Value& entry : refs.asList()) {
    if (entry.isInt()) {
      std::optional<Vector> p =
          reference ? reference->referenceNodePosition(static_cast<int>(entry.asInt()))
                    : std::nullopt;
      if (!p) {
        throw entry.error("node index " + std::to_string(entry.asInt()) +
                              " needs a model (or a world with an index mesh) to resolve; "
                              "give {position: [..]} instead",
                          "pipeline");
      }
      points.push_back(*p);
    } else {
      points.push_back(entry.at("position").asVector());
    }
    if (d == 0) d = static_cast<int>(points.back().size());
    if (points.back().size() != d)
      throw entry.error("expected a point of dimension " + std::to_string(d), "pipeline");
  }
  out.rest.resize(d * static_cast<int>(points.size()));
  for (std::size_t k = 0; k < points.size(); ++k) out.rest.segment(d * k, d) = points[k];
  return out;
}

/// A contact may not be a fixed node of the model, nor the node of another contact: checked
/// here, at the list entry, before the model is told (DeformationModel::setContacts).
void checkContactNodes(const DeformationModel& model, const Value& contacts,
                       const NodeList& nodes) {
  const auto problem = findContactNodeProblem(nodes, model.mesh().nodeCount(), model.fixedNodes());
  const auto& entries = contacts.asList();
  if (!problem || problem->index >= entries.size()) return;
  const Value& entry = entries[problem->index];
  const std::string resolved =
      entry.isInt() ? "contact node " + std::to_string(problem->node)
                    : "this contact resolves to node " + std::to_string(problem->node);
  switch (problem->kind) {
    case ContactNodeProblem::Kind::Fixed:
      throw entry.error(resolved + ", a fixed node of the model", "pipeline");
    case ContactNodeProblem::Kind::Repeated:
      throw entry.error(resolved + ", as contacts[" + std::to_string(problem->first) +
                            "] does: it is listed twice",
                        "pipeline");
    case ContactNodeProblem::Kind::OutOfRange:
      break;
  }
  throw entry.error(problem->message(), "pipeline");
}

}  // namespace

NodeList resolveContactNodes(const DeformationModel& model, const Value& contacts,
                             Vector* rest_positions) {
  const ResolvedPoints points = resolveOnModel(model, contacts);
  const int d = model.dimension();
  NodeList nodes;
  Vector rest(points.rest.size());
  for (std::size_t k = 0; k < points.embedded.size(); ++k) {
    const EmbeddedPoint& point = points.embedded[k];
    nodes.push_back(point.nodes.size() == 1
                        ? point.nodes[0]
                        : nearestNode(model.mesh(), points.rest.segment(d * k, d)));
    rest.segment(d * k, d) = model.mesh().node(nodes.back());
  }
  if (rest_positions) *rest_positions = rest;
  return nodes;
}

void placeContactsAndMarkers(Pipeline& p, const Value& root, const Value& contacts) {
  const Value& markers = root.at("markers");
  ResolvedPoints contact_points, marker_points;
  if (p.model) {
    p.dimension = p.model->dimension();
    p.contact_nodes = resolveContactNodes(*p.model, contacts, &contact_points.rest);
    marker_points = resolveOnModel(*p.model, markers);
    checkContactNodes(*p.model, contacts, p.contact_nodes);
    try {
      anchoring(contacts, [&] { p.model->setContacts(p.contact_nodes); });
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      throw contacts.error(e.what(), "pipeline");
    }
    anchoring(markers, [&] { p.model->setMarkers(marker_points.embedded); });
  } else {
    int d = 0;
    contact_points = resolveWithoutModel(p.sensor.get(), contacts, d);
    marker_points = resolveWithoutModel(p.sensor.get(), markers, d);
    p.dimension = d;
  }
  if (p.dimension != 2 && p.dimension != 3)
    throw contacts.error("contacts and markers must be 2D or 3D points", "pipeline");
  p.contact_rest = contact_points.rest;
  p.marker_rest = marker_points.rest;
  if (p.contactCount() == 0) throw contacts.error("expected at least one contact", "pipeline");
  if (p.markerCount() == 0) throw markers.error("expected at least one marker", "pipeline");
  anchoring(markers, [&] { p.sensor->configureMarkers(p.dimension, p.marker_rest); });
}

}  // namespace softafford::core
