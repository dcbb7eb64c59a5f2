#include "pipeline.hpp"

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

ControlLimits readLimits(const Value& controller) {
  ControlLimits limits;
  limits.max_action_norm = controller.getReal("max_action_norm");
  if (const Value* strain = controller.find("strain_limit"); strain && strain->isMap()) {
    StrainLimit limit;
    limit.measure = *strainMeasureFromName(strain->getString("measure"));
    limit.min = strain->getReal("min");
    limit.max = strain->getReal("max");
    if (limit.min >= limit.max)
      throw strain->error("expected min < max, got min " + std::to_string(limit.min) + " and max " +
                              std::to_string(limit.max),
                          "pipeline");
    limits.strain = limit;
  }
  return limits;
}

/// The lengths a plugin's schema ties to the pipeline's dimension (lengthInDimensions).
void checkLengths(PluginRegistry& registry, const Value& section, int dimension, int markers) {
  const std::string plugin = section.getString("plugin");
  std::vector<Diagnostic> problems;
  checkDimensionLengths(registry.load(plugin)->schema(), section, dimension, markers, plugin,
                        problems);
  if (!problems.empty()) throw ConfigError(problems);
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

std::unique_ptr<Pipeline> buildPipeline(PipelineConfig config, PluginRegistry& registry) {
  auto pipeline = std::make_unique<Pipeline>();
  Pipeline& p = *pipeline;
  p.config = std::move(config);
  const Value& root = p.config.root;
  p.name = root.getString("name");
  p.dt = root.getReal("dt");
  p.max_steps = static_cast<int>(root.getInt("max_steps"));
  registry.context().dt = p.dt;
  registry.context().dt_entry = root.at("dt");
  registry.context().seed = static_cast<std::uint64_t>(root.getInt("seed"));
  registry.context().config_dir = p.config.base_dir;

  auto note = [&p](const std::string& key, const Value& section) {
    p.plugins.emplace_back(key, section.getString("plugin"));
  };
  if (root.has("model")) {
    p.model = registry.create<DeformationModel>(root.at("model"), PluginKind::DeformationModel);
    note("model", root.at("model"));
  }
  if (root.has("world")) {
    p.world = registry.create<SimulatedWorld>(root.at("world"), PluginKind::SimulatedWorld);
    p.sensor = p.world;
    p.sensor_timeout = root.at("world").getReal("sensor_timeout");
    note("world", root.at("world"));
  } else {
    p.sensor = registry.create<SensorSource>(root.at("sensor"), PluginKind::SensorSource);
    p.sensor_timeout = root.at("sensor").getReal("sensor_timeout");
    note("sensor", root.at("sensor"));
  }

  // Contacts and markers.
  const Value& contacts = root.at("contacts");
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

  // Actuators: the world drives every contact; bench arms drive their listed ones.
  if (p.world) {
    std::vector<int> all(p.contactCount());
    for (int k = 0; k < p.contactCount(); ++k) all[k] = k;
    p.actuators.push_back({p.world, all, "world"});
  } else {
    const auto& sections = root.at("actuators").asList();
    std::vector<int> owner(p.contactCount(), -1);
    for (std::size_t a = 0; a < sections.size(); ++a) {
      ActuatorBinding binding;
      binding.actuator = registry.create<Actuator>(sections[a], PluginKind::Actuator);
      binding.name = sections[a].getString("plugin");
      if (sections[a].has("contacts")) {
        binding.contacts = sections[a].getIntList("contacts");
      } else {
        for (int k = 0; k < p.contactCount(); ++k) binding.contacts.push_back(k);
      }
      for (int k : binding.contacts) {
        if (k >= p.contactCount())
          throw sections[a].errorAt("contacts",
                                    "contact " + std::to_string(k) +
                                        " does not exist (the pipeline has " +
                                        std::to_string(p.contactCount()) + ")",
                                    binding.name);
        if (owner[k] >= 0)
          throw sections[a].errorAt("contacts",
                                    "contact " + std::to_string(k) +
                                        " is already driven by actuator " +
                                        std::to_string(owner[k]),
                                    binding.name);
        owner[k] = static_cast<int>(a);
      }
      Vector rest(p.dimension * static_cast<int>(binding.contacts.size()));
      for (std::size_t j = 0; j < binding.contacts.size(); ++j)
        rest.segment(p.dimension * j, p.dimension) =
            p.contact_rest.segment(p.dimension * binding.contacts[j], p.dimension);
      anchoring(sections[a], [&] { binding.actuator->configureContacts(p.dimension, rest); });
      note("actuators[" + std::to_string(a) + "]", sections[a]);
      p.actuators.push_back(std::move(binding));
    }
    for (int k = 0; k < p.contactCount(); ++k)
      if (owner[k] < 0)
        throw root.errorAt("actuators", "contact " + std::to_string(k) + " has no actuator",
                           "pipeline");
  }
  if (p.world)
    anchoring(contacts, [&] { p.world->configureContacts(p.dimension, p.contact_rest); });

  // Features.
  const auto& feature_sections = root.at("features").asList();
  for (std::size_t f = 0; f < feature_sections.size(); ++f) {
    checkLengths(registry, feature_sections[f], p.dimension, p.markerCount());
    auto feature =
        registry.create<FeatureDescriptor>(feature_sections[f], PluginKind::FeatureDescriptor);
    anchoring(feature_sections[f], [&] { feature->configure(p.dimension, p.markerCount()); });
    p.features.add(feature, feature_sections[f].getString("plugin"));
    note("features[" + std::to_string(f) + "]", feature_sections[f]);
  }

  // Controller.
  const Value& controller = root.at("controller");
  checkLengths(registry, controller, p.dimension, p.markerCount());
  p.controller = registry.create<Controller>(controller, PluginKind::Controller);
  note("controller", controller);
  if (p.controller->requiresModel() && !p.model)
    throw controller.errorAt("plugin", "this controller needs a `model:` section in the pipeline",
                             controller.getString("plugin"));
  p.limits = readLimits(controller);

  if (root.has("affordance")) {
    const Value& metric = root.at("affordance").at("metric");
    checkLengths(registry, metric, p.dimension, p.markerCount());
    p.affordance = registry.create<AffordanceMetric>(metric, PluginKind::AffordanceMetric);
    note("affordance", metric);
    if (!p.model)
      throw root.at("affordance")
          .error("the affordance stage needs a `model:` section", "pipeline");
  }

  // The checks `run` makes before its first step, made here so that `validate` makes them.
  p.stop.emplace(root.at("stop"), p.features.size());
  p.controller->reset(p.dimension, p.contactCount(), p.markerCount());
  return pipeline;
}

}  // namespace softafford::core
