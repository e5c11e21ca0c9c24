#pragma once
// Networks with no steady state, refused before any Newton iteration (docs/model.md 5.1,
// "When there is none"): fixed points a chain of cables cannot bridge even stretched to
// breaking, and prescribed nodes of one network moving at different steady velocities.
#include "core/diagnostics.hpp"
#include "core/model.hpp"
#include "core/network.hpp"

namespace cablenet {

/// Records each problem at the JSON pointer of the node or cable it concerns.
void check_steady_feasibility(const Model& model, const SpanningForest& forest, Diagnostics& diag);

}  // namespace cablenet
