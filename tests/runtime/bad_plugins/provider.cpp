// A plain shared library that happens to define the entry point; `borrowed` links it.
#include "minimal_feature.hpp"

SOFTAFFORD_PLUGIN(softafford::FeatureDescriptor, softafford::broken::MinimalFeature, "borrowed",
                  "0.0.1", "entry point provider", softafford::broken::emptySchema)
