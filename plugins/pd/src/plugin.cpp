// Entry point of the `pd` model plugin.
#include <softafford/plugin.hpp>

#include "pd_model.hpp"

namespace {
std::shared_ptr<const softafford::ParameterSchema> pdPluginSchema() {
  return softafford::pd::pdSchema();
}
}  // namespace

SOFTAFFORD_PLUGIN(softafford::DeformationModel, softafford::pd::PdModel, "pd", "1.0.0",
                  "differentiable Projective Dynamics tissue model (2D, tets, surfaces)",
                  pdPluginSchema)
