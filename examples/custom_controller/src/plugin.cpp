// The plugin's single entry point: registers the controller as `damped_least_squares`.
#include <softafford/plugin.hpp>

#include "damped_least_squares.hpp"

SOFTAFFORD_PLUGIN(softafford::Controller, example::DampedLeastSquaresController,
                  "damped_least_squares", "0.1.0",
                  "damped least squares on the features through the model (example plugin)",
                  example::dampedLeastSquaresSchema)
