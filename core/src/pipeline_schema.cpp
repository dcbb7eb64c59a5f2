#include "pipeline_schema.hpp"

#include "affordance_candidates.hpp"
#include "pipeline_limits.hpp"
#include "softafford/plugin_kind.hpp"

namespace softafford::core {

std::shared_ptr<const ParameterSchema> pipelineSchema() {
  static const auto schema = [] {
    auto s = std::make_shared<ParameterSchema>();
    s->string("name").required().doc("experiment name (copied to summary.json)");
    s->integer("seed").defaultValue(0).min(0).doc("seed of every random source in the run");
    s->real("dt").unit("s").defaultValue(0.01).greaterThan(0).doc("control period");
    s->integer("max_steps").defaultValue(1000).min(1).doc("stop after this many control steps");
    s->integer("target_frames")
        .defaultValue(1)
        .range(1, 10000)
        .doc("latch the targets from the mean of the first N new frames with every marker valid");

    auto stop = std::make_shared<ParameterSchema>();
    stop->real("loss_below")
        .optional()
        .min(0)
        .doc("achieved when the loss 1/2 (k-k*)^T Q (k-k*) is below this");
    stop->realVector("feature_error_below", 1, -1)
        .optional()
        .greaterThan(0)
        .doc(
            "achieved when every |k_i - k*_i| is below its bound (one value, or one per "
            "feature component)");
    stop->real("loss_reduction")
        .optional()
        .greaterThan(0)
        .lessThan(1)
        .doc("achieved when the loss falls below this fraction of the initial loss");
    stop->boolean("fixed_duration")
        .defaultValue(false)
        .doc(
            "a fixed-duration run: no criterion, the run takes all max_steps and then counts as "
            "achieved (exit 0); without it a pipeline needs at least one criterion above");
    stop->integer("hold_steps")
        .defaultValue(1)
        .min(1)
        .doc("the criterion must hold on this many consecutive steps");
    s->section("stop", stop)
        .defaultValue(Value::map())
        .doc("stop criteria (any achieved one stops); at least one, or fixed_duration: true");

    s->plugin("model", PluginKind::DeformationModel)
        .optional()
        .doc("the controller's deformation model");
    s->plugin("world", PluginKind::SimulatedWorld)
        .optional()
        .doc("simulated tissue providing the sensor and the actuators");
    s->plugin("sensor", PluginKind::SensorSource).optional().doc("marker tracker (bench)");
    s->pluginList("actuators", PluginKind::Actuator).optional().doc("robot arms (bench)");
    s->any("actuator_contacts")
        .optional()
        .doc(
            "which contacts each actuator drives: one list of indices into `contacts` per "
            "`actuators` entry, e.g. [[0], [1]] (default: a single actuator drives all)");
    s->pointRefs("contacts")
        .required()
        .doc(
            "contact points: model node indices or {position: [..]} (m), or `auto`: the best "
            "combination of the affordance ranking (affordance.candidates)");
    s->pointRefs("markers").required().doc(
        "tracked feature points: model node indices or {position: [..]} (m)");
    s->pluginList("features", PluginKind::FeatureDescriptor)
        .required()
        .size(1, -1)
        .doc("task features; their kappa are stacked");
    s->plugin("controller", PluginKind::Controller).required().doc("the control law");
    s->section("limits", limitsSchema())
        .defaultValue(Value::map())
        .doc(
            "bounds the core enforces and hands to the plugins: the contacts' motion "
            "(max_action_norm and/or max_speed, at least one), strain, sensor timeout");

    auto affordance = std::make_shared<ParameterSchema>();
    affordance->plugin("metric", PluginKind::AffordanceMetric)
        .required()
        .doc("affordance metric plugin");
    affordance->real("action_radius")
        .unit("m")
        .optional()
        .greaterThan(0)
        .doc("radius of each contact's action set (default: the per-step bound of `limits`)");
    affordance->sectionList("candidates", candidateGroupSchema())
        .optional()
        .doc(
            "candidate contacts to rank (`softafford affordance`, `contacts: auto`): groups of "
            "explicit nodes or boundary samples, each with its action set");
    affordance->integer("contacts_per_combination")
        .optional()
        .min(1)
        .doc("l, contacts per ranked combination (default: the number of `contacts:`)");
    affordance->real("min_distance")
        .unit("m")
        .defaultValue(0.0)
        .min(0.0)
        .doc("skip combinations with two contacts closer than this (the paper: 0.02 m)");
    affordance->choice("jacobian", std::vector<std::string>{"superposition", "exact"})
        .defaultValue("superposition")
        .doc(
            "superposition: each contact's Jacobian with only it held (the paper); exact: the "
            "Jacobian with all contacts of the combination held together");
    affordance->choice("linearization", std::vector<std::string>{"static", "step"})
        .defaultValue("static")
        .doc("the model's Jacobian the ranking uses (quasi-static equilibrium or one step)");
    affordance->boolean("enforce_action_sets")
        .defaultValue(false)
        .doc(
            "the run's contacts (all of them candidates) keep to their candidates' action sets: "
            "the safety filter projects onto them, controllers get them (ControlLimits)");
    affordance->integer("max_combinations")
        .defaultValue(100000)
        .min(1)
        .doc("bound on the combinations to rank, checked before ranking");
    s->section("affordance", affordance)
        .optional()
        .doc("score the configured contacts before acting, and rank candidate contacts");

    auto output = std::make_shared<ParameterSchema>();
    output->integer("frames_every")
        .defaultValue(0)
        .min(0)
        .doc("write VTK frames every N steps (0: never)");
    output->boolean("log").defaultValue(true).doc("write log.csv");
    s->section("output", output).defaultValue(Value::map()).doc("what the run writes");
    return s;
  }();
  return schema;
}

}  // namespace softafford::core
