// The `fem` plugin's parameter schema and its translation into a mesh and FemSettings.
#pragma once

#include <memory>

#include "fem_model.hpp"
#include "softafford/parameter_schema.hpp"
#include "softafford/plugin_context.hpp"
#include "softafford/value.hpp"

namespace softafford::fem {

std::shared_ptr<const ParameterSchema> femSchema();

struct FemConfiguration {
  Mesh mesh;
  FemSettings settings;
};

/// Builds the mesh (SDK `mesh:` section), resolves node sets and loads. `params` has been
/// validated against femSchema() with defaults filled in. Throws ConfigError anchored at the
/// offending key for anything the schema cannot check (sizes, exclusive keys, bad meshes).
FemConfiguration femConfigurationFromParameters(const Value& params, const PluginContext& context);

}  // namespace softafford::fem
