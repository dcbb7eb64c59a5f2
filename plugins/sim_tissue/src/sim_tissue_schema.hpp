// Parameters of the `sim_tissue` world plugin.
//
// Recommended section for the authors' 2D plant (a 441-node sheet, twice as fine as the
// 121-node controller model, with its own material so that model and plant differ; see
// configs/paper/pretension_jt.yaml and docs/plugins/sim_tissue.md):
//
//   world:
//     plugin: sim_tissue
//     model:
//       plugin: pd
//       mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.005}
//       fixed: {plane: {point: [0.0, 0.0], normal: [0.0, 1.0], tolerance: 1.0e-6}}
//       youngs_modulus: 1.2e4
//       density: 10.0                 # 0.1 kg in all, as the authors' SOFA plant
//       dt: 0.002                     # 5 substeps per control period of 0.01 s
//       step: {solver: newton, iterations: 20, tolerance: 1.0e-9}
//     damping: 0.1                    # 1/s, mass-proportional
//     grasp_radius: 0.0051            # the node under the contact and its two edge neighbours
//     noise_sigma: 1.0e-5             # m
//     index_mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
#pragma once

#include <memory>

#include "softafford/choice_table.hpp"
#include "softafford/parameter_schema.hpp"

namespace softafford::sim_tissue {

/// `dynamics`: implicit steps of the world model, or equilibrium solves.
enum class WorldDynamics { Dynamic, QuasiStatic };
inline constexpr auto kWorldDynamics = choiceTable<WorldDynamics>({
    {"dynamic", WorldDynamics::Dynamic},
    {"quasi_static", WorldDynamics::QuasiStatic},
});

std::shared_ptr<const ParameterSchema> simTissueSchema();

}  // namespace softafford::sim_tissue
