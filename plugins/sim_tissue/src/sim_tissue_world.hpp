// The `sim_tissue` world: a simulated tissue that plays the tracker and the robots.
//
// It owns a DeformationModel of its own (usually a finer PD mesh with another material than
// the controller's model). Each tool grasps the world nodes near its contact point and moves
// them exactly as commanded, spread evenly over the substeps of the next control period.
// Markers are embedded in the world mesh and reported through a MarkerStream (noise,
// dropouts, latency, frame rate; all randomness from the pipeline seed).
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "grasp.hpp"
#include "marker_stream.hpp"
#include "softafford/deformation_model.hpp"
#include "softafford/log.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/simulated_world.hpp"
#include "softafford/value.hpp"
#include "world_frames.hpp"

namespace softafford::sim_tissue {

/// Creates a DeformationModel from a nested plugin section through the core's factory.
/// Throws ConfigError (at `section`) when there is no factory.
std::shared_ptr<DeformationModel> createDeformationModel(PluginFactory* factory,
                                                         const Value& section,
                                                         const std::string& plugin_name);

struct SimTissueOptions {
  bool quasi_static = false;
  std::optional<int> substeps;  ///< per control period (see the schema)
  int max_substeps = 10000;     ///< bound on the substeps per control period
  double damping = 0.0;         ///< 1/s, mass-proportional, dynamic steps only
  double control_dt = 0.01;     ///< s
  GraspOptions grasp;           ///< radius, boundary_only (fixed nodes come from the model)
  MarkerStreamOptions markers;  ///< rate defaults to 1 / control_dt
  StrainMeasure frame_strain = StrainMeasure::AreaRatio;
  bool fail_on_unconverged = false;
  std::uint64_t seed = 0;
};

/// Reads validated parameters (the plugin's schema) into options.
SimTissueOptions simTissueOptions(const Value& params, const PluginContext& context);

class SimTissueWorld : public SimulatedWorld {
 public:
  /// Plugin constructor: validated `params`, the world model created through
  /// context.factory from params.model.
  SimTissueWorld(const Value& params, const PluginContext& context);
  /// Direct constructor (tests, embedding): an existing model and options. `params` is used
  /// only to anchor error messages and may be a null Value.
  SimTissueWorld(std::shared_ptr<DeformationModel> model, SimTissueOptions options,
                 std::optional<Mesh> index_mesh = std::nullopt, Value params = {},
                 Logger* logger = nullptr);

  // Actuator
  void configureContacts(int dimension, const Vector& rest_positions) override;
  ActuatorStatus command(const Vector& displacement) override;
  Vector toolPositions() const override { return tool_rest_ + tool_offset_; }
  ActuatorStatus status() const override { return status_; }
  // SensorSource
  void configureMarkers(int dimension, const Vector& rest_positions) override;
  std::optional<MarkerFrame> latest(double now) override;
  std::optional<Vector> referenceNodePosition(int index) const override;
  // Both
  void start() override;
  void stop() noexcept override;
  // SimulatedWorld
  void advanceTo(double t) override;
  std::optional<WorldStrain> strain(StrainMeasure measure) const override;
  void writeFrame(const std::string& directory, int step, double t,
                  const Vector& marker_targets) override;

  /// The world's model (its state is the true tissue state).
  const DeformationModel& model() const { return *model_; }
  /// World nodes held by each tool, in tool order.
  const std::vector<NodeList>& graspedNodes() const { return grasped_; }
  /// True (noise-free, undelayed) marker positions now (d*e, m); empty without markers.
  std::optional<Vector> trueMarkerPositions() const override {
    return model_->markerCount() > 0 ? model_->markerPositions() : Vector();
  }
  /// Simulation time reached (s), and model steps taken so far.
  double simulationTime() const { return sim_time_; }
  int stepsTaken() const { return steps_taken_; }
  int unconvergedSteps() const override { return unconverged_steps_; }
  /// Model steps per control period.
  int substepsPerPeriod() const { return substeps_; }

 private:
  void initialise();
  ConfigError configError(const std::string& key, const std::string& message) const;
  /// Anchored at the world model's `dt` if given, else at `model`.
  ConfigError modelTimeStepError(const std::string& message) const;

  std::shared_ptr<DeformationModel> model_;
  SimTissueOptions options_;
  std::optional<Mesh> index_mesh_;
  Value params_;
  Logger* logger_;
  std::string name_ = "sim_tissue";

  int substeps_ = 1;
  double substep_dt_ = 0.01;  ///< s, time advanced per model step
  double sim_time_ = 0.0;
  int steps_taken_ = 0;
  int unconverged_steps_ = 0;

  std::vector<NodeList> grasped_;
  std::vector<int> world_contact_tool_;  ///< tool index of each world contact node
  Vector tool_rest_;
  Vector tool_offset_;
  Vector pending_;                    ///< commanded, not yet applied displacement per tool (d*k)
  std::atomic<bool> stopped_{false};  ///< set by stop(), possibly from the watcher thread
  ActuatorStatus status_;

  std::optional<MarkerStream> stream_;
  WorldFrameWriter frames_;
};

}  // namespace softafford::sim_tissue
