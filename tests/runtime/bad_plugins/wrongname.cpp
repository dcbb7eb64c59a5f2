// File softafford_wrongname.so whose descriptor says "other_name".
#include "minimal_feature.hpp"

SOFTAFFORD_PLUGIN(softafford::FeatureDescriptor, softafford::broken::MinimalFeature, "other_name",
                  "0.0.1", "broken on purpose: name differs from file",
                  softafford::broken::emptySchema)
