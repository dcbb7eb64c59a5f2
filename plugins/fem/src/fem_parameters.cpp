#include "fem_parameters.hpp"

#include <string>

#include "softafford/material_parameters.hpp"
#include "softafford/mesh_io.hpp"
#include "softafford/model_step_parameters.hpp"
#include "softafford/node_selection.hpp"

namespace softafford::fem {

namespace {

constexpr const char* kPlugin = "fem";

constexpr auto kStepModes = choiceTable<StepMode>(
    {{"dynamic", StepMode::Dynamic}, {"quasi_static", StepMode::QuasiStatic}});

std::shared_ptr<const ParameterSchema> loadSchema() {
  auto s = std::make_shared<ParameterSchema>();
  s->nodeSet("nodes").required().doc(
      "nodes the load acts on; for traction and total_force, the boundary edges (2D) or faces "
      "(3D) whose nodes all lie in this set");
  s->realVector("force", 2, 3).unit("N").optional().doc("force on every node of the set");
  s->realVector("traction", 2, 3)
      .unit("Pa")
      .optional()
      .doc(
          "uniform traction per reference area on the selected boundary facets (2D: per edge "
          "length times thickness)");
  s->realVector("total_force", 2, 3)
      .unit("N")
      .optional()
      .doc("total force spread as a uniform traction over the selected boundary facets");
  return s;
}

}  // namespace

std::shared_ptr<const ParameterSchema> femSchema() {
  static const std::shared_ptr<const ParameterSchema> schema = [] {
    auto s = std::make_shared<ParameterSchema>();
    s->section("mesh", meshSchema())
        .required()
        .doc("simulation mesh: planar triangles (2D) or tetrahedra (3D)");
    s->nodeSet("fixed").optional().doc("nodes held at their rest positions (Dirichlet)");
    s->choice("material", kMaterialLaws, MaterialLaw::NeoHookean)
        .doc(
            "neo_hookean: mu/2 (I1-3) - mu ln J + lambda/2 ln^2 J; neo_hookean_isochoric: "
            "mu/2 (J^-2/3 I1 - 3) + kappa/4 (J^2 - 1 - 2 ln J) (deal.II); corotational: "
            "mu |F-R|^2 + lambda/2 tr(R^T F - I)^2; linear: small-strain Hooke");
    addMaterialParameters(*s);
    s->choice("plane", kPlaneModes, PlaneMode::Strain)
        .doc(
            "planar triangles: plane strain (F33 = 1; the pd plugin's 2D Lame parameters) or "
            "plane stress (P33 = 0, out-of-plane stretch solved per element)");
    addTimeStepParameter(*s);
    s->choice("mode", kStepModes, StepMode::Dynamic)
        .doc("step(): one implicit Euler step, or quasi-static equilibrium (no inertia)");
    addGravityParameter(*s);
    s->real("newton_tolerance")
        .unit("")
        .defaultValue(1e-10)
        .greaterThan(0)
        .doc(
            "Newton stops when |residual| <= tolerance * max(|initial residual|, |external "
            "force|)");
    s->integer("newton_max_iterations")
        .defaultValue(50)
        .min(1)
        .doc("Newton iterations per solve (per continuation increment)");
    s->boolean("line_search")
        .defaultValue(true)
        .doc("backtracking line search on the total potential energy");
    s->sectionList("loads", loadSchema())
        .optional()
        .doc("external dead loads: each {nodes, and one of force, traction, total_force}");
    return std::shared_ptr<const ParameterSchema>(std::move(s));
  }();
  return schema;
}

FemConfiguration femConfigurationFromParameters(const Value& params, const PluginContext& context) {
  FemConfiguration config;
  config.mesh = buildMesh(params.at("mesh"));
  const int d = config.mesh.dimension;
  FemSettings& s = config.settings;
  if (params.has("fixed")) s.fixed = resolveNodeSet(config.mesh, params.at("fixed"));
  s.elastic.law = kMaterialLaws.read(params, "material", kPlugin);
  static_cast<IsotropicMaterial&>(s.elastic) = readMaterialParameters(params);
  s.elastic.plane = kPlaneModes.read(params, "plane", kPlugin);
  s.dt = readTimeStep(params, context, kPlugin);
  s.mode = kStepModes.read(params, "mode", kPlugin);
  s.gravity = readGravity(params, d, kPlugin);
  s.newton.tolerance = params.getReal("newton_tolerance");
  s.newton.max_iterations = static_cast<int>(params.getInt("newton_max_iterations"));
  s.newton.line_search = params.getBool("line_search");
  if (params.has("loads")) {
    for (const Value& entry : params.at("loads").asList()) {
      LoadSpec load;
      int given = 0;
      for (const auto& [key, kind] : {std::pair{"force", LoadSpec::Kind::NodalForce},
                                      std::pair{"traction", LoadSpec::Kind::Traction},
                                      std::pair{"total_force", LoadSpec::Kind::TotalForce}}) {
        if (!entry.has(key)) continue;
        ++given;
        load.kind = kind;
        load.value = entry.getVector(key);
        if (load.value.size() != d)
          throw entry.errorAt(key,
                              "needs " + std::to_string(d) + " components, got " +
                                  std::to_string(load.value.size()),
                              kPlugin);
      }
      if (given != 1)
        throw entry.error("give exactly one of force, traction or total_force", kPlugin);
      load.nodes = resolveNodeSet(config.mesh, entry.at("nodes"));
      try {
        assembleLoads(config.mesh, s.elastic.thickness, {load});
      } catch (const std::invalid_argument& e) {
        std::string message = e.what();
        message = message.substr(message.find(':') + 2);  // drop the "loads[0]: " prefix
        throw entry.errorAt("nodes", message, kPlugin);
      }
      s.loads.push_back(load);
    }
  }
  return config;
}

}  // namespace softafford::fem
