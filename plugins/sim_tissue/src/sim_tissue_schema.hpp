// Parameters of the `sim_tissue` world plugin.
//
// Recommended section for the authors' 2D plant (a 441-node sheet, twice as fine as the
// 121-node controller model, with its own material so that model and plant differ):
//
//   world:
//     plugin: sim_tissue
//     model:
//       plugin: pd
//       mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.005}
//       fixed: {box: {min: [-1e-6, -1e-6], max: [0.100001, 1e-6]}}   # bottom edge
//       youngs_modulus: 1.2e4
//       ...                                  # the pd plugin's own keys (time step, damping)
//     grasp_radius: 0.0051                   # the node under the contact and its two edge
//                                            # neighbours (setup.md)
//     noise_sigma: 1e-4                      # m
//     index_mesh: {generate: rectangle, size: [0.1, 0.1], spacing: 0.01}
#pragma once

#include <memory>

#include "softafford/parameter_schema.hpp"

namespace softafford::sim_tissue {

std::shared_ptr<const ParameterSchema> simTissueSchema();

}  // namespace softafford::sim_tissue
