// Plugin entry point of `sim_tissue` (kind: world).
#include <softafford/plugin.hpp>

#include "sim_tissue_schema.hpp"
#include "sim_tissue_world.hpp"

SOFTAFFORD_PLUGIN(softafford::SimulatedWorld, softafford::sim_tissue::SimTissueWorld, "sim_tissue",
                  "1.0.0",
                  "simulated tissue world: its own deformation model, grasping tools, noisy "
                  "delayed markers, true strain, ParaView frames",
                  softafford::sim_tissue::simTissueSchema)
