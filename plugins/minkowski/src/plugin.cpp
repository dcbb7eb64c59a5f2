// Registers the `minkowski` affordance metric plugin.
#include "softafford/plugin.hpp"
#include "minkowski_metric.hpp"

SOFTAFFORD_PLUGIN(softafford::AffordanceMetric, softafford::minkowski::MinkowskiMetric, "minkowski",
                  "1.0.0",
                  "task-adaptive affordance Delta L_m (eq. 26) by support functions and "
                  "Minkowski sums of manipulability sets (CGAL), with the area metric (eq. 29)",
                  softafford::minkowski::minkowskiSchema)
