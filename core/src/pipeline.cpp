#include "pipeline.hpp"

#include <algorithm>

#include "actuator_contacts.hpp"
#include "config_anchor.hpp"
#include "controller_reports.hpp"
#include "pipeline_limits.hpp"
#include "pipeline_points.hpp"
#include "run_settings.hpp"
#include "softafford/node_selection.hpp"

namespace softafford::core {
namespace {

/// The lengths a plugin's schema ties to the pipeline's dimension (lengthInDimensions).
void checkLengths(PluginRegistry& registry, const Value& section, int dimension, int markers) {
  const std::string plugin = section.getString("plugin");
  std::vector<Diagnostic> problems;
  checkDimensionLengths(registry.load(plugin)->schema(), section, dimension, markers, plugin,
                        problems);
  if (!problems.empty()) throw ConfigError(problems);
}

/// Records which plugin a section uses (summary.json's `plugins`).
auto pluginNoter(Pipeline& p) {
  return [&p](const std::string& key, const Value& section) {
    p.plugins.emplace_back(key, section.getString("plugin"));
  };
}

/// The pipeline-wide keys, and what every plugin is told of them (PluginContext).
void readGlobals(Pipeline& p, PluginRegistry& registry) {
  const Value& root = p.config.root;
  p.name = root.getString("name");
  p.dt = root.getReal("dt");
  p.max_steps = static_cast<int>(root.getInt("max_steps"));
  registry.context().dt = p.dt;
  registry.context().dt_entry = root.at("dt");
  registry.context().seed = static_cast<std::uint64_t>(root.getInt("seed"));
  registry.context().config_dir = p.config.base_dir;
}

/// The model, and the world or the bench sensor.
void buildModelAndSensor(Pipeline& p, PluginRegistry& registry, const Value& root) {
  auto note = pluginNoter(p);
  if (root.has("model")) {
    p.model = registry.create<DeformationModel>(root.at("model"), PluginKind::DeformationModel);
    note("model", root.at("model"));
  }
  if (root.has("world")) {
    p.world = registry.create<SimulatedWorld>(root.at("world"), PluginKind::SimulatedWorld);
    p.sensor = p.world;
    note("world", root.at("world"));
  } else {
    p.sensor = registry.create<SensorSource>(root.at("sensor"), PluginKind::SensorSource);
    note("sensor", root.at("sensor"));
  }
  p.sensor_timeout = readSensorTimeout(root);
}

/// The world drives every contact; bench arms drive theirs (actuator_contacts).
void bindActuators(Pipeline& p, PluginRegistry& registry, const Value& root) {
  auto note = pluginNoter(p);
  if (p.world) {
    std::vector<int> all(p.contactCount());
    for (int k = 0; k < p.contactCount(); ++k) all[k] = k;
    p.actuators.push_back({p.world, all, "world"});
  } else {
    const auto& sections = root.at("actuators").asList();
    for (std::size_t a = 0; a < sections.size(); ++a) {
      ActuatorBinding binding;
      binding.actuator = registry.create<Actuator>(sections[a], PluginKind::Actuator);
      binding.name = sections[a].getString("plugin");
      binding.contacts = actuatorContacts(root, a, p.contactCount());  // checked with the config
      Vector rest(p.dimension * static_cast<int>(binding.contacts.size()));
      for (std::size_t j = 0; j < binding.contacts.size(); ++j)
        rest.segment(p.dimension * j, p.dimension) =
            p.contact_rest.segment(p.dimension * binding.contacts[j], p.dimension);
      anchoring(sections[a], [&] { binding.actuator->configureContacts(p.dimension, rest); });
      note("actuators[" + std::to_string(a) + "]", sections[a]);
      p.actuators.push_back(std::move(binding));
    }
  }
  if (p.world)
    anchoring(root.at("contacts"),
              [&] { p.world->configureContacts(p.dimension, p.contact_rest); });
}

void buildFeatures(Pipeline& p, PluginRegistry& registry, const Value& root) {
  if (p.features.featureCount() > 0) return;  // built early for `contacts: auto`
  auto note = pluginNoter(p);
  const auto& feature_sections = root.at("features").asList();
  for (std::size_t f = 0; f < feature_sections.size(); ++f) {
    checkLengths(registry, feature_sections[f], p.dimension, p.markerCount());
    auto feature =
        registry.create<FeatureDescriptor>(feature_sections[f], PluginKind::FeatureDescriptor);
    anchoring(feature_sections[f], [&] { feature->configure(p.dimension, p.markerCount()); });
    p.features.add(feature, feature_sections[f].getString("plugin"));
    note("features[" + std::to_string(f) + "]", feature_sections[f]);
  }
}

/// The optional affordance metric and the ranking's plan (affordance.candidates).
void buildAffordance(Pipeline& p, PluginRegistry& registry, const Value& root) {
  if (p.affordance || !root.has("affordance")) return;  // built early for `contacts: auto`
  const Value& section = root.at("affordance");
  const Value& metric = section.at("metric");
  if (!p.model) throw section.error("the affordance stage needs a `model:` section", "pipeline");
  checkLengths(registry, metric, p.dimension, p.markerCount());
  p.affordance = registry.create<AffordanceMetric>(metric, PluginKind::AffordanceMetric);
  pluginNoter(p)("affordance", metric);
  if (section.has("candidates")) {
    const double radius = section.has("action_radius") ? section.getReal("action_radius")
                                                       : readControlLimits(root).max_action_norm;
    const Value& contacts = root.at("contacts");
    const int l = contacts.isList() ? static_cast<int>(contacts.asList().size()) : 0;
    p.affordance_plan = readAffordancePlan(*p.model, section, radius, l);
  }
}

/// affordance.enforce_action_sets: each contact's candidate action set (a contact that is no
/// candidate is a ConfigError at its entry).
std::vector<ActionSet> contactActionSets(const Pipeline& p, const Value& root) {
  std::vector<ActionSet> sets;
  const Value& contacts = root.at("contacts");
  for (std::size_t j = 0; j < p.contact_nodes.size(); ++j) {
    const auto& candidates = p.affordance_plan->candidates;
    const auto it = std::find_if(candidates.begin(), candidates.end(),
                                 [&](const Candidate& c) { return c.node == p.contact_nodes[j]; });
    if (it == candidates.end()) {
      const Value& at = contacts.isList() ? contacts.asList().at(j) : contacts;
      throw at.error("contact node " + std::to_string(p.contact_nodes[j]) +
                         " is no affordance candidate: affordance.enforce_action_sets needs "
                         "every contact's action set",
                     "pipeline");
    }
    sets.push_back(it->action_set);
  }
  return sets;
}

/// The controller, its limits, and the optional affordance metric.
void buildController(Pipeline& p, PluginRegistry& registry, const Value& root) {
  auto note = pluginNoter(p);
  const Value& controller = root.at("controller");
  checkLengths(registry, controller, p.dimension, p.markerCount());
  p.controller = registry.create<Controller>(controller, PluginKind::Controller);
  note("controller", controller);
  if (p.controller->requiresModel() && !p.model)
    throw controller.errorAt("plugin", "this controller needs a `model:` section in the pipeline",
                             controller.getString("plugin"));
  p.limits = readControlLimits(root);

  buildAffordance(p, registry, root);
  if (p.affordance_plan && root.at("affordance").getBool("enforce_action_sets"))
    p.limits.action_sets = contactActionSets(p, root);
}

/// `contacts: auto`: markers and features first, then the ranking's best combination, as a
/// list of model nodes located at the `auto`.
Value chooseContacts(Pipeline& p, PluginRegistry& registry, const Value& root) {
  const Value& contacts = root.at("contacts");
  if (!p.model) throw contacts.error("`auto` needs a `model:` section", "pipeline");
  p.dimension = p.model->dimension();
  const Value& markers = root.at("markers");
  const std::vector<EmbeddedPoint> embedded = resolvePointRefs(p.model->mesh(), markers);
  anchoring(markers, [&] { p.model->setMarkers(embedded); });
  p.marker_rest = p.model->markerPositions();
  buildFeatures(p, registry, root);
  buildAffordance(p, registry, root);
  p.contact_choice = rankCombinations(p, *p.affordance_plan);
  if (p.contact_choice->ranked.empty())
    throw root.at("affordance")
        .error("no combination of the candidates passes min_distance: nothing to choose",
               "pipeline");
  std::vector<Value> nodes;
  for (int node : p.contact_choice->ranked.front().nodes)
    nodes.push_back(Value::integer(node, contacts.location()));
  Value chosen = Value::list(std::move(nodes), contacts.location());
  chosen.assignPaths("contacts");
  return chosen;
}

}  // namespace

std::unique_ptr<Pipeline> buildPipeline(PipelineConfig config, PluginRegistry& registry) {
  auto pipeline = std::make_unique<Pipeline>();
  Pipeline& p = *pipeline;
  p.config = std::move(config);
  const Value& root = p.config.root;
  readGlobals(p, registry);
  buildModelAndSensor(p, registry, root);
  const Value chosen = isAutoContacts(root) ? chooseContacts(p, registry, root) : Value();
  placeContactsAndMarkers(p, root, isAutoContacts(root) ? chosen : root.at("contacts"));
  bindActuators(p, registry, root);
  buildFeatures(p, registry, root);
  buildController(p, registry, root);
  p.run = readRunSettings(root, p.features.size(), p.limits);
  // The checks `run` makes before its first step, made here so that `validate` makes them
  // (the stop criteria against the feature components just above, the controller's reset).
  p.controller->reset(p.dimension, p.contactCount(), p.markerCount());
  ControllerReports(*p.controller, root.at("controller").getString("plugin"), p.features.size());
  return pipeline;
}

}  // namespace softafford::core
