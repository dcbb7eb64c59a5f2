#include "sim_tissue_world.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "point_text.hpp"
#include "sim_tissue_schema.hpp"
#include "softafford/interrupt.hpp"
#include "softafford/mesh_io.hpp"
#include "softafford/node_selection.hpp"

namespace softafford::sim_tissue {
namespace {

constexpr const char* kPlugin = "sim_tissue";

}  // namespace

std::shared_ptr<DeformationModel> createDeformationModel(PluginFactory* factory,
                                                         const Value& section,
                                                         const std::string& plugin_name) {
  if (factory == nullptr)
    throw section.error("no plugin factory to create the world's model (run through the core)",
                        plugin_name);
  return factory->create<DeformationModel>(section);
}

SimTissueOptions simTissueOptions(const Value& params, const PluginContext& context) {
  SimTissueOptions options;
  options.quasi_static =
      kWorldDynamics.read(params, "dynamics", kPlugin) == WorldDynamics::QuasiStatic;
  if (params.has("substeps")) options.substeps = static_cast<int>(params.getInt("substeps"));
  options.max_substeps = static_cast<int>(params.getInt("max_substeps"));
  options.control_dt = context.dt;
  options.damping = params.getReal("damping");
  options.grasp.radius = params.getReal("grasp_radius");
  options.grasp.boundary_only = params.getBool("grasp_boundary_only");
  options.markers.sigma = params.getReal("noise_sigma");
  options.markers.dropout = params.getReal("dropout_probability");
  options.markers.latency_frames = static_cast<int>(params.getInt("latency_frames"));
  options.markers.rate =
      params.has("marker_rate") ? params.getReal("marker_rate") : 1.0 / context.dt;
  options.frame_strain = kStrainMeasures.read(params, "frame_strain", kPlugin);
  options.fail_on_unconverged = params.getBool("fail_on_unconverged");
  options.seed = context.seed;
  return options;
}

SimTissueWorld::SimTissueWorld(const Value& params, const PluginContext& context)
    : model_(createDeformationModel(context.factory, params.at("model"), context.plugin_name)),
      options_(simTissueOptions(params, context)),
      params_(params),
      logger_(context.logger) {
  if (!context.plugin_name.empty()) name_ = context.plugin_name;
  if (params.has("index_mesh")) index_mesh_ = buildMesh(params.at("index_mesh"));
  initialise();
}

SimTissueWorld::SimTissueWorld(std::shared_ptr<DeformationModel> model, SimTissueOptions options,
                               std::optional<Mesh> index_mesh, Value params, Logger* logger)
    : model_(std::move(model)),
      options_(options),
      index_mesh_(std::move(index_mesh)),
      params_(std::move(params)),
      logger_(logger ? logger : &stderrLogger()) {
  if (!model_) throw std::invalid_argument("SimTissueWorld: null model");
  initialise();
}

ConfigError SimTissueWorld::configError(const std::string& key, const std::string& message) const {
  if (params_.isMap()) return params_.errorAt(key, message, name_);
  return params_.error(key + ": " + message, name_);
}

ConfigError SimTissueWorld::modelTimeStepError(const std::string& message) const {
  if (const Value* model = params_.isMap() ? params_.find("model") : nullptr;
      model && model->isMap() && model->has("dt"))
    return model->errorAt("dt", message, name_);
  return configError("model", message);
}

void SimTissueWorld::initialise() {
  const double dt = options_.control_dt;
  if (!(dt > 0.0)) throw configError("dt", "the control period must be positive");
  if (options_.quasi_static) {
    substeps_ = options_.substeps.value_or(1);
    if (substeps_ > options_.max_substeps)
      throw configError("substeps", "substeps " + std::to_string(substeps_) +
                                        " is over the limit of " +
                                        std::to_string(options_.max_substeps) +
                                        " solves per control period (raise max_substeps "
                                        "of the world to allow it)");
  } else {
    const double h = model_->timeStep();
    const double ratio = dt / h;
    if (h > 0.0 && !(ratio <= options_.max_substeps + 0.5)) {
      std::ostringstream msg;
      msg << "the control period dt = " << dt << " s over the world model's time step " << h
          << " s gives " << ratio << " substeps per control period, over the limit of "
          << options_.max_substeps << " (raise max_substeps of the world to allow it, or use "
          << "a larger model time step or a smaller control period)";
      throw modelTimeStepError(msg.str());
    }
    const long rounded = std::lround(ratio);
    if (!(h > 0.0) || rounded < 1 ||
        std::abs(ratio - static_cast<double>(rounded)) > 1e-6 * ratio) {
      std::ostringstream msg;
      msg << "the world model's time step " << h << " s must divide the control period " << dt
          << " s into a whole number of substeps";
      throw configError("model", msg.str());
    }
    substeps_ = static_cast<int>(rounded);
    if (options_.substeps && *options_.substeps != substeps_) {
      std::ostringstream msg;
      msg << "substeps is " << *options_.substeps << " but the world model's time step " << h
          << " s gives " << substeps_ << " per control period of " << dt
          << " s; set the model's time step to " << dt / *options_.substeps << " s";
      throw configError("substeps", msg.str());
    }
  }
  substep_dt_ = dt / substeps_;
  options_.grasp.fixed = model_->fixedNodes();
  try {
    stream_.emplace(options_.markers, options_.seed, model_->dimension());
  } catch (const std::invalid_argument& e) {
    throw configError("marker_rate", e.what());
  }
  std::ostringstream msg;
  msg << "world model: " << model_->nodeCount() << " nodes, " << model_->mesh().elementCount()
      << " elements; " << substeps_ << (options_.quasi_static ? " static solves" : " steps")
      << " of " << substep_dt_ << " s per control period";
  logger_->info(name_, msg.str());
}

void SimTissueWorld::configureContacts(int dimension, const Vector& rest_positions) {
  if (dimension != model_->dimension())
    throw configError("model", "the pipeline is " + std::to_string(dimension) +
                                   "-D but the world model is " +
                                   std::to_string(model_->dimension()) + "-D");
  try {
    grasped_ = selectGraspedNodes(model_->mesh(), rest_positions, options_.grasp);
  } catch (const std::invalid_argument& e) {
    throw configError("grasp_radius", e.what());
  }
  NodeList world_contacts;
  world_contact_tool_.clear();
  std::ostringstream msg;
  msg << "tools grasp world nodes:";
  for (std::size_t t = 0; t < grasped_.size(); ++t) {
    msg << " tool " << t << " {";
    for (std::size_t i = 0; i < grasped_[t].size(); ++i) {
      world_contacts.push_back(grasped_[t][i]);
      world_contact_tool_.push_back(static_cast<int>(t));
      msg << (i ? ", " : "") << grasped_[t][i];
    }
    msg << "}";
  }
  model_->setContacts(world_contacts);
  // Setting the contacts may move the state (pd's `settle: true` solves the equilibrium under
  // gravity with the tools holding): the markers, configured before, start from it.
  if (model_->markerCount() > 0) stream_->reset(model_->markerPositions());
  tool_rest_ = rest_positions;
  tool_offset_ = Vector::Zero(rest_positions.size());
  pending_ = Vector::Zero(rest_positions.size());
  logger_->info(name_, msg.str());
}

void SimTissueWorld::configureMarkers(int dimension, const Vector& rest_positions) {
  if (dimension != model_->dimension())
    throw configError("model", "the pipeline is " + std::to_string(dimension) +
                                   "-D but the world model is " +
                                   std::to_string(model_->dimension()) + "-D");
  const int count = static_cast<int>(rest_positions.size()) / dimension;
  std::vector<EmbeddedPoint> markers(count);
  for (int m = 0; m < count; ++m) {
    const Vector point = rest_positions.segment(dimension * m, dimension);
    if (!embedPoint(model_->mesh(), point, markers[m], 1e-6))
      throw configError("model", "marker " + std::to_string(m) + " at " + pointText(point) +
                                     " lies outside the world mesh");
  }
  model_->setMarkers(std::move(markers));
  stream_->reset(model_->markerPositions());
}

std::optional<MarkerFrame> SimTissueWorld::latest(double now) {
  return stream_->latest(now);
}

std::optional<Vector> SimTissueWorld::referenceNodePosition(int index) const {
  if (!index_mesh_ || index < 0 || index >= index_mesh_->nodeCount()) return std::nullopt;
  return index_mesh_->node(index);
}

void SimTissueWorld::start() {
  stopped_.store(false);
  status_ = {};
}

void SimTissueWorld::stop() noexcept {
  stopped_.store(true);  // advanceTo() holds the tools from its next substep on
}

ActuatorStatus SimTissueWorld::command(const Vector& displacement) {
  if (stopped_.load()) {
    if (pending_.size() > 0) pending_.setZero();
    return {false, "sim_tissue: command after a protective stop"};
  }
  if (displacement.size() != tool_rest_.size()) {
    status_ = {false, "sim_tissue: command of " + std::to_string(displacement.size()) +
                          " coordinates for " + std::to_string(tool_rest_.size()) +
                          " tool coordinates"};
    return status_;
  }
  if (!displacement.allFinite()) {
    status_ = {false, "sim_tissue: non-finite tool displacement"};
    return status_;
  }
  pending_ += displacement;
  return status_;
}

void SimTissueWorld::advanceTo(double t) {
  const int steps = static_cast<int>(std::floor((t - sim_time_) / substep_dt_ + 1e-6));
  if (steps <= 0) return;
  const int d = model_->dimension();
  const Vector per_step = pending_ / steps;
  Vector action(d * static_cast<Index>(world_contact_tool_.size()));
  for (std::size_t c = 0; c < world_contact_tool_.size(); ++c)
    action.segment(d * c, d) = per_step.segment(d * world_contact_tool_[c], d);

  const double start_time = sim_time_;
  for (int s = 0; s < steps; ++s) {
    throwIfInterrupted("sim_tissue: world substep");
    const bool holding = stopped_.load();
    if (holding) action.setZero();  // protective stop: the tools hold where they are
    const SolveReport report =
        options_.quasi_static ? model_->solveStatic(action) : model_->step(action);
    ++steps_taken_;
    if (!options_.quasi_static && options_.damping > 0.0) {
      const Vector damped = model_->velocities() / (1.0 + options_.damping * substep_dt_);
      model_->setState(model_->positions(), damped);
    }
    sim_time_ = start_time + (s + 1) * substep_dt_;
    if (tool_offset_.size() > 0 && !holding) tool_offset_ += per_step;
    if (!model_->positions().allFinite())
      throw RuntimeFault(
          "sim_tissue: the world model diverged at t = " + std::to_string(sim_time_) + " s (" +
          report.method + ": " + report.message + ")");
    if (!report.converged && !report.fixed_budget) {  // a chosen fixed budget is no failure
      ++unconverged_steps_;
      const std::string what = "world step at t = " + std::to_string(sim_time_) +
                               " s did not converge (" + report.method + ", " +
                               std::to_string(report.iterations) + " iterations, residual " +
                               std::to_string(report.residual) + "): " + report.message;
      if (options_.fail_on_unconverged) throw RuntimeFault("sim_tissue: " + what);
      if (unconverged_steps_ == 1)
        logger_->warn(
            name_, what + " (further ones are counted in summary.json: unconverged_world_steps)");
    }
    if (model_->markerCount() > 0) stream_->record(sim_time_, model_->markerPositions());
  }
  if (pending_.size() > 0) pending_.setZero();
}

std::optional<WorldStrain> SimTissueWorld::strain(StrainMeasure measure) const {
  Vector per_element;
  model_->strain(measure, per_element);
  WorldStrain result;
  result.max_strain = per_element.size() > 0 ? per_element.maxCoeff() : 0.0;
  result.total_strain_energy = model_->totalStrainEnergy();
  return result;
}

void SimTissueWorld::writeFrame(const std::string& directory, int step, double t,
                                const Vector& marker_targets) {
  WorldFrame frame;
  frame.mesh = &model_->mesh();
  frame.positions = model_->positions();
  model_->strain(options_.frame_strain, frame.strain);
  if (model_->markerCount() > 0) frame.markers = model_->markerPositions();
  frame.marker_targets = marker_targets;
  frame.tools = toolPositions();
  frames_.write(directory, step, t, frame);
}

}  // namespace softafford::sim_tissue
