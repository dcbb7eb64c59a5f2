// A constructed pipeline: every plugin built and wired, ready to run.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "affordance_ranking.hpp"
#include "feature_stack.hpp"
#include "pipeline_config.hpp"
#include "run_settings.hpp"
#include "softafford/plugin.hpp"

namespace softafford::core {

/// One actuator and the pipeline contacts it drives.
struct ActuatorBinding {
  std::shared_ptr<Actuator> actuator;
  std::vector<int> contacts;  ///< indices into the pipeline's contacts
  std::string name;
};

/// Every field is typed at build time: the run reads no YAML (`config` is kept for
/// config.resolved.yaml and the summary's provenance only).
struct Pipeline {
  PipelineConfig config;
  std::string name;
  int dimension = 2;
  double dt = 0.01;
  int max_steps = 1;

  std::shared_ptr<DeformationModel> model;  ///< may be null
  std::shared_ptr<SimulatedWorld> world;    ///< null on the bench
  std::shared_ptr<SensorSource> sensor;     ///< the world, or the bench sensor
  std::vector<ActuatorBinding> actuators;   ///< the world (all contacts), or the arms
  std::shared_ptr<Controller> controller;
  std::shared_ptr<AffordanceMetric> affordance;  ///< optional
  /// The candidates and settings of the ranking (affordance.candidates), when given.
  std::optional<AffordancePlan> affordance_plan;
  /// `contacts: auto`: the ranking that chose the contacts (its best combination).
  std::optional<AffordanceRanking> contact_choice;
  FeatureStack features;
  RunSettings run;  ///< output, target latching, affordance radius, stop criteria

  NodeList contact_nodes;  ///< model nodes of the contacts (empty without a model)
  Vector contact_rest;     ///< d*l rest positions of the contacts, m
  Vector marker_rest;      ///< d*e rest positions of the markers, m
  ControlLimits limits;
  double sensor_timeout = 0.5;
  /// section key -> plugin name (for summary.json)
  std::vector<std::pair<std::string, std::string>> plugins;

  int contactCount() const { return static_cast<int>(contact_rest.size()) / dimension; }
  int markerCount() const { return static_cast<int>(marker_rest.size()) / dimension; }
};

/// The model nodes of the pipeline's `contacts:` (a position grasps the nearest node), and
/// their rest positions (d*l). Throws ConfigError at the entry.
NodeList resolveContactNodes(const DeformationModel& model, const Value& contacts,
                             Vector* rest_positions = nullptr);

/// Builds every plugin of a validated config and wires contacts, markers and features, reads
/// the run settings (RunSettings), then makes every check `run` makes before its first step (stop
/// criteria against the feature components, the controller's reset() and metric names, the features
/// at the markers' rest positions), so that `validate` and `run` reject the same pipelines. Throws
/// ConfigError (anchored in the YAML) or RuntimeFault.
std::unique_ptr<Pipeline> buildPipeline(PipelineConfig config, PluginRegistry& registry);

}  // namespace softafford::core
