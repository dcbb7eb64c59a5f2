// Plugin entry point of `mpc` (kind: controller).
#include <softafford/plugin.hpp>

#include "mpc_controller.hpp"
#include "mpc_parameters.hpp"

SOFTAFFORD_PLUGIN(softafford::Controller, softafford::mpc::MpcController, "mpc", "1.0.0",
                  "model-predictive control (paper eqs. 6-8): NLopt over a horizon of actions "
                  "with per-contact, half-space and linearised strain bounds",
                  softafford::mpc::mpcSchema)
