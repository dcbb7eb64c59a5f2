// Plugin entry point of `adaptive` (kind: controller).
#include <softafford/plugin.hpp>

#include "adaptive_controller.hpp"

SOFTAFFORD_PLUGIN(softafford::Controller, softafford::adaptive::AdaptiveController, "adaptive",
                  "1.0.0",
                  "model-free baseline: Broyden estimate J_hat of ds/da, a = -gain J_hat^T dL/ds, "
                  "clipped per contact",
                  softafford::adaptive::adaptiveSchema)
