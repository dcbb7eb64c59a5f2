// A build step of buildPipeline: where the pipeline's contacts and markers are.
#pragma once

#include "pipeline.hpp"

namespace softafford::core {

/// Resolves `contacts:` and `markers:` of a validated root: on the model's mesh (node
/// indices or embedded positions; contacts grasp their nearest node, checked against the
/// model's fixed nodes and each other, and told to the model), or without a model against the
/// world's reference nodes and literal positions. Sets the pipeline's dimension,
/// contact_nodes, contact_rest and marker_rest and tells the sensor its markers. Throws
/// ConfigError at the entry. `contacts` is the root's `contacts:` list, or the list the
/// affordance ranking chose for `contacts: auto`.
void placeContactsAndMarkers(Pipeline& p, const Value& root, const Value& contacts);

}  // namespace softafford::core
