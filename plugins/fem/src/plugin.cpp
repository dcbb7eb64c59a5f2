// Registers the `fem` deformation model plugin.
#include <stdexcept>

#include "fem_model.hpp"
#include "fem_parameters.hpp"
#include "softafford/mesh_io.hpp"
#include "softafford/plugin.hpp"

namespace softafford::fem {
namespace {

class FemPlugin : public FemModel {
 public:
  FemPlugin(const Value& params, const PluginContext& context) try
      : FemPlugin(femConfigurationFromParameters(params, context)) {
  } catch (const MeshError& e) {
    throw params.errorAt("mesh", e.what(), "fem");
  } catch (const std::invalid_argument& e) {
    throw params.error(e.what(), "fem");
  }

 private:
  explicit FemPlugin(FemConfiguration config)
      : FemModel(std::move(config.mesh), std::move(config.settings)) {}
};

}  // namespace
}  // namespace softafford::fem

SOFTAFFORD_PLUGIN(softafford::DeformationModel, softafford::fem::FemPlugin, "fem", "1.0.0",
                  "finite elements (neo-Hookean, corotational, linear; triangles or tets), "
                  "implicit Euler / quasi-static Newton with exact Jacobians",
                  softafford::fem::femSchema)
