// Plugin entry point of `jacobian_transpose` (kind: controller).
#include <softafford/plugin.hpp>

#include "jacobian_transpose.hpp"

SOFTAFFORD_PLUGIN(softafford::Controller,
                  softafford::jacobian_transpose::JacobianTransposeController, "jacobian_transpose",
                  "1.0.0",
                  "gradient law: contact velocity -gain * J^T Phi^T dL/ds, clipped per contact",
                  softafford::jacobian_transpose::jacobianTransposeSchema)
