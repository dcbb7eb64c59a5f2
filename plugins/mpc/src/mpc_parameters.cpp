#include "mpc_parameters.hpp"

#include <stdexcept>
#include <string>

#include "softafford/choice_table.hpp"

namespace softafford::mpc {
namespace {

constexpr const char* kPlugin = "mpc";

enum class Recovery { LeastViolation, WithCost };
constexpr auto kRecoveries = choiceTable<Recovery>(
    {{"least_violation", Recovery::LeastViolation}, {"with_cost", Recovery::WithCost}});

constexpr auto kJacobianModes =
    choiceTable<JacobianMode>({{"static", JacobianMode::Static}, {"step", JacobianMode::Step}});

std::shared_ptr<const ParameterSchema> halfSpaceSchema() {
  auto s = std::make_shared<ParameterSchema>();
  s->integer("contact").required().min(0).doc(
      "index into the pipeline's `contacts:` list (0-based) whose action is bounded");
  s->realVector("normal", 2, 3)
      .required()
      .lengthInDimensions()
      .doc("n (d entries, any non-zero length): the admissible actions satisfy n^T a <= offset");
  s->real("offset").unit("m").defaultValue(0.0).min(0.0).doc(
      "b in n^T a <= b, m times |n| (>= 0, so that standing still is admissible; 0 for "
      "setup.md's outward half-planes)");
  return s;
}

}  // namespace

std::shared_ptr<const ParameterSchema> mpcSchema() {
  static const std::shared_ptr<const ParameterSchema> schema = [] {
    auto s = std::make_shared<ParameterSchema>();
    s->integer("horizon").defaultValue(3).range(1, 10).doc(
        "h: actions planned ahead; cost sum_{k=1..h} alpha^(k-1) L(kappa_k) at the predicted "
        "markers s_k = s_{k-1} + Phi J a_{k-1} (paper eqs. 6-8)");
    s->real("discount")
        .unit("")
        .defaultValue(0.9)
        .greaterThan(0.0)
        .max(1.0)
        .doc("alpha in (0, 1]: weight of the k-th predicted loss is alpha^(k-1)");
    s->string("algorithm")
        .defaultValue("LD_SLSQP")
        .doc(
            "NLopt algorithm taking inequality constraints: LD_SLSQP, LD_MMA, LD_CCSAQ or "
            "LN_COBYLA (derivative-free, for comparison)");
    s->real("max_time")
        .unit("s")
        .defaultValue(0.0)
        .min(0.0)
        .doc(
            "wall-clock budget per solve (0: none); on expiry the best feasible iterate (or the "
            "iterate scaled toward 0 until feasible) is used and counted (budget_hit)");
    s->integer("max_evaluations")
        .defaultValue(500)
        .min(1)
        .doc("objective evaluations per solve; reaching it counts as a budget hit");
    s->choice("jacobian", kJacobianModes, JacobianMode::Static)
        .doc(
            "linearisation dq/da of M = Phi J and S = (d eps/dq) J: static (quasi-static "
            "equilibrium; the strain gradient is checked against it) or step (one implicit "
            "step, inertia included)");
    s->real("strain_margin")
        .unit("")
        .defaultValue(0.0)
        .min(0.0)
        .doc(
            "strain units: the model's strain is kept within [min + margin, max - margin] of "
            "limits.strain_limit. The strain is measured on the model, whose coarser mesh can "
            "underestimate the tissue's peak next to a tool; the margin covers that (see the "
            "pipelines' notes)");
    s->choice("infeasible_start", kRecoveries, Recovery::LeastViolation)
        .doc(
            "when the model's strain is already outside the limit: least_violation applies the "
            "action that reduces the worst violation fastest (the others stand still); "
            "with_cost then minimises the task's cost with the bounds relaxed halfway to that "
            "least violation, so the violation still shrinks each step while the task goes on");
    s->sectionList("half_spaces", halfSpaceSchema())
        .optional()
        .doc(
            "admissible half-planes per contact, each {contact, normal, offset}: n^T a <= "
            "offset at every step of the horizon");
    return std::shared_ptr<const ParameterSchema>(std::move(s));
  }();
  return schema;
}

MpcControllerOptions mpcOptionsFrom(const Value& params) {
  MpcControllerOptions o;
  o.horizon = static_cast<int>(params.getInt("horizon"));
  o.discount = params.getReal("discount");
  try {
    o.settings.algorithm = algorithmFromName(params.getString("algorithm"));
  } catch (const std::invalid_argument& e) {
    std::string message = e.what();
    if (message.rfind("mpc: ", 0) == 0) message.erase(0, 5);
    throw params.errorAt("algorithm", message, kPlugin);
  }
  o.settings.max_time = params.getReal("max_time");
  o.settings.max_evaluations = static_cast<int>(params.getInt("max_evaluations"));
  o.jacobian = kJacobianModes.read(params, "jacobian", kPlugin);
  o.strain_margin = params.getReal("strain_margin");
  o.settings.recover_with_cost =
      kRecoveries.read(params, "infeasible_start", kPlugin) == Recovery::WithCost;
  if (params.has("half_spaces")) {
    for (const Value& entry : params.at("half_spaces").asList()) {
      HalfSpace h;
      h.contact = static_cast<int>(entry.getInt("contact"));
      h.normal = entry.getVector("normal");
      h.offset = entry.getReal("offset");
      if (!(h.normal.norm() > 0.0))
        throw entry.errorAt("normal", "expected a non-zero vector", kPlugin);
      o.half_spaces.push_back(h);
      o.half_space_entries.push_back(entry);
    }
  }
  return o;
}

}  // namespace softafford::mpc
