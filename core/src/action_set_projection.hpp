// The nearest point of an ActionSet (softafford/action_set.hpp) to a displacement: how the
// safety filter enforces each contact's action set (setup.md: "an action outside its
// half-plane is projected onto the nearest boundary direction of it").
#pragma once

#include "softafford/action_set.hpp"

namespace softafford::core {

/// The point of `set` nearest to `u` (d, m): `u` itself when the set contains it; else the
/// nearer of its projection onto the outward part (ball of `radius` within the half-spaces)
/// and onto the inward ball. The outward part's projection is exact for one half-space with
/// b = 0 (setup.md's half-balls); with several half-spaces or offsets it alternates
/// projections onto each and the ball (a point of the set, not always the nearest).
Vector projectOntoActionSet(const ActionSet& set, const Vector& u);

}  // namespace softafford::core
