#include "softafford/model_step_parameters.hpp"

namespace softafford {

void addTimeStepParameter(ParameterSchema& schema) {
  schema.real("dt").unit("s").optional().greaterThan(0).doc(
      "time step of step(); default: the pipeline's dt");
}

void addGravityParameter(ParameterSchema& schema) {
  schema.realVector("gravity", 2, 3)
      .unit("m/s^2")
      .optional()
      .doc("gravitational acceleration, size d (the mesh's dimension); default zero");
}

double readTimeStep(const Value& params, const PluginContext& context, const std::string& plugin) {
  const bool given = params.has("dt");
  const double dt = given ? params.getReal("dt") : context.dt;
  if (!(dt > 0.0))
    throw params.errorAt("dt",
                         "the time step must be > 0, got " + Value::formatReal(dt) + " s" +
                             (given ? "" : " (the pipeline's dt, used when the model has none)"),
                         plugin);
  return dt;
}

Vector readGravity(const Value& params, int dimension, const std::string& plugin) {
  if (!params.has("gravity")) return Vector::Zero(dimension);
  const Vector g = params.getVector("gravity");
  if (g.size() != dimension)
    throw params.errorAt("gravity",
                         "expected " + std::to_string(dimension) +
                             " components (the mesh's dimension), got " + std::to_string(g.size()),
                         plugin);
  return g;
}

}  // namespace softafford
